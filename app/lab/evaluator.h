// Greedy evaluation (docs/training.md): the fixed test starts of a configuration, the shortest
// paths that rate the episodes, and the evaluation loop. No learning: a policy or a learned
// agent is evaluated as it is.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "app/lab/perception.h"
#include "engine/map/shortest_path.h"
#include "engine/sim/episode.h"
#include "rl/agent.h"

namespace lab {

/// One line of eval.csv: greedy evaluation from the fixed test starts.
struct EvalRecord {
  int episode = 0;             ///< training episodes done when evaluated
  int starts = 0;              ///< test starts evaluated
  int successes = 0;           ///< of them, episodes that reached the goal
  double successRate = 0.0;    ///< successes / starts
  double collisionRate = 0.0;  ///< share that ended in a collision
  /// Mean steps of the successful episodes; none when no episode succeeded.
  std::optional<double> meanSteps;
  double meanReturn = 0.0;  ///< mean return over all test starts
  long actions = 0;         ///< actions taken over all test episodes
  size_t statesSeen = 0;
  /// Solution quality (book §7.2.3): mean over the successful episodes of the path travelled
  /// divided by the shortest collision-free path from the same start (>= 1 up to the 2 % bound
  /// of engine::ShortestPaths); none when no successful episode has a path to rate.
  std::optional<double> meanPathRatio;
};

/// A policy on observations (no learning): observation, generator -> action.
using PolicyFn = std::function<int(const rl::Observation&, std::mt19937_64&)>;

/// One decision of an evaluation episode as it happened (for traces: `eval --trace`).
struct EvalStep {
  size_t start = 0;                              ///< index into the evaluated starts
  int step = 0;                                  ///< actions taken in the episode before it
  engine::Pose before, after;                    ///< robot pose before and after the decision
  const rl::Observation* observation = nullptr;  ///< the observation it was decided in
  int action = 0;                                ///< the action chosen (0 forward, 1 left, 2 right)
  int duration = 1;                              ///< primitive actions it lasted
  double travelled = 0.0;                        ///< path of the robot centre, metres
  bool goal = false;                             ///< the episode reached the goal with it
  bool collision = false;                        ///< the episode ended in a collision with it
  bool timeout = false;                          ///< the episode hit the step cap with it
};

/// Called after every decision of an evaluation.
using EvalStepFn = std::function<void(const EvalStep&)>;

/// What an evaluation runs: a policy (or the agent's greedy policy) on observations.
struct EvaluatedPolicy {
  const rl::Agent* agent = nullptr;  ///< greedy unless `policy` is set; its statesSeen is reported
  PolicyFn policy;                   ///< used instead of the agent when set
  const rl::SitsaTransform* theta = nullptr;  ///< SITSA's Theta on every observation, or none
};

/// The test starts of a perception's configuration (eval.starts from eval.seed) and greedy
/// episodes from them.
class Evaluator {
 public:
  /// Draws the test starts from the map's unrestricted start sampler; fails with a message when
  /// the map has no valid start.
  static std::unique_ptr<Evaluator> create(std::shared_ptr<const Perception> perception,
                                           std::string& error);
  /// An evaluator with test starts already drawn (by makeTestStarts on the same map).
  Evaluator(std::shared_ptr<const Perception> perception, std::vector<engine::Pose> testStarts);

  /// Greedy episodes without learning from `starts`, deterministic per start; `onStep`, when
  /// given, sees every decision (it does not change the episodes). Sets no EvalRecord::episode.
  EvalRecord evaluate(const EvaluatedPolicy& policy, const std::vector<engine::Pose>& starts,
                      const EvalStepFn& onStep = {}) const;
  /// Shortest collision-free path length (m) from a pose's position into a goal (infinity if
  /// none); the yardstick of EvalRecord::meanPathRatio.
  double shortestPathToGoal(const engine::Pose& start) const;
  /// The fixed test set of start poses (EvalConfig).
  const std::vector<engine::Pose>& testStarts() const { return testStarts_; }
  /// The perception evaluated with.
  const Perception& perception() const { return *perception_; }

 private:
  std::shared_ptr<const Perception> perception_;
  std::vector<engine::Pose> testStarts_;
  engine::ShortestPaths paths_;
};

}  // namespace lab
