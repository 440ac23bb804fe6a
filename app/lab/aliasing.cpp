#include "app/lab/aliasing.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <unordered_map>
#include <vector>

#include "engine/map/shortest_path.h"
#include "engine/sim/episode.h"
#include "engine/sim/world.h"
#include "rl/obs_index.h"

namespace lab {

namespace {

constexpr double kProbe = 0.05;  // metres: the step that measures the path's direction
constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

PathOracle::PathOracle(const Evaluator& evaluator, double clearance)
    : evaluator_(evaluator),
      paths_(evaluator.perception().map(), evaluator.perception().map().robot.radius + clearance) {}

// Remaining cost of a pose in actions: forward steps along the shortest path plus the turns
// that point the heading along it. The direction is measured by how much the path shortens one
// probe step ahead (the cosine of the heading error); a probe into a wall counts as facing away.
double PathOracle::cost(const engine::Vec2& p, double heading, bool withClearance) const {
  const engine::MotionConfig& m = evaluator_.perception().config().motion;
  auto toGoal = [&](const engine::Vec2& q) {
    return withClearance ? paths_.toGoal(q)
                         : evaluator_.shortestPathToGoal(engine::Pose{q.x(), q.y(), heading});
  };
  const double here = toGoal(p);
  if (!std::isfinite(here)) return kInf;
  if (here == 0.0) return 0.0;  // in the goal: the heading no longer matters
  const double there = toGoal(p + kProbe * engine::Vec2(std::cos(heading), std::sin(heading)));
  const double cosError =
      std::isfinite(there) ? std::clamp((here - there) / kProbe, -1.0, 1.0) : -1.0;
  return here / m.forward + std::acos(cosError) / engine::degToRad(m.turnDeg);
}

int PathOracle::action(const engine::Pose& pose) const {
  const engine::MotionConfig& m = evaluator_.perception().config().motion;
  const double turn = engine::degToRad(m.turnDeg);
  int best = engine::kActionForward;
  double bestCost = kInf;
  // First every action on the paths with clearance; without it only if none keeps it.
  for (int k = 0;
       k < engine::kNumActions || (k < 2 * engine::kNumActions && !std::isfinite(bestCost)); ++k) {
    const int a = k % engine::kNumActions;
    const bool withClearance = k < engine::kNumActions;
    const double heading = pose.theta + (a == engine::kActionLeft    ? turn
                                         : a == engine::kActionRight ? -turn
                                                                     : 0.0);
    const double distance = a == engine::kActionForward ? m.forward : m.turnForward;
    const engine::Vec2 next = engine::Vec2(pose.x, pose.y) +
                              distance * engine::Vec2(std::cos(heading), std::sin(heading));
    const double c = cost(next, heading, withClearance);
    if (c < bestCost) {
      bestCost = c;
      best = a;
    }
  }
  return best;
}

namespace {

using Votes = std::unordered_map<uint64_t, std::array<size_t, engine::kNumActions>>;

// The most frequent action; ties go to the lower index (forward first), so it is fixed.
int majority(const std::array<size_t, engine::kNumActions>& n) {
  return static_cast<int>(std::max_element(n.begin(), n.end()) - n.begin());
}

// Tells a policy on the true pose where each decision left the robot: the step callback of
// Evaluator::evaluate, which hands over to the next start when an episode ends.
struct PoseTracker {
  const std::vector<engine::Pose>& starts;
  engine::Pose current;
  explicit PoseTracker(const std::vector<engine::Pose>& s)
      : starts(s), current(s.empty() ? engine::Pose{} : s.front()) {}
  void after(const EvalStep& s) {
    if (!(s.goal || s.collision || s.timeout))
      current = s.after;
    else if (s.start + 1 < starts.size())
      current = starts[s.start + 1];
  }
};

}  // namespace

bool aliasingBound(const Evaluator& evaluator, const AliasingConfig& config, AliasingBound& out,
                   std::string& error) {
  out = AliasingBound{};
  if (evaluator.perception().observer().schema().names.empty()) {
    error = std::string("aliasing: representation ") +
            rl::observerName(evaluator.perception().config().repr) +
            " has no discrete observations to imitate on";
    return false;
  }
  if (config.rounds < 1 || config.starts < 1 || !(config.clearance >= 0.0)) {
    error = "aliasing: rounds and starts must be >= 1 and clearance >= 0";
    return false;
  }
  auto sampler = engine::StartSampler::create(evaluator.perception().map(), error);
  if (!sampler) return false;
  sampler->exclude(evaluator.testStarts(), evaluator.perception().config().eval.holdoutRadius);
  const PathOracle oracle(evaluator, config.clearance);

  // Votes per observation, and per structure part ssd(omega) for observations never labelled
  // (the imitation's counterpart of TSTC's generalisation over the task space).
  const std::vector<int>& structureDims = evaluator.perception().observer().schema().structureDims;
  auto structureKey = [&](const rl::Observation& o) {
    return rl::projectDims(o, structureDims).key();
  };
  Votes votes, structureVotes;
  std::unordered_map<uint64_t, int> policy, structurePolicy;
  auto imitate = [&](const rl::Observation& o, std::mt19937_64&) {
    if (const auto it = policy.find(o.key()); it != policy.end()) return it->second;
    ++out.unseen;
    if (const auto it = structurePolicy.find(structureKey(o)); it != structurePolicy.end())
      return it->second;
    return engine::kActionForward;
  };
  std::mt19937_64 rng(config.seed);
  for (int round = 0; round < config.rounds; ++round) {
    std::vector<engine::Pose> starts;
    for (int i = 0; i < config.starts; ++i) starts.push_back(sampler->sample(rng));
    // Round 0 follows the oracle; later rounds the imitation, labelled by the oracle where
    // it went, so the labels come from the poses the imitating policy itself meets.
    PoseTracker tracker(starts);
    const PolicyFn act = [&](const rl::Observation& o, std::mt19937_64& r) {
      return round == 0 ? oracle.action(tracker.current) : imitate(o, r);
    };
    const EvalStepFn label = [&](const EvalStep& s) {
      // Round 0 took the oracle's action at this very pose already.
      const auto a = static_cast<size_t>(round == 0 ? s.action : oracle.action(s.before));
      ++votes[s.observation->key()][a];
      ++structureVotes[structureKey(*s.observation)][a];
      tracker.after(s);
    };
    evaluator.evaluate(EvaluatedPolicy{nullptr, act, nullptr}, starts, label);
    for (const auto& [key, n] : votes) policy[key] = majority(n);
    for (const auto& [key, n] : structureVotes) structurePolicy[key] = majority(n);
  }

  out.distinct = votes.size();
  size_t agreeing = 0;
  for (const auto& [key, n] : votes) {
    for (size_t c : n) out.labels += c;
    agreeing += n[static_cast<size_t>(majority(n))];
  }
  out.agreement =
      out.labels > 0 ? static_cast<double>(agreeing) / static_cast<double>(out.labels) : 0.0;

  PoseTracker tracker(evaluator.testStarts());
  const PolicyFn followOracle = [&](const rl::Observation&, std::mt19937_64&) {
    return oracle.action(tracker.current);
  };
  out.oracle =
      evaluator.evaluate(EvaluatedPolicy{nullptr, followOracle, nullptr}, evaluator.testStarts(),
                         [&](const EvalStep& s) { tracker.after(s); });
  out.unseen = 0;
  out.imitation =
      evaluator.evaluate(EvaluatedPolicy{nullptr, imitate, nullptr}, evaluator.testStarts());
  return true;
}

}  // namespace lab
