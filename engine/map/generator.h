// Seeded office floors for sweeps over floor size and landmark density (`rlpr-lab map
// generate`). A floor is a corridor system — one to three corridors along its length, cross
// corridors between them — with rows of rooms between the corridors and the outer walls, every
// room with a door to a corridor, some neighbours joined by inner doors, one goal room. Colours
// follow the scheme of the shipped offices (maps/README.md): coloured back walls of rooms,
// coloured door jambs, coloured corridor ends, posters on long plain corridor stretches, a few
// coloured stretches on side walls, neighbours in different colours (the colour rules of
// engine/map/landmark_scheme.h, shared with engine/map/auto_landmarks.h); `density` thins them
// out.
// Same config (seed included), same map, on every platform: random numbers come only from one
// std::mt19937_64 per stream and are mapped by base/random.h, never by std::*_distribution.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/map/map.h"

namespace engine {

/// What to generate. Lengths in metres; every length is rounded to 0.25 m.
struct GeneratorConfig {
  uint64_t seed = 1;           ///< the generator's seed
  double width = 20.0;         ///< floor extent in x, [12, 100] m
  double height = 12.0;        ///< floor extent in y, [8, 60] m
  int rooms = 0;               ///< rooms wanted, 0 = about one per 4.5 m of room row; [0, 400]
  int corridors = 0;           ///< corridors along x, [0, 6]; 0: max(1, round((height - 5) / 9))
  int crossCorridors = 0;      ///< corridors along y, [0, 8]; 0: max(1, round((width - 10) / 15))
  double corridorWidth = 2.0;  ///< [1, 4] m
  double doorWidth = 1.0;      ///< doorway width, [2 robot radius, 2] m
  double jambLength = 0.75;    ///< coloured piece on each side of a door, [0.25, 1.5] m
  double density = 1.0;        ///< chance of each coloured element of the scheme, [0, 1]
  bool jambs = true;           ///< coloured door jambs (false: doors in plain walls)
  int colors = 7;              ///< palette colours used, [1, 7]: fewer colours repeat more
  double innerDoors = 0.25;    ///< chance that two neighbouring rooms share a door, [0, 1]
  bool pointLandmarks = true;  ///< one point landmark per room and per corridor stretch
  double robotRadius = 0.2;    ///< written into the map, [0.05, 0.45] m
  std::string name;            ///< map name; empty: "gen-<seed>-<W>x<H>"
};

/// A doorway of a generated map: the gap between two collinear wall pieces.
struct GeneratedDoor {
  Vec2 a = Vec2::Zero();  ///< one end of the gap, metres
  Vec2 b = Vec2::Zero();  ///< the other end
  bool inner = false;     ///< between two rooms (never with jambs), else a room's main door
};

/// A room of a generated map, an axis-aligned rectangle.
struct GeneratedRoom {
  Vec2 lo = Vec2::Zero();  ///< lower-left corner, metres
  Vec2 hi = Vec2::Zero();  ///< upper-right corner, metres
};

/// The generated map and what it was built from.
struct GeneratedMap {
  Map map;
  std::vector<GeneratedRoom> rooms;  ///< every room; rooms[goalRoom] holds the goal
  int goalRoom = 0;
  int corridors = 0;                 ///< corridors along x
  int crossCorridors = 0;            ///< corridors along y
  std::vector<GeneratedDoor> doors;  ///< room doors and inner doors (not corridor openings)
  int coloredWalls = 0;              ///< wall pieces with a colour (map.walls has all pieces)
};

/// Empty if the config can be generated, else a message naming the field in the spelling of
/// the command's flags ("size: width 7 is outside [12, 100]", "door-width: 0.3 is outside
/// [0.4, 2]"). Rooms that do not fit are not an error: `rooms` is a wish (GeneratedMap::rooms
/// holds what was made: at least one per stretch of a band, at most one per 3 m of it).
std::string validateGeneratorConfig(const GeneratorConfig& config);

/// Generates a floor; the config must pass validateGeneratorConfig (asserted).
GeneratedMap generateOffice(const GeneratorConfig& config);

}  // namespace engine
