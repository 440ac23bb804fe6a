#include "app/gui/auto_landmarks_edit.h"

#include <algorithm>
#include <cstdio>

#include "engine/map/auto_landmarks.h"
#include "engine/map/map_check.h"

namespace gui {

bool applyAutoLandmarks(Document& doc, uint64_t seed, std::string& message) {
  const engine::Map& map = doc.map();
  const std::vector<engine::MapProblem> problems = engine::checkMap(map);
  if (!engine::noErrors(problems)) {
    for (const engine::MapProblem& p : problems) {
      if (p.severity != engine::Severity::kError) continue;
      message = "auto landmarks needs a valid map: " + engine::formatProblem(p);
      return false;
    }
  }
  engine::AutoLandmarkConfig config;
  config.seed = seed;
  config.colors = std::min(config.colors, static_cast<int>(map.palette.size()));
  if (const std::string e = engine::validateAutoLandmarkConfig(config, map); !e.empty()) {
    message = "auto landmarks: " + e;
    return false;
  }
  const engine::AutoLandmarkResult r = engine::autoLandmarks(map, config);
  if (!engine::noErrors(engine::checkMap(r.map))) {
    message = "auto landmarks: the coloured map does not validate; nothing changed";
    return false;
  }
  doc.edit("auto landmarks", [&](engine::Map& m) {
    m = r.map;
    return true;
  });
  int rooms = 0;
  for (const engine::AutoPlace& p : r.places) rooms += p.corridor ? 0 : 1;
  char buf[160];
  std::snprintf(buf, sizeof buf,
                "auto landmarks: %d rooms, %zu doors, %d corridor ends; %d of %zu walls coloured",
                rooms, r.doors.size(), r.corridorEnds, r.coloredWalls, r.map.walls.size());
  message = buf;
  return true;
}

}  // namespace gui
