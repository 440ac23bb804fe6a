// One training run (docs/training.md): a perception, an evaluator, the learning agent and the
// training loop with its generator; step-wise driving for the GUI and the videos.
// Single-threaded and deterministic: the same map, config and seed give the same curve.
#pragma once

#include <chrono>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "app/lab/config.h"
#include "app/lab/evaluator.h"
#include "app/lab/perception.h"
#include "engine/map/map.h"
#include "engine/sim/episode.h"
#include "rl/agent.h"
#include "rl/sitsa.h"

namespace lab {

struct EpisodeState;
struct Decision;
class Session;

/// A fresh agent for `perception`'s observer and config().agent; nullptr with a message naming
/// the field when the agent configuration does not fit the observer.
std::unique_ptr<rl::Agent> freshAgent(const Perception& perception, std::string& error);

/// The one builder of a training run (docs/training.md): the perception, evaluator and training
/// sampler of `config` on `map` and its agent, fresh or `table` (a learned or warm-started table
/// whose observation schema and actions match the observer's); nullptr with a message on a bad
/// map, config or table.
std::unique_ptr<Session> startRun(const engine::Map& map, const TrainConfig& config,
                                  std::string& error, std::unique_ptr<rl::Agent> table = nullptr);

/// One line of episodes.csv.
struct EpisodeRecord {
  int episode = 0;
  double ret = 0.0;
  int steps = 0;
  bool success = false;
  bool collision = false;
  double epsilon = 0.0;
  size_t statesSeen = 0;
  double wallSeconds = 0.0;  ///< wall-clock time since the session started
};

/// The outcome of one action, for step-wise drivers (GUI, video, simulate).
struct StepInfo {
  engine::Pose before, after;
  int action = 0;
  double reward = 0.0;
  bool collision = false;
  bool goal = false;
  bool timeout = false;
  bool done() const { return collision || goal || timeout; }
};

class Session {
 public:
  ~Session();

  /// Runs one learning episode from a random start (ε-greedy, learning on).
  EpisodeRecord trainEpisode();
  /// Evaluation without learning from the given starts (Evaluator::evaluate) with the agent's
  /// greedy policy, or `policy` when one is given (e.g. a transferred structure policy), through
  /// the session's observation transform; the record counts the episodes done.
  EvalRecord evaluate(const std::vector<engine::Pose>& starts, const PolicyFn& policy = {},
                      const EvalStepFn& onStep = {}) const;
  /// The fixed test set of start poses (EvalConfig).
  const std::vector<engine::Pose>& testStarts() const { return evaluator_->testStarts(); }
  /// True iff training may start at `pose`: its position lies outside the held-out discs of
  /// eval.holdout_radius around the test starts.
  bool trainingMayStartAt(const engine::Pose& pose) const;
  /// Share of the training start domain (free-space cells) the held-out discs remove, [0, 1].
  double heldOutShare() const;

  /// Step-wise driving: start an episode (learning or greedy) at a pose or a random start.
  void beginEpisode(bool learn, const engine::Pose* start = nullptr);
  /// Takes one action of the current episode; returns what happened.
  StepInfo stepEpisode();
  /// True while an episode started with beginEpisode is running.
  bool inEpisode() const { return inEpisode_; }
  /// Current pose of the robot.
  engine::Pose pose() const;

  /// The sensors and observer.
  const Perception& perception() const { return *perception_; }
  /// The test starts and the evaluation loop.
  const Evaluator& evaluator() const { return *evaluator_; }
  /// The map trained on.
  const engine::Map& map() const { return perception_->map(); }
  /// The resolved configuration.
  const TrainConfig& config() const { return perception_->config(); }
  /// The observer of config().repr.
  const rl::Observer& observer() const { return perception_->observer(); }
  rl::Agent& agent() { return *agent_; }
  const rl::Agent& agent() const { return *agent_; }
  int episodesDone() const { return episodesDone_; }
  /// Replaces the agent (a checkpoint's table); schema must match the observer.
  void setAgent(std::unique_ptr<rl::Agent> agent);
  /// The training generator's state (base::saveState), for checkpoints.
  std::string trainingRngState() const;
  /// Continues training from a checkpoint: the generator's state and the episodes done (the
  /// table comes through setAgent). False if `rngState` is not a generator state.
  bool restoreTraining(const std::string& rngState, int episodesDone);
  /// SITSA's Theta applied to every observation before the agent sees it (nullptr: none).
  void setObservationTransform(std::shared_ptr<const rl::SitsaTransform> transform);

 private:
  friend std::unique_ptr<Session> startRun(const engine::Map&, const TrainConfig&, std::string&,
                                           std::unique_ptr<rl::Agent>);
  Session(std::shared_ptr<const Perception> perception, engine::StartSampler sampler);
  std::shared_ptr<const Perception> perception_;
  std::unique_ptr<Evaluator> evaluator_;
  engine::StartSampler sampler_;  // training starts, the test starts held out
  std::unique_ptr<EpisodeState> state_;
  std::unique_ptr<Decision> decision_;  // the decision a step-wise episode is carrying out
  std::mt19937_64 rng_;
  std::unique_ptr<rl::Agent> agent_;
  std::shared_ptr<const rl::SitsaTransform> transform_;
  std::chrono::steady_clock::time_point started_ = std::chrono::steady_clock::now();
  int episodesDone_ = 0;
  bool inEpisode_ = false;
  bool learn_ = false;  // the step-wise episode learns
};

}  // namespace lab
