// Episodes (book §7.2): random collision-free starts, goal detection, rewards and termination;
// fixed test start sets for evaluation, held out from training starts.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "engine/geom/geometry.h"
#include "engine/map/map.h"
#include "engine/sim/world.h"

namespace engine {

class FreeSpace;

/// Rewards and termination of an episode (docs/method.md, "The task").
struct EpisodeConfig {
  int maxSteps = 1500;             ///< step cap (timeout)
  double rewardGoal = 100;         ///< reward of the step that reaches the goal
  double rewardCollision = -100;   ///< reward of a step that touches a wall
  double rewardStep = 0;           ///< reward of every other step
  bool collisionTerminal = true;   ///< false: undo the colliding move and continue
};

/// Start pose sampling.
struct StartConfig {
  double cell = 0.05;    ///< free-space grid cell for sampling anywhere, metres
  int maxTries = 10000;  ///< rejection-sampling attempts before the fallback pose
};

/// True iff p (the robot centre) lies in a goal region of the map.
bool inGoal(const Map& map, const Vec2& p);

/// Uniform random start poses: uniform over the map's start regions (or over the free space
/// connected to a goal when there are none), collision-free, never in a goal, heading uniform in
/// (-π, π]. Reachability comes from the free-space grid: a start lies in a free cell connected to
/// a goal, so the band within one cell of the collision boundary is never sampled. Keeps its own
/// copy of the map; independent of any World.
class StartSampler {
 public:
  /// Prepares sampling for `map`; nullopt with a message if no valid start exists.
  static std::optional<StartSampler> create(const Map& map, std::string& error,
                                            const StartConfig& config = {});
  ~StartSampler();
  StartSampler(StartSampler&&) noexcept;
  StartSampler& operator=(StartSampler&&) noexcept;

  /// One random start pose (uses only `rng`; reproducible by seed).
  Pose sample(std::mt19937_64& rng) const;
  /// True iff `pose` is a valid start: collision-free, reachable, not in a goal, in a start
  /// region when the map has any.
  bool valid(const Pose& pose) const;
  /// Holds out discs around poses: sample() never returns a pose whose position lies closer than
  /// `radius` metres (> 0) to one of theirs. Pass the test starts to the training sampler.
  void exclude(const std::vector<Pose>& poses, double radius);
  /// True iff `pose`'s position lies in a held-out disc.
  bool excluded(const Pose& pose) const;
  /// Share of the sampling domain held out by exclude(), measured on its own free-space grid
  /// (cell centres of the candidate cells, or of the start regions' cells), in [0, 1].
  double excludedShare() const;

 private:
  StartSampler(const Map& map, const StartConfig& config);
  bool candidate(std::mt19937_64& rng, Vec2& p) const;
  bool collides(const Vec2& p) const;

  Map map_;
  StartConfig config_;
  SpatialGrid walls_;
  std::unique_ptr<FreeSpace> free_;
  std::vector<int> cells_;         ///< free cells to sample from (no start regions)
  std::vector<double> regionCdf_;  ///< cumulative area of the start regions
  Pose fallback_;                  ///< a valid start, returned if sampling keeps failing
  std::vector<Vec2> excluded_;     ///< centres of the held-out discs
  double excludeRadius_ = 0.0;     ///< their radius, metres
  SpatialGrid excludedGrid_;       ///< the discs' bounding boxes
};

/// A fixed set of `count` start poses for evaluation, drawn from its own generator seeded by
/// `seed` (mixed so that it never equals a training stream with the same number).
std::vector<Pose> makeTestStarts(const StartSampler& sampler, int count, uint64_t seed);

/// What one step of an episode did.
struct EpisodeStep {
  StepResult move;         ///< the action's motion (after = undone pose if undo-and-continue)
  double reward = 0.0;
  bool goal = false;       ///< the robot centre ended in a goal region
  bool collision = false;  ///< the disc touched a wall
  bool timeout = false;    ///< the step cap was reached
  bool done = false;       ///< the episode ended with this step
};

/// One episode on a world: reward, undo-and-continue, termination by goal, collision or cap.
class Episode {
 public:
  /// The episode drives `world` (not owned, must outlive it).
  Episode(World& world, const EpisodeConfig& config);

  /// Starts a new episode at `start`.
  void begin(const Pose& start);
  /// Takes action 0..kNumActions-1 (the episode must not be done). Never allocates.
  EpisodeStep step(int action, std::mt19937_64& rng);

  /// Steps taken in this episode.
  int steps() const { return steps_; }
  /// Sum of rewards in this episode.
  double totalReward() const { return return_; }
  /// True once the episode has ended.
  bool done() const { return done_; }
  /// The configuration.
  const EpisodeConfig& config() const { return config_; }

 private:
  World* world_;
  EpisodeConfig config_;
  int steps_ = 0;
  double return_ = 0.0;
  bool done_ = false;
};

}  // namespace engine
