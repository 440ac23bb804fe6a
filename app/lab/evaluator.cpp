#include "app/lab/evaluator.h"

#include <cmath>

#include "app/lab/decision.h"

namespace lab {

std::unique_ptr<Evaluator> Evaluator::create(std::shared_ptr<const Perception> perception,
                                             std::string& error) {
  auto sampler = engine::StartSampler::create(perception->map(), error);
  if (!sampler) return nullptr;
  const EvalConfig& eval = perception->config().eval;
  std::vector<engine::Pose> starts = engine::makeTestStarts(*sampler, eval.starts, eval.seed);
  return std::make_unique<Evaluator>(std::move(perception), std::move(starts));
}

Evaluator::Evaluator(std::shared_ptr<const Perception> perception,
                     std::vector<engine::Pose> testStarts)
    : perception_(std::move(perception)),
      testStarts_(std::move(testStarts)),
      paths_(perception_->map(), perception_->map().robot.radius) {}

double Evaluator::shortestPathToGoal(const engine::Pose& start) const {
  return paths_.toGoal(engine::Vec2(start.x, start.y));
}

namespace {

// Sums over the evaluated episodes.
struct EvalSums {
  int collisions = 0, rated = 0;
  double steps = 0.0, ret = 0.0, ratio = 0.0;
};

// The trace of one decision: what onStep sees.
EvalStep tracedStep(size_t start, int step, const engine::Pose& before, const EpisodeState& state,
                    const rl::Observation& decidedIn, int action, const Decision& d) {
  EvalStep traced;
  traced.start = start;
  traced.step = step;
  traced.before = before;
  traced.after = state.world.pose();
  traced.observation = &decidedIn;
  traced.action = action;
  traced.duration = d.duration;
  traced.travelled = d.travelled;
  const engine::EpisodeStep& st = d.last;
  traced.goal = st.goal;
  traced.collision = st.collision && st.done;
  traced.timeout = st.timeout && !st.goal && !st.collision;
  return traced;
}

}  // namespace

EvalRecord Evaluator::evaluate(const EvaluatedPolicy& policy,
                               const std::vector<engine::Pose>& starts,
                               const EvalStepFn& onStep) const {
  const Perception& p = *perception_;
  // A world of its own so evaluation never disturbs a running episode.
  EpisodeState state(p.map(), p.config());
  EvalRecord e;
  EvalSums sums;
  for (size_t i = 0; i < starts.size(); ++i) {
    // Each test start has its own generator: results do not depend on the order or count.
    std::mt19937_64 rng(p.config().eval.seed * 0x9E3779B97F4A7C15ull + i);
    state.episode.begin(starts[i]);
    observe(p, policy.theta, state, rng);
    double travelled = 0.0;
    for (;;) {
      const int action = policy.policy ? policy.policy(state.obs, rng)
                                       : policy.agent->greedyAction(state.obs, rng);
      rl::Observation decidedIn;
      engine::Pose before;
      int step = 0;
      if (onStep) {
        decidedIn = state.obs;
        before = state.world.pose();
        step = state.episode.steps();
      }
      const Decision d = decide(p, policy.theta, action, state, rng);
      travelled += d.travelled;
      if (onStep) onStep(tracedStep(i, step, before, state, decidedIn, action, d));
      const engine::EpisodeStep& st = d.last;
      if (!st.done) continue;
      if (st.goal) {
        ++e.successes;
        sums.steps += state.episode.steps();
        // Tens of microseconds per query (office): far below the episode it rates, so no cache.
        const double shortest = shortestPathToGoal(starts[i]);
        // A start inside the goal region succeeds on its first step: no ratio to speak of.
        if (shortest > 0.0 && std::isfinite(shortest)) {
          sums.ratio += travelled / shortest;
          ++sums.rated;
        }
      }
      if (st.collision) ++sums.collisions;
      sums.ret += state.episode.totalReward();
      e.actions += state.episode.steps();
      break;
    }
  }
  e.starts = static_cast<int>(starts.size());
  const double n = starts.empty() ? 1.0 : static_cast<double>(starts.size());
  e.successRate = e.successes / n;
  e.collisionRate = sums.collisions / n;
  if (e.successes > 0) e.meanSteps = sums.steps / e.successes;
  e.meanReturn = sums.ret / n;
  if (sums.rated > 0) e.meanPathRatio = sums.ratio / sums.rated;
  e.statesSeen = policy.agent ? policy.agent->distinctObservations() : 0;
  return e;
}

}  // namespace lab
