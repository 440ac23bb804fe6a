// Ray casts against the map walls decided exactly in double precision, for World::castRay: a ray
// whose answer Box2D's float ray cast is sure to share is answered here without Box2D; the few
// rays that pass within float rounding of a decision boundary are left to Box2D
// (docs/simulation.md, "Ray casts").
#pragma once

#include <cstdint>
#include <vector>

#include "engine/geom/geometry.h"
#include "engine/map/map.h"

namespace engine {

/// The map walls in a grid of cells for exact ray walks.
class WallRays {
 public:
  WallRays() = default;
  /// Indexes the walls (copied).
  explicit WallRays(const std::vector<Wall>& walls);

  /// The nearest wall the ray from `origin` along unit `dir` meets within `range` metres, as
  /// World::castRay's Box2D ray cast finds it: `wall` (-1: none) and `distance` along the ray.
  /// Returns false, leaving the ray to Box2D, when a wall comes within float rounding of a
  /// boundary of Box2D's test (a wall or ray end, a wall nearly along the ray, a near tie) or
  /// the coordinates are too large for the rounding bound. Never allocates.
  bool cast(const Vec2& origin, const Vec2& dir, double range, int& wall, double& distance) const;

 private:
  struct Edge {
    Vec2 a = Vec2::Zero();
    Vec2 b = Vec2::Zero();
    Vec2 e = Vec2::Zero();  ///< b - a
    double len = 0.0;
  };
  std::vector<Edge> edges_;
  // Walls by cell (compressed rows), each in the cells its box grown by the registration pad
  // overlaps; cell (ix, iy) covers origin + cell * [ix, ix + 1) x [iy, iy + 1).
  Vec2 gridOrigin_ = Vec2::Zero();
  double cell_ = 1.0;
  int nx_ = 0, ny_ = 0;
  std::vector<uint32_t> cellStart_;  ///< nx * ny + 1 offsets into items_
  std::vector<uint32_t> items_;      ///< wall indices
  std::vector<Vec2> directions_;  ///< distinct unit directions of the walls (empty: too many)
  bool exact_ = false;         ///< coordinates within the rounding bound
};

}  // namespace engine
