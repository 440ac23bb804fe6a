// Line segments from a laser scan by split-and-merge with least-squares line fits — the book's
// real-robot path (Frommberger 2010, §7.5; split-and-merge after Nguyen et al., IROS 2005;
// adaptive break points after Borges & Aldon, 2004).
#pragma once

#include <vector>

#include "engine/geom/geometry.h"
#include "engine/sim/percept.h"
#include "engine/sim/sensors.h"

namespace engine {

/// A total-least-squares line: centroid, unit direction, and the largest point residual.
struct LineFit {
  Vec2 centroid = Vec2::Zero();
  Vec2 direction = Vec2::UnitX();
  double maxResidual = 0.0;  ///< metres
};

/// Fits a line to points[first..last] (inclusive, indices modulo points.size()).
LineFit fitLine(const std::vector<Vec2>& points, int first, int last);

/// Appends the lines extracted from a scan to `out` (colour 0, wall -1). points[k] is beam k's
/// return in the robot frame (non-finite = no return); neighbouring beams are `step` radians
/// apart; `cyclic`: the last beam neighbours the first (a full 360° scan). `rangeNoise` (std
/// dev, metres) widens the break-point test. Allocates only when `out` grows.
void extractLines(const std::vector<Vec2>& points, double step, double rangeNoise,
                  const LineExtractionConfig& config, bool cyclic,
                  std::vector<SeenSegment>& out);

}  // namespace engine
