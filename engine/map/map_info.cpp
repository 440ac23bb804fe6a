#include "engine/map/map_info.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "engine/map/free_space.h"
#include "engine/map/number_text.h"
#include "engine/map/shortest_path.h"

namespace engine {

namespace {

// Grows [lo, hi] by p, ignoring non-finite points.
void grow(MapInfo& info, bool& any, const Vec2& p) {
  if (!p.allFinite()) return;
  info.boundsMin = any ? Vec2(info.boundsMin.cwiseMin(p)) : p;
  info.boundsMax = any ? Vec2(info.boundsMax.cwiseMax(p)) : p;
  any = true;
}

void growRegion(MapInfo& info, bool& any, const Region& r) {
  if (r.kind == Region::Kind::kPolygon) {
    for (const Vec2& p : r.polygon) grow(info, any, p);
  } else if (std::isfinite(r.radius) && r.radius > 0.0) {
    grow(info, any, r.center - Vec2(r.radius, r.radius));
    grow(info, any, r.center + Vec2(r.radius, r.radius));
  }
}

// Built by appending: GCC 12 warns falsely (-Wrestrict) on "literal" + std::string chains.
std::string rgbText(const Rgb& c) {
  std::string s = "rgb(";
  s += std::to_string(c[0]);
  s += ", ";
  s += std::to_string(c[1]);
  s += ", ";
  s += std::to_string(c[2]);
  return s += ")";
}

std::string pointText(const Vec2& p) {
  std::string s = "(";
  s += formatFixed(p.x(), 2);
  s += ", ";
  s += formatFixed(p.y(), 2);
  return s += ")";
}

}  // namespace

MapInfo mapInfo(const Map& map, const MapInfoConfig& config) {
  MapInfo info;
  info.name = map.name;
  info.walls = static_cast<int>(map.walls.size());
  info.landmarks = static_cast<int>(map.landmarks.size());
  info.paletteSize = static_cast<int>(map.palette.size());
  info.palette = map.palette;
  info.wallColorCounts.assign(map.palette.size() + 1, 0);
  info.landmarkColorCounts.assign(map.palette.size() + 1, 0);
  bool any = false;
  for (const Wall& w : map.walls) {
    if (w.a.allFinite() && w.b.allFinite()) info.wallLength += (w.b - w.a).norm();
    if (w.color >= 0 && w.color <= info.paletteSize) ++info.wallColorCounts[w.color];
    grow(info, any, w.a);
    grow(info, any, w.b);
  }
  for (const PointLandmark& l : map.landmarks) {
    if (l.color >= 1 && l.color <= info.paletteSize) ++info.landmarkColorCounts[l.color];
    grow(info, any, l.pos);
  }
  for (const Region& r : map.starts) growRegion(info, any, r);
  for (const Region& r : map.goals) growRegion(info, any, r);
  info.starts = static_cast<int>(map.starts.size());
  info.goals = static_cast<int>(map.goals.size());
  info.robotRadius = map.robot.radius;

  const FreeSpace fs(map, config.resolution, map.robot.radius);
  info.resolution = fs.cellSize();
  info.freeArea = fs.area();
  info.enclosed = fs.enclosed();
  for (int g = 0; g < info.goals; ++g)
    info.goalReachable.push_back(fs.goalReachable(g, map.starts));
  if (config.episodeCap) {
    const EpisodeCap cap = episodeCap(map);
    info.hasEpisodeCap = true;
    info.longestPath = cap.longestPath;
    info.maxSteps = cap.maxSteps;
  }
  return info;
}

std::string mapInfoToText(const MapInfo& info) {
  std::string s = "name: " + info.name + "\n";
  s += "walls: " + std::to_string(info.walls) + ", total length " +
       formatFixed(info.wallLength, 2) + " m\n";
  s += "point landmarks: " + std::to_string(info.landmarks) + "\n";
  s += "colours (" + std::to_string(info.paletteSize) + " in the palette):\n";
  s += "  0 plain: " + std::to_string(info.wallColorCounts.empty() ? 0 : info.wallColorCounts[0]) +
       " walls\n";
  for (int c = 1; c <= info.paletteSize; ++c) {
    const int w = info.wallColorCounts[c], l = info.landmarkColorCounts[c];
    if (w == 0 && l == 0) continue;
    s += "  " + std::to_string(c) + " " + rgbText(info.palette[c - 1]) + ": " + std::to_string(w) +
         " walls, " + std::to_string(l) + " landmarks\n";
  }
  const Vec2 size = info.boundsMax - info.boundsMin;
  s += "bounding box: " + pointText(info.boundsMin) + " - " + pointText(info.boundsMax) + ", " +
       formatFixed(size.x(), 2) + " m x " + formatFixed(size.y(), 2) + " m\n";
  s += "robot radius: " + formatShortest(info.robotRadius) + " m\n";
  s += "free area: " + formatFixed(info.freeArea, 2) + " m² connected to a goal (" +
       formatShortest(info.resolution) + " m grid, " +
       (info.enclosed ? "enclosed" : "NOT enclosed") + ")\n";
  s +=
      "starts: " +
      (info.starts == 0 ? std::string("anywhere free") : std::to_string(info.starts) + " regions") +
      "\n";
  s += "goals: " + std::to_string(info.goals) + "\n";
  for (size_t g = 0; g < info.goalReachable.size(); ++g) {
    s += "  goals[" + std::to_string(g) +
         "]: " + (info.goalReachable[g] ? "reachable" : "NOT reachable") + "\n";
  }
  if (info.hasEpisodeCap) {
    const EpisodeCapConfig rule;
    s += "episode cap: episode.max_steps=" + std::to_string(info.maxSteps) + " (" +
         formatShortest(rule.factor) + " x longest path to the goal " +
         formatFixed(info.longestPath, 2) + " m / forward " + formatShortest(rule.forward) +
         " m)\n";
  }
  return s;
}

std::string mapInfoToJson(const MapInfo& info) {
  using Json = nlohmann::ordered_json;
  Json j;
  j["name"] = info.name;
  j["walls"] = info.walls;
  j["wall_length_m"] = info.wallLength;
  j["landmarks"] = info.landmarks;
  j["palette_size"] = info.paletteSize;
  j["wall_color_counts"] = info.wallColorCounts;
  j["landmark_color_counts"] = info.landmarkColorCounts;
  j["bounds"] = {{"min", {info.boundsMin.x(), info.boundsMin.y()}},
                 {"max", {info.boundsMax.x(), info.boundsMax.y()}}};
  j["starts"] = info.starts;
  j["goals"] = info.goals;
  j["robot_radius_m"] = info.robotRadius;
  j["grid_m"] = info.resolution;
  j["free_area_m2"] = info.freeArea;
  j["enclosed"] = info.enclosed;
  j["goal_reachable"] = info.goalReachable;
  if (info.hasEpisodeCap) {
    j["longest_path_m"] = info.longestPath;
    j["max_steps"] = info.maxSteps;
  }
  return j.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

}  // namespace engine
