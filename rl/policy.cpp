#include "rl/policy.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "base/random.h"

namespace rl {

double scheduledEpsilon(const EpsilonSchedule& schedule, double start, int episode) {
  if (schedule.kind == "linear") {
    const double t = std::min(1.0, static_cast<double>(episode) / schedule.episodes);
    return start + (schedule.floor - start) * t;
  }
  if (schedule.kind == "exponential")
    return std::max(schedule.floor, start * std::pow(schedule.rate, episode));
  return start;
}

std::string validateSchedule(const EpsilonSchedule& schedule) {
  if (schedule.kind != "constant" && schedule.kind != "linear" && schedule.kind != "exponential")
    return "epsilonSchedule.kind: unknown schedule '" + schedule.kind +
           "' (expected constant, linear or exponential)";
  if (!(schedule.floor >= 0.0 && schedule.floor <= 1.0))
    return "epsilonSchedule.floor: must lie in [0, 1]";
  if (schedule.kind == "linear" && schedule.episodes < 1)
    return "epsilonSchedule.episodes: must be at least 1";
  if (schedule.kind == "exponential" && !(schedule.rate > 0.0 && schedule.rate <= 1.0))
    return "epsilonSchedule.rate: must lie in (0, 1]";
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
