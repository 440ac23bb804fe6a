#include "rl/policy.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "base/random.h"

namespace rl {

const std::vector<Named<EpsilonKind>>& epsilonKindNames() {
  static const std::vector<Named<EpsilonKind>> kNames = {{EpsilonKind::kConstant, "constant"},
                                                         {EpsilonKind::kLinear, "linear"},
                                                         {EpsilonKind::kExponential, "exponential"}};
  return kNames;
}

double scheduledEpsilon(const EpsilonSchedule& schedule, double start, int episode) {
  switch (schedule.kind) {
    case EpsilonKind::kLinear: {
      const double t = std::min(1.0, static_cast<double>(episode) / schedule.episodes);
      return start + (schedule.floor - start) * t;
    }
    case EpsilonKind::kExponential:
      return std::max(schedule.floor, start * std::pow(schedule.rate, episode));
    case EpsilonKind::kConstant:
      break;
  }
  return start;
}

std::string validateSchedule(const EpsilonSchedule& schedule) {
  if (!(schedule.floor >= 0.0 && schedule.floor <= 1.0))
    return "epsilon_schedule.floor: must lie in [0, 1]";
  if (schedule.kind == EpsilonKind::kLinear && schedule.episodes < 1)
    return "epsilon_schedule.episodes: must be at least 1";
  if (schedule.kind == EpsilonKind::kExponential && !(schedule.rate > 0.0 && schedule.rate <= 1.0))
    return "epsilon_schedule.rate: must lie in (0, 1]";
  return {};
}

bool isGreedy(const double* q, int n, int a) { return q[a] == *std::max_element(q, q + n); }

int greedyAction(const double* q, int n, std::mt19937_64& rng) {
  assert(n >= 1);
  int best = 0;
  int ties = 1;
  for (int a = 1; a < n; ++a) {
    if (q[a] > q[best]) {
      best = a;
      ties = 1;
    } else if (q[a] == q[best]) {
      ++ties;
    }
  }
  if (ties == 1) return best;
  // Pick the k-th of the tied maxima.
  auto k = static_cast<int>(base::uniformIndex(rng, static_cast<uint64_t>(ties)));
  for (int a = best;; ++a) {
    if (q[a] == q[best] && k-- == 0) return a;
  }
}

int epsilonGreedy(const double* q, int n, double epsilon, std::mt19937_64& rng) {
  if (epsilon > 0.0 && base::uniform01(rng) < epsilon)
    return static_cast<int>(base::uniformIndex(rng, static_cast<uint64_t>(n)));
  return greedyAction(q, n, rng);
}

}  // namespace rl
