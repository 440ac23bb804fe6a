// The physical world: static walls and the disc robot in Box2D 2.4 (behind a pimpl), the motion
// model of the three actions with motion noise ζ (docs/method.md), and ray casts for the sensors.
#pragma once

#include <cstdint>
#include <memory>
#include <random>

#include "engine/geom/geometry.h"
#include "engine/map/map.h"
#include "engine/sim/spatial_grid.h"

namespace engine {

/// Number of actions: 0 = forward, 1 = turn left, 2 = turn right.
inline constexpr int kNumActions = 3;
inline constexpr int kActionForward = 0;
inline constexpr int kActionLeft = 1;
inline constexpr int kActionRight = 2;

/// The motion model and the physics stepping of one action (docs/simulation.md).
struct MotionConfig {
  double forward = 0.25;      ///< forward action: distance, metres
  double turnDeg = 30.0;      ///< turn actions: heading change, degrees (left +, right -)
  double turnForward = 0.1;   ///< turn actions: distance moved after turning, metres
  double zeta = 0.1;          ///< motion noise ζ: distance and angle times (1 + u), u ~ U[-ζ, ζ]
  double dt = 0.25;           ///< simulated time of one action, seconds (speed = distance / dt)
  double maxSubStep = 0.5;    ///< longest move per Box2D step, metres (Box2D caps 2 m per step)
  int velocityIterations = 8; ///< Box2D velocity solver iterations
  int positionIterations = 3; ///< Box2D position solver iterations
};

/// What one action did.
struct StepResult {
  bool collision = false;  ///< the disc touched a wall during the move
  Pose before;             ///< pose before the action
  Pose after;              ///< pose after it (where the physics stopped the disc on a collision)
};

/// The nearest wall hit by a ray.
struct RayHit {
  bool hit = false;
  double distance = 0.0;     ///< metres from the origin (the range if nothing was hit)
  Vec2 point = Vec2::Zero(); ///< world coordinates of the hit
  int wall = -1;             ///< map wall index, -1 if nothing was hit
};

/// The simulated office: Box2D world with the walls as static edges and the robot as a dynamic
/// disc with continuous collision. Deterministic: same map, seed and actions give bit-identical
/// poses. Not copyable; one per thread.
class World {
 public:
  /// Builds the physics from the map (copied); the robot starts at the origin, heading 0.
  World(const Map& map, const MotionConfig& motion);
  ~World();
  World(World&&) noexcept;
  World& operator=(World&&) noexcept;
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  /// Places the robot (no collision check); heading is wrapped to (-pi, pi].
  void setPose(const Pose& pose);
  /// Current robot pose.
  Pose pose() const;
  /// The unit vector (std::cos, std::sin) of pose().theta, kept with the pose.
  const Vec2& headingDir() const;
  /// True iff the robot disc at `pose` overlaps a wall (distance to a wall < radius).
  bool poseCollides(const Pose& pose) const;
  /// True iff the disc moving straight from `from` to `to` touches a wall anywhere on the way.
  bool pathCollides(const Vec2& from, const Vec2& to) const;

  /// Executes action 0..kNumActions-1 with motion noise from `rng`: turn by the executed angle,
  /// then move straight by the executed distance. Never allocates.
  StepResult step(int action, std::mt19937_64& rng);
  /// Executes an exact motion (no noise): turn by `turn` radians, then move `distance` metres.
  StepResult move(double turn, double distance);

  /// Nearest wall hit by the ray from `origin` at world angle `angle` (radians) within `range`.
  RayHit castRay(const Vec2& origin, double angle, double range) const;
  /// The same along the unit vector `dir`.
  RayHit castRay(const Vec2& origin, const Vec2& dir, double range) const;

  /// True iff no wall crosses the segment from `from` to `to` (a wall through `to` itself does
  /// not count). Walks the wall grid cells along the segment; cheaper than a ray cast.
  bool lineOfSight(const Vec2& from, const Vec2& to) const;

  /// 64-bit hash of the simulation state (pose bits and the Box2D body), for determinism tests.
  uint64_t stateHash() const;

  /// The map the world was built from.
  const Map& map() const;
  /// The motion configuration.
  const MotionConfig& motion() const;
  /// Robot disc radius, metres.
  double radius() const;
  /// Spatial index over the map walls (boxes of the segments).
  const SpatialGrid& wallIndex() const;
  /// Spatial index over the point landmarks.
  const SpatialGrid& landmarkIndex() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The executed (turn radians, distance metres) of an action under motion noise: both nominal
/// values times (1 + u), u ~ U[-ζ, ζ] drawn independently (distance first, then angle).
void executedMotion(const MotionConfig& motion, int action, std::mt19937_64& rng, double& turn,
                    double& distance);

}  // namespace engine
