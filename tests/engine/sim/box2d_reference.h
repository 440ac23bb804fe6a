// Box2D as the simulator tests' reference: the walls as edge fixtures (fixture user data = wall
// index + 1, as World sets them up) and its ray cast refined to the exact distance along the ray,
// as World::castRay refines it.
#pragma once

#include <box2d/box2d.h>

#include <cmath>
#include <cstdint>

#include "engine/geom/geometry.h"
#include "engine/map/map.h"

namespace simtest {

/// A point in Box2D's float coordinates.
inline b2Vec2 toB2(const engine::Vec2& v) {
  return b2Vec2(static_cast<float>(v.x()), static_cast<float>(v.y()));
}

/// Adds every wall of `map` of non-zero length to `body` as a two-sided edge.
inline void addWallEdges(const engine::Map& map, b2Body& body) {
  for (size_t i = 0; i < map.walls.size(); ++i) {
    const engine::Wall& w = map.walls[i];
    if ((w.b - w.a).squaredNorm() <= 0.0) continue;
    b2EdgeShape edge;
    edge.SetTwoSided(toB2(w.a), toB2(w.b));
    b2FixtureDef fd;
    fd.shape = &edge;
    fd.userData.pointer = static_cast<uintptr_t>(i) + 1;
    body.CreateFixture(&fd);
  }
}

/// Ray-cast callback keeping the nearest wall by its exact distance along the ray (Box2D's
/// float fraction where the ray is parallel to the wall), the first reported of equal ones;
/// fixtures without a wall index (the robot's disc) are ignored.
struct NearestWall : b2RayCastCallback {
  NearestWall(const engine::Map& m, const engine::Vec2& o, const engine::Vec2& d, double r)
      : map(m), origin(o), dir(d), range(r) {}
  float ReportFixture(b2Fixture* f, const b2Vec2&, const b2Vec2&, float fraction) override {
    if (f->GetUserData().pointer == 0) return -1.0f;
    const int i = static_cast<int>(f->GetUserData().pointer) - 1;
    const engine::Wall& w = map.walls[static_cast<size_t>(i)];
    const engine::Vec2 e = w.b - w.a;
    const double denom = engine::cross(dir, e);
    double t = static_cast<double>(fraction) * range;
    if (std::abs(denom) >= 1e-15 * e.norm()) {
      const double exact = engine::cross(w.a - origin, e) / denom;
      if (exact >= 0.0) t = exact;
    }
    if (wall < 0 || t < distance) {
      distance = t;
      wall = i;
    }
    return fraction;
  }
  const engine::Map& map;
  engine::Vec2 origin, dir;
  double range;
  int wall = -1;          ///< the nearest wall's index, -1 if none was reported
  double distance = 0.0;  ///< its distance along the ray, metres
};

}  // namespace simtest
