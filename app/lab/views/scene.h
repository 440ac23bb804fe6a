// A scene: what the robot senses and observes at one pose, gathered once and drawn by the
// perception and RLPR views (and captions). Capturing allocates; drawing reads it only.
#pragma once

#include <vector>

#include "app/lab/perception.h"
#include "engine/geom/geometry.h"
#include "engine/map/map.h"
#include "engine/sim/percept.h"
#include "engine/sim/sensors.h"
#include "rl/observation.h"
#include "rl/observers.h"

namespace lab::views {

/// One colour view c_i as drawn: from the robot centre to the first wall hit.
struct SceneRay {
  double angle = 0.0;                  ///< β_i, radians CCW from the heading
  int color = 0;                       ///< c_i as perceived (0 = plain wall or nothing)
  bool hit = false;                    ///< a wall was hit within the sensor range
  engine::Vec2 end = engine::Vec2::Zero();  ///< world point where the ray ends, metres
};

/// What the robot perceives and observes at one pose.
struct Scene {
  engine::Pose pose;
  double radius = 0.2;               ///< robot radius, metres
  engine::Percept percept;           ///< robot frame
  rl::Observation observation;       ///< ψ of the perception's observer
  rl::ObserverGeometry geometry;     ///< regions always filled (RLPR of the config if needed)
  std::vector<SceneRay> rays;        ///< the colour views
  bool laser = false;                ///< segments come from the laser (laser mode)
  bool rlprCounts = false;           ///< the RLPR counting variant (values 0..2, not bits)
  double range = 10.0;               ///< sensor range d_max, metres
};

/// Nearest wall of `map` hit by the ray from origin at world angle `angle` within `range`:
/// returns the distance (metres) and sets wall (-1 if none, then the distance is range).
double castMapRay(const engine::Map& map, const engine::Vec2& origin, double angle, double range,
                  int& wall);

/// Senses and observes at `pose` (Perception::observeAt) into scene.
void captureScene(const Perception& perception, const engine::Pose& pose, Scene& scene);

}  // namespace lab::views
