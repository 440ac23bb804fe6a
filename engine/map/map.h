// The map model: walls, landmarks, start and goal regions (docs/map-format.md, rlpr-map v1).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "engine/geom/geometry.h"

namespace engine {

using Rgb = std::array<uint8_t, 3>;

/// The default palette of C = 7 landmark colours (index 1..7 in files; 0 = plain wall).
inline const std::vector<Rgb>& defaultPalette() {
  static const std::vector<Rgb> p = {{230, 25, 75},  {60, 180, 75},  {255, 225, 25},
                                     {0, 130, 200},  {245, 130, 48}, {145, 30, 180},
                                     {70, 240, 240}};
  return p;
}

/// A wall segment a->b in metres; color 0 = plain, 1..C = palette index (landmark colour).
struct Wall {
  Vec2 a = Vec2::Zero();
  Vec2 b = Vec2::Zero();
  int color = 0;
};

/// A point landmark (book 6.2.3): unique id, palette colour, position in metres.
struct PointLandmark {
  int id = 0;
  Vec2 pos = Vec2::Zero();
  int color = 1;
};

/// A start or goal region: a simple polygon or a disc.
struct Region {
  enum class Kind { kPolygon, kDisc };
  Kind kind = Kind::kPolygon;
  std::vector<Vec2> polygon;     ///< kPolygon: >= 3 vertices
  Vec2 center = Vec2::Zero();    ///< kDisc: centre in metres
  double radius = 0.0;           ///< kDisc: radius in metres

  bool contains(const Vec2& p) const {
    if (kind == Kind::kDisc) return (p - center).squaredNorm() <= radius * radius;
    return pointInPolygon(p, polygon);
  }
};

/// Robot parameters a map may override.
struct RobotParams {
  double radius = 0.2;  ///< disc radius, metres
};

/// A whole map in memory.
struct Map {
  std::string name;
  std::vector<Rgb> palette = defaultPalette();
  std::vector<Wall> walls;
  std::vector<PointLandmark> landmarks;
  std::vector<Region> starts;  ///< empty: anywhere collision-free
  std::vector<Region> goals;   ///< at least one in a valid map
  RobotParams robot;
};

}  // namespace engine
