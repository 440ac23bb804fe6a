// Small hand-built maps for the tests.
#pragma once

#include <vector>

#include "engine/map/map.h"

namespace engine::test {

/// Adds the four walls of the axis-aligned rectangle [x0, x1] x [y0, y1].
inline void addBox(Map& m, double x0, double y0, double x1, double y1, int color = 0) {
  m.walls.push_back({Vec2(x0, y0), Vec2(x1, y0), color});
  m.walls.push_back({Vec2(x1, y0), Vec2(x1, y1), color});
  m.walls.push_back({Vec2(x1, y1), Vec2(x0, y1), color});
  m.walls.push_back({Vec2(x0, y1), Vec2(x0, y0), color});
}

inline Region discAt(double x, double y, double r) {
  Region g;
  g.kind = Region::Kind::kDisc;
  g.center = Vec2(x, y);
  g.radius = r;
  return g;
}

inline Region rectAt(double x0, double y0, double x1, double y1) {
  Region p;
  p.polygon = {Vec2(x0, y0), Vec2(x1, y0), Vec2(x1, y1), Vec2(x0, y1)};
  return p;
}

/// A closed 4 m x 3 m room with a goal disc in it.
inline Map room(double w = 4.0, double h = 3.0) {
  Map m;
  m.name = "room";
  addBox(m, 0, 0, w, h);
  m.goals.push_back(discAt(w - 1.0, h - 1.0, 0.5));
  return m;
}

/// Two 4 x 3 rooms side by side sharing the wall x = 4; a doorway of `door` metres in it
/// (0 = no doorway), centred at y = 1.5. The goal is in the left room.
inline Map twoRooms(double door) {
  Map m;
  m.name = "two-rooms";
  m.walls.push_back({Vec2(0, 0), Vec2(8, 0), 0});
  m.walls.push_back({Vec2(8, 0), Vec2(8, 3), 0});
  m.walls.push_back({Vec2(8, 3), Vec2(0, 3), 0});
  m.walls.push_back({Vec2(0, 3), Vec2(0, 0), 0});
  if (door > 0) {
    m.walls.push_back({Vec2(4, 0), Vec2(4, 1.5 - door / 2), 0});
    m.walls.push_back({Vec2(4, 1.5 + door / 2), Vec2(4, 3), 0});
  } else {
    m.walls.push_back({Vec2(4, 0), Vec2(4, 3), 0});
  }
  m.goals.push_back(discAt(1.5, 1.5, 0.5));
  return m;
}

}  // namespace engine::test
