// Ray casts against the map walls decided exactly in double precision, for World::castRay: a ray
// whose answer Box2D's float ray cast is sure to share is answered here without Box2D; the few
// rays that pass within float rounding of a decision boundary are left to Box2D
// (docs/simulation.md, "Ray casts").
#pragma once

#include <vector>

#include "engine/geom/geometry.h"
#include "engine/map/map.h"
#include "engine/sim/spatial_grid.h"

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
  SpatialGrid grid_;           ///< walls by their boxes grown by the registration pad
  Vec2 gridOrigin_ = Vec2::Zero();
  std::vector<Vec2> directions_;  ///< distinct unit directions of the walls (empty: too many)
  bool exact_ = false;         ///< coordinates within the rounding bound
};

}  // namespace engine
