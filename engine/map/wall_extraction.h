// Vectorising an occupancy raster into wall segments (for ROS map import): thin the occupied
// cells to a one-cell skeleton (Zhang & Suen 1984, "A fast parallel algorithm for thinning
// digital patterns"), trace the skeleton into polylines between end and junction cells, prune
// short spurs, simplify each polyline (Douglas & Peucker 1973) and join collinear pieces, so a
// straight wall becomes one segment rather than one per pixel.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "engine/geom/geometry.h"

namespace engine {

/// Settings of the vectorisation, in cells (our choices).
struct WallExtractionConfig {
  double tolerance = 1.0;   ///< Douglas-Peucker and join tolerance, cells
  double minLength = 2.0;   ///< shorter segments are dropped, cells
  double spurLength = 3.0;  ///< branches from a junction to a free end shorter than this are pruned
};

/// A binary raster: width x height cells, row-major, row 0 first; nonzero = set.
struct BinaryImage {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> cells;

  bool at(int col, int row) const {
    return col >= 0 && row >= 0 && col < width && row < height && cells[col + row * width] != 0;
  }
};

/// Thins the set cells to an 8-connected skeleton one cell wide (Zhang-Suen), in place.
void thinZhangSuen(BinaryImage& image);

/// Skeleton polylines, as cell indices (col + row * width), split at end and junction cells;
/// closed loops start and end at the same cell. Cells are m-adjacent (a diagonal step only where
/// no 4-neighbour path exists), so staircases are not mistaken for junctions.
std::vector<std::vector<int>> traceSkeleton(const BinaryImage& skeleton);

/// A segment in cell coordinates: x = column, y = row, cell centres at integer coordinates.
using CellSegment = std::pair<Vec2, Vec2>;

/// The whole pipeline: thin, trace, prune, simplify, join, drop short pieces.
std::vector<CellSegment> extractWallSegments(const BinaryImage& occupied,
                                             const WallExtractionConfig& config = {});

/// Douglas-Peucker simplification of a polyline: indices of the points kept (first and last
/// always), so that every dropped point is within `tolerance` of the simplified line.
std::vector<size_t> simplifyPolyline(const std::vector<Vec2>& points, double tolerance);

}  // namespace engine
