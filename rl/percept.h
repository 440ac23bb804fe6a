// The plain percept the observers work on, free of any simulator type (docs/architecture.md).
// Egocentric: x forward, y left, metres; bearings in radians CCW from the heading.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace rl {

using Vec2 = Eigen::Vector2d;

/// A wall segment in the robot frame.
struct Segment {
  Vec2 a = Vec2::Zero();
  Vec2 b = Vec2::Zero();
};

/// A point landmark seen at a bearing.
struct Landmark {
  int id = 0;
  int color = 0;
  double bearing = 0.0;   ///< radians, CCW from heading, (-pi, pi]
  double distance = 0.0;  ///< metres
};

/// Everything an observer may use. Metric observers also read the absolute pose.
struct Percept {
  std::vector<Segment> segments;
  std::vector<int> colors;  ///< colour views c_1..c_n, 0 = plain wall or nothing
  std::vector<Landmark> landmarks;
  double x = 0.0, y = 0.0, theta = 0.0;  ///< absolute pose (metres, radians), for the metric baseline
};

}  // namespace rl
