// Landmark colours for any map (`rlpr-lab map landmarks --auto`), by the scheme of the shipped
// offices (maps/README.md, "Automatic landmarks"): the free space is cut at doorways into places
// (rooms and corridors), and then, as `map generate` does for its floors and with the same
// colour rules (engine/map/landmark_scheme.h):
//   - every room gets a coloured back wall: its wall farthest from its doors;
//   - every door between a room and a corridor gets a pair of distinct coloured jambs;
//   - every corridor end (a short wall closing a long narrow corridor) is coloured;
//   - plain corridor walls longer than 4 m get a coloured poster;
//   - a new coloured piece never has the colour of a coloured piece near it, the least used
//     colour wins and ties are drawn from the seed.
// Walls are split where a colour starts or ends; the input's colours are replaced.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/map/map.h"

namespace engine {

/// Settings of the automatic landmarks (our choices, maps/README.md).
struct AutoLandmarkConfig {
  uint64_t seed = 1;           ///< ties between equally used colours, poster places
  int colors = 7;              ///< palette colours used, [1, palette size]
  double jambLength = 0.75;    ///< coloured piece beside a door, [0.25, 1.5] m
  double doorWidth = 1.3;      ///< openings up to this wide separate places, [0.5, 3] m
  double corridorWidth = 2.6;  ///< narrower elongated places are corridors, [1, 5] m
  double posterLength = 1.25;  ///< metres
  double posterPlain = 4.0;    ///< plain corridor walls longer than this get a poster, metres
  double resolution = 0.1;     ///< grid of the place analysis, [0.02, 0.25] m
};

/// A place of the map: a room or a corridor.
struct AutoPlace {
  bool corridor = false;       ///< elongated and narrow
  double area = 0.0;           ///< m²
  double width = 0.0;          ///< typical width: twice the median clearance of its ridge, m
  Vec2 centre = Vec2::Zero();  ///< mean of its cells, metres
  int doors = 0;               ///< doorways to other places
  int backColor = 0;           ///< colour of its back wall, 0 if none (corridors)
};

/// A doorway between two places.
struct AutoDoor {
  int a = 0;                   ///< one place (index into AutoLandmarkResult::places)
  int b = 0;                   ///< the other
  Vec2 centre = Vec2::Zero();  ///< middle of the doorway, metres
  bool jambs = false;          ///< coloured jambs (a door between a room and a corridor)
};

/// The coloured map and what it was built from.
struct AutoLandmarkResult {
  Map map;                        ///< the input with walls split and coloured
  std::vector<AutoPlace> places;  ///< rooms and corridors, in order of their first cell
  std::vector<AutoDoor> doors;    ///< doorways between places
  int jambPairs = 0;              ///< doors between a room and a corridor, with jambs
  int corridorEnds = 0;           ///< coloured corridor ends
  int posters = 0;                ///< coloured posters
  int coloredWalls = 0;           ///< coloured wall pieces in `map`
};

/// Empty if `config` fits `map`, else a message naming the field in the spelling of the
/// command's flags ("colors: 9 is outside [1, 7]").
std::string validateAutoLandmarkConfig(const AutoLandmarkConfig& config, const Map& map);

/// Colours the walls of `map` (which should pass checkMap: a goal, enclosed free space). The
/// config must pass validateAutoLandmarkConfig (asserted). Same map and config, same result.
AutoLandmarkResult autoLandmarks(const Map& map, const AutoLandmarkConfig& config);

}  // namespace engine
