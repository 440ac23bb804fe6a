// Validation of a map in memory, for the loader and for live checks in the editor. Never
// throws and never crashes, whatever the map holds.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "engine/map/free_space.h"
#include "engine/map/map.h"

namespace engine {

/// Largest palette a map may have (docs/map-format.md).
inline constexpr int kMaxPaletteColors = 15;

/// How bad a problem is: errors make a map unusable for training, warnings are worth a look.
enum class Severity { kError, kWarning };

/// One problem found in a map.
struct MapProblem {
  Severity severity = Severity::kError;
  std::string path;              ///< JSON path of the element ("walls[3].b", "goals[0]"), or ""
  std::string message;           ///< what is wrong, without the path
  bool hasLocation = false;      ///< true iff `location` is meaningful
  Vec2 location = Vec2::Zero();  ///< where on the map, metres (for the editor)
};

/// Settings of the spatial checks (our choices).
struct MapCheckConfig {
  double resolution = 0.05;      ///< free-space grid cell, metres
  double minIsolatedArea = 1.0;  ///< enclosed free areas (m²) cut off from every goal are reported
  /// Most grid cells the free space may have; on a larger map the cell grows to fit (so a check
  /// takes bounded time and memory whatever the map's extent).
  std::size_t maxCells = kFreeSpaceMaxCells;
};

/// "path: message", or just the message when the path is empty; warnings get "warning: ".
std::string formatProblem(const MapProblem& problem);

/// Structural checks, in file order: palette size and RGB, finite numbers, zero-length walls,
/// colours in the palette, unique landmark ids, simple polygons, positive radii, at least one goal
/// (skipped if `requireGoal` is false). All errors.
std::vector<MapProblem> checkMapStructure(const Map& map, bool requireGoal = true);

/// Structural checks plus spatial ones on the free space for the map's robot radius: goal regions
/// without a free position, unreachable goals, start regions without a free position or cut off
/// from all goals, free space around a goal that is not enclosed by walls (errors); start regions
/// overlapping walls, enclosed free areas cut off from every goal (warnings).
std::vector<MapProblem> checkMap(const Map& map, const MapCheckConfig& config = {});

/// True iff no problem is an error.
bool noErrors(const std::vector<MapProblem>& problems);

}  // namespace engine
