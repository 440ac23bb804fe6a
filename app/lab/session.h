// One training run: world + sensors + observer + agent + statistics (docs/training.md).
// Single-threaded and deterministic: the same map, config and seed give the same curve.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "app/lab/config.h"
#include "engine/map/map.h"
#include "engine/map/shortest_path.h"
#include "engine/sim/percept.h"

namespace engine {
class World;
class Episode;
}  // namespace engine
#include "rl/percept.h"
#include "rl/sitsa.h"

namespace lab {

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

/// One line of eval.csv: greedy evaluation from the fixed test starts.
struct EvalRecord {
  int episode = 0;             ///< training episodes done when evaluated
  int starts = 0;              ///< test starts evaluated
  int successes = 0;           ///< of them, episodes that reached the goal
  double successRate = 0.0;    ///< successes / starts
  double collisionRate = 0.0;  ///< share that ended in a collision
  /// Mean steps of the successful episodes; none when no episode succeeded.
  std::optional<double> meanSteps;
  double meanReturn = 0.0;     ///< mean return over all test starts
  long actions = 0;            ///< actions taken over all test episodes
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
  size_t start = 0;                          ///< index into the evaluated starts
  int step = 0;                              ///< actions taken in the episode before it
  engine::Pose before, after;                ///< robot pose before and after the decision
  const rl::Observation* observation = nullptr;  ///< the observation it was decided in
  int action = 0;                            ///< the action chosen (0 forward, 1 left, 2 right)
  int duration = 1;                          ///< primitive actions it lasted
  double travelled = 0.0;                    ///< path of the robot centre, metres
  bool goal = false;                         ///< the episode reached the goal with it
  bool collision = false;                    ///< the episode ended in a collision with it
  bool timeout = false;                      ///< the episode hit the step cap with it
};

/// Called after every decision of an evaluation.
using EvalStepFn = std::function<void(const EvalStep&)>;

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

/// How finely an observer partitions a map's free space: observations at every free cell centre
/// of a grid (the free space connected to a goal) and evenly spaced headings.
struct ObservationCensus {
  size_t poses = 0;         ///< poses sampled
  size_t distinct = 0;      ///< distinct observations omega
  size_t singletons = 0;    ///< observations seen at exactly one sampled pose
  size_t distinctTask = 0;  ///< distinct task-space parts tsd(omega)
  size_t distinctStructure = 0;  ///< distinct structure-space parts ssd(omega)
};

/// Converts an engine percept (plus the pose) into the plain rl percept.
void toRlPercept(const engine::Percept& in, const engine::Pose& pose, rl::Percept& out);

class Session;
/// The census of `session`'s observer on its map: cells of `cell` metres, `headings` headings
/// per cell. Fails (false, message) for a representation without discrete observations or
/// non-positive sizes.
bool observationCensus(const Session& session, double cell, int headings, ObservationCensus& out,
                       std::string& error);

struct Decision;

class Session {
 public:
  /// Builds the world, observer and agent; fails with a message on a bad map or config.
  static std::unique_ptr<Session> create(const engine::Map& map, const TrainConfig& config,
                                         std::string& error);
  ~Session();

  /// Runs one learning episode from a random start (ε-greedy, learning on).
  EpisodeRecord trainEpisode();
  /// Evaluation without learning from the given starts, deterministic per start: the agent's
  /// greedy policy, or `policy` when one is given (e.g. a transferred structure policy);
  /// `onStep`, when given, sees every decision (it does not change the episodes).
  EvalRecord evaluate(const std::vector<engine::Pose>& starts, const PolicyFn& policy = {},
                      const EvalStepFn& onStep = {}) const;
  /// Shortest collision-free path length (m) from a pose's position into a goal (infinity if
  /// none); the yardstick of EvalRecord::meanPathRatio.
  double shortestPathToGoal(const engine::Pose& start) const;
  /// The fixed test set of start poses (EvalConfig).
  const std::vector<engine::Pose>& testStarts() const { return testStarts_; }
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

  /// Senses and observes at a pose without moving the robot (views, observe command).
  void observeAt(const engine::Pose& pose, engine::Percept& percept, rl::Observation& obs) const;

  const engine::Map& map() const { return map_; }
  const TrainConfig& config() const { return config_; }
  rl::Agent& agent() { return *agent_; }
  const rl::Agent& agent() const { return *agent_; }
  const rl::Observer& observer() const { return *observer_; }
  /// The sensor configuration actually used (segment range reduced to what the observer needs).
  const engine::SensorConfig& sensing() const { return sensing_; }
  int episodesDone() const { return episodesDone_; }
  /// Replaces the agent (e.g. loaded from a table file); schema must match the observer.
  void setAgent(std::unique_ptr<rl::Agent> agent);
  /// The training generator's state (base::saveState), for checkpoints.
  std::string trainingRngState() const;
  /// Continues training from a checkpoint: the generator's state and the episodes done (the
  /// table comes through setAgent). False if `rngState` is not a generator state.
  bool restoreTraining(const std::string& rngState, int episodesDone);
  /// SITSA's Theta applied to every observation before the agent sees it (nullptr: none).
  void setObservationTransform(std::shared_ptr<const rl::SitsaTransform> transform);

 private:
  Session(const engine::Map& map, const TrainConfig& config);
  // One whole decision (see Decision in session.cpp), one step of it, and whether it goes on
  // after that step (then d.action is the action to continue with).
  Decision decide(int action, std::mt19937_64& rng, engine::World& world,
                  engine::Episode& episode, engine::Percept& percept, rl::Percept& rp,
                  rl::Observation& obs) const;
  void stepDecision(Decision& d, std::mt19937_64& rng, engine::World& world,
                    engine::Episode& episode, engine::Percept& percept, rl::Percept& rp,
                    rl::Observation& obs) const;
  bool continues(Decision& d, const rl::Observation& obs) const;
  struct Impl;
  std::unique_ptr<Impl> impl_;
  engine::Map map_;
  TrainConfig config_;
  engine::SensorConfig sensing_;
  std::unique_ptr<rl::Observer> observer_;
  std::unique_ptr<rl::Agent> agent_;
  std::shared_ptr<const rl::SitsaTransform> transform_;
  std::vector<engine::Pose> testStarts_;
  std::unique_ptr<const engine::ShortestPaths> paths_;
  int episodesDone_ = 0;
  bool inEpisode_ = false;
};

}  // namespace lab
