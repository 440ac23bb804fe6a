// How short the greedy paths of a policy on the observer's observations can be at all: a
// shortest-path oracle acting on the true pose, and the oracle imitated on the observations
// alone by dataset aggregation (DAgger, Ross, Gordon & Bagnell 2011): each observation takes the
// oracle's most frequent action over the poses where the imitating policy met it
// (docs/learning.md, "How short can a policy on le-RLPR be").
#pragma once

#include <cstddef>
#include <string>

#include "app/lab/evaluator.h"
#include "engine/geom/geometry.h"
#include "engine/map/shortest_path.h"

namespace lab {

/// Settings of `observe --aliasing`.
struct AliasingConfig {
  int rounds = 6;     ///< aggregation rounds (round 0 follows the oracle), >= 1
  int starts = 300;   ///< random training starts rolled out per round, >= 1
  uint64_t seed = 1;  ///< generator of the training starts and the motion noise
  /// Extra distance (m) the oracle keeps from the walls beyond the robot radius, so motion
  /// noise does not push its wall-hugging shortest paths into the walls, >= 0.
  double clearance = 0.1;
};

/// What the oracle and its imitation reach from the evaluator's test starts.
struct AliasingBound {
  EvalRecord oracle;     ///< the oracle acting on the true pose
  EvalRecord imitation;  ///< the imitating policy on observations, after the last round
  size_t labels = 0;     ///< (observation, oracle action) pairs collected over all rounds
  size_t distinct = 0;   ///< distinct observations among them
  /// Share of the labels that equal their observation's most frequent label, [0, 1]:
  /// 1 = no observation met at poses where the oracle acts differently.
  double agreement = 0.0;
  /// Imitation decisions in observations never labelled: they take the majority of their
  /// structure part ssd(omega), or forward if that is new too.
  size_t unseen = 0;
};

/// A shortest-path oracle for one evaluator's map: at a pose, the action whose noise-free
/// successor minimises the remaining path in forward steps plus the heading error to the
/// path's direction in turns, on paths that keep the clearance (without it where no successor
/// keeps it; forward if none has a path at all).
class PathOracle {
 public:
  /// Paths for the robot radius plus `clearance` metres.
  PathOracle(const Evaluator& evaluator, double clearance);
  /// The oracle's action at `pose`, 0..engine::kNumActions-1.
  int action(const engine::Pose& pose) const;

 private:
  double cost(const engine::Vec2& p, double heading, bool withClearance) const;
  const Evaluator& evaluator_;
  engine::ShortestPaths paths_;  // for the robot radius plus the clearance
};

/// Runs the oracle and its imitation on `evaluator`'s map (rounds of `config`) and evaluates
/// both from its test starts. Fails (false, message) for a representation without discrete
/// observations or bad settings.
bool aliasingBound(const Evaluator& evaluator, const AliasingConfig& config, AliasingBound& out,
                   std::string& error);

}  // namespace lab
