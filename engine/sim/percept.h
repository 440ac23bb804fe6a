// What the robot perceives in one step, egocentric: x forward, y left, angles CCW from heading.
// Buffers are reused between steps: clear() keeps capacity, so the hot path does not allocate.
#pragma once

#include <vector>

#include "engine/geom/geometry.h"

namespace engine {

/// A perceived wall segment (or part of one) in the robot frame, metres.
struct SeenSegment {
  Vec2 a = Vec2::Zero();
  Vec2 b = Vec2::Zero();
  int color = 0;   ///< landmark colour of the wall it belongs to (0 = plain / unknown)
  int wall = -1;   ///< index of the map wall, -1 for laser-extracted lines
};

/// A point landmark within range and line of sight (book 6.2.3).
struct LandmarkSighting {
  int id = 0;
  int color = 0;
  double bearing = 0.0;   ///< radians, CCW from heading, in (-pi, pi]
  double distance = 0.0;  ///< metres
};

/// One step's percept.
struct Percept {
  std::vector<SeenSegment> segments;        ///< walls within segment range
  std::vector<int> colors;                  ///< colour views c_1..c_n (0 = plain or nothing)
  std::vector<LandmarkSighting> landmarks;  ///< point landmarks seen
  std::vector<float> laser;                 ///< laser ranges (metres) when laser mode is on
  std::vector<Vec2> laserPoints;            ///< laser returns in the robot frame (NaN: none)

  void clear() {
    segments.clear();
    colors.clear();
    landmarks.clear();
    laser.clear();
    laserPoints.clear();
  }
};

}  // namespace engine
