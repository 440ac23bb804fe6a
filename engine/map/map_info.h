// A summary of a map for `rlpr-lab map info` and the editor: counts, lengths, colours, extent,
// free area and goal reachability.
#pragma once

#include <string>
#include <vector>

#include "engine/map/map.h"

namespace engine {

/// Settings of the summary (our choices).
struct MapInfoConfig {
  double resolution = 0.05;  ///< free-space grid cell, metres
  bool episodeCap = false;   ///< also compute the episode cap (shortest_path.h; about a second)
};

/// Summary of a map.
struct MapInfo {
  std::string name;
  int walls = 0;
  double wallLength = 0.0;               ///< total, metres
  int landmarks = 0;                     ///< point landmarks
  int paletteSize = 0;                   ///< C
  std::vector<Rgb> palette;              ///< the map's palette
  std::vector<int> wallColorCounts;      ///< walls per colour, index 0 = plain, size C + 1
  std::vector<int> landmarkColorCounts;  ///< point landmarks per colour, index 0 unused
  Vec2 boundsMin = Vec2::Zero();         ///< bounding box of walls, landmarks and regions, m
  Vec2 boundsMax = Vec2::Zero();
  int starts = 0;  ///< start regions (0 = anywhere free)
  int goals = 0;
  double robotRadius = 0.0;         ///< metres
  double resolution = 0.0;          ///< free-space grid cell actually used, metres
  double freeArea = 0.0;            ///< m² the robot's centre can occupy, connected to a goal
  bool enclosed = true;             ///< the free space connected to the goals is enclosed by walls
  std::vector<bool> goalReachable;  ///< per goal: reachable from the starts
  bool hasEpisodeCap = false;       ///< episodeCap was asked for
  double longestPath = 0.0;         ///< longest shortest path to a goal, metres (episodeCap)
  int maxSteps = 0;                 ///< episode cap by the default EpisodeCapConfig rule
};

/// Computes the summary; out-of-palette colours are not counted.
MapInfo mapInfo(const Map& map, const MapInfoConfig& config = {});

/// Human-readable multi-line text.
std::string mapInfoToText(const MapInfo& info);

/// JSON object with the same content (2-space indentation).
std::string mapInfoToJson(const MapInfo& info);

}  // namespace engine
