// Hand-built maps for the simulator tests.
#pragma once

#include "engine/map/map.h"
#include "engine/sim/world.h"

namespace simtest {

using engine::Map;
using engine::Region;
using engine::Vec2;
using engine::Wall;

/// The box around every wall end of `map` (which has at least one wall).
inline void wallExtent(const Map& map, Vec2& lo, Vec2& hi) {
  lo = hi = map.walls[0].a;
  for (const Wall& w : map.walls) {
    lo = lo.cwiseMin(w.a).cwiseMin(w.b);
    hi = hi.cwiseMax(w.a).cwiseMax(w.b);
  }
}

/// Adds the wall a->b with a colour.
inline void addWall(Map& map, Vec2 a, Vec2 b, int color = 0) { map.walls.push_back({a, b, color}); }

/// An axis-aligned rectangular room [x0, x1] × [y0, y1]; walls south, east, north, west with the
/// given colours.
inline void addRoom(Map& map, double x0, double y0, double x1, double y1, int south = 0,
                    int east = 0, int north = 0, int west = 0) {
  addWall(map, {x0, y0}, {x1, y0}, south);
  addWall(map, {x1, y0}, {x1, y1}, east);
  addWall(map, {x1, y1}, {x0, y1}, north);
  addWall(map, {x0, y1}, {x0, y0}, west);
}

/// A disc region.
inline Region disc(Vec2 c, double r) {
  Region g;
  g.kind = Region::Kind::kDisc;
  g.center = c;
  g.radius = r;
  return g;
}

/// An axis-aligned rectangle region.
inline Region rect(double x0, double y0, double x1, double y1) {
  Region g;
  g.kind = Region::Kind::kPolygon;
  g.polygon = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  return g;
}

/// An empty 10 × 10 m room with a goal disc in the upper right.
inline Map emptyRoom() {
  Map map;
  map.name = "room";
  addRoom(map, 0, 0, 10, 10);
  map.goals.push_back(disc({8.5, 8.5}, 0.75));
  return map;
}

/// A small office: 12 × 8 m outline, a corridor along the south, three rooms with 1 m doorways,
/// coloured walls and landmarks, a goal in the east room.
inline Map smallOffice() {
  Map map;
  map.name = "small-office";
  addRoom(map, 0, 0, 12, 8, 0, 3, 0, 5);
  // Corridor wall at y = 3 with doorways at x in [1.5, 2.5], [5.5, 6.5], [9.5, 10.5].
  addWall(map, {0, 3}, {1.5, 3}, 1);
  addWall(map, {2.5, 3}, {5.5, 3}, 0);
  addWall(map, {6.5, 3}, {9.5, 3}, 2);
  addWall(map, {10.5, 3}, {12, 3}, 0);
  // Room dividers.
  addWall(map, {4, 3}, {4, 8}, 4);
  addWall(map, {8, 3}, {8, 8}, 6);
  // A pillar in the corridor.
  addRoom(map, 7.0, 1.2, 7.4, 1.6, 7, 7, 7, 7);
  map.landmarks.push_back({1, {2, 6}, 1});
  map.landmarks.push_back({2, {6, 6}, 2});
  map.landmarks.push_back({3, {10, 6}, 3});
  map.landmarks.push_back({4, {11, 1}, 4});
  map.goals.push_back(disc({10.5, 6.5}, 0.8));
  return map;
}

/// Motion without noise (zeta = 0): exact, hand-computable poses.
inline engine::MotionConfig noiseless() {
  engine::MotionConfig m;
  m.zeta = 0.0;
  return m;
}

}  // namespace simtest
