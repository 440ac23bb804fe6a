// The ROS map_server format: a flat YAML file (image, resolution, origin, negate,
// occupied_thresh, free_thresh, mode) next to a grey image (PGM or PNG). Export rasterises the
// walls; import classifies pixels with the thresholds and vectorises the occupied ones into
// walls (engine/map/wall_extraction.h).
//
// An imported map has walls only (plain, colour 0), the default palette and robot, and NO goal:
// it is not valid for training until a goal is placed (`rlpr-lab map import --goal X,Y,R`, or the
// editor); read such files with MapReadOptions{.requireGoal = false}.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/map/gray_image.h"
#include "engine/map/map.h"
#include "engine/map/wall_extraction.h"

namespace engine {

/// What a pixel of an occupancy map says.
enum class Occupancy : uint8_t { kFree, kOccupied, kUnknown };

/// An occupancy grid as map_server reads it.
struct OccupancyGrid {
  int width = 0;                 ///< pixels
  int height = 0;                ///< pixels
  double resolution = 0.05;      ///< metres per pixel
  Vec2 origin = Vec2::Zero();    ///< world position of the lower-left corner of the image, metres
  double yaw = 0.0;              ///< rotation of the image about `origin`, radians (ROS convention)
  std::vector<Occupancy> cells;  ///< row-major, row 0 at the top of the image

  /// World position (metres) of a point in pixel coordinates: pixel centres at integer
  /// (column, row), row 0 at the top.
  Vec2 toWorld(double col, double row) const;
};

/// Settings of the export (the thresholds are map_server's usual values).
struct RosExportOptions {
  double resolution = 0.05;      ///< metres per pixel
  std::string imageName;         ///< next to the YAML; "" = <yaml stem>.pgm; ".png" ending: PNG
  double occupiedThresh = 0.65;  ///< written to the YAML
  double freeThresh = 0.196;     ///< written to the YAML
  bool outsideUnknown = true;    ///< cells outside the outer walls are written as unknown
  double margin = 0.25;          ///< free border around the walls, metres
};

/// Settings of the import.
struct RosImportOptions {
  WallExtractionConfig extraction;  ///< vectorisation, in cells
};

/// Rasterises the walls: every cell a wall passes through is occupied (1-2 cells thick); cells
/// reachable from the border without crossing a wall are unknown if `outsideUnknown`, else free.
OccupancyGrid rasteriseMap(const Map& map, const RosExportOptions& options);

/// Writes `yamlPath` and its image (both atomically).
bool exportRosMap(const Map& map, const std::string& yamlPath, double resolution,
                  std::string& error);
/// As above with all options.
bool exportRosMap(const Map& map, const std::string& yamlPath, const RosExportOptions& options,
                  std::string& error);

/// The keys of a map_server YAML file that the importer uses.
struct RosMapYaml {
  std::string image;             ///< image file name, relative to the YAML's folder or absolute
  double resolution = 0.0;       ///< metres per pixel, > 0
  Vec2 origin = Vec2::Zero();    ///< world position of the image's lower-left corner, metres
  double yaw = 0.0;              ///< rotation of the image about `origin`, radians
  bool negate = false;           ///< true: white is occupied
  double occupiedThresh = 0.65;  ///< occupancy above this is occupied, in [0, 1]
  double freeThresh = 0.196;     ///< occupancy below this is free, in [0, 1], < occupiedThresh
};

/// Parses map_server YAML text (flat "key: value" lines); errors name `name` and the line
/// ("office.yaml:3: resolution: ..."). image, resolution and origin are required.
std::optional<RosMapYaml> parseRosYaml(const std::string& text, const std::string& name,
                                       std::string& error);

/// Classifies the pixels of `image` with the YAML's thresholds, as loadRosMap does.
OccupancyGrid classifyOccupancy(const RosMapYaml& yaml, const GrayImage& image);

/// Reads the YAML and its image (PGM P5/P2 or PNG) and classifies the pixels like map_server
/// (trinary/scale): occupancy p = (255 - v) / 255, or v / 255 with negate; p > occupied_thresh
/// is occupied, p < free_thresh free, anything else (and transparent PNG pixels) unknown. Errors
/// name the file and, for the YAML, the line ("office.yaml:3: resolution: ...").
std::optional<OccupancyGrid> loadRosMap(const std::string& yamlPath, std::string& error);

/// Walls from the occupied cells of a grid; `name` becomes the map's name.
Map occupancyToMap(const OccupancyGrid& grid, const std::string& name,
                   const RosImportOptions& options = {});

/// loadRosMap + occupancyToMap; the map is named after the YAML's stem and has no goal.
std::optional<Map> importRosMap(const std::string& yamlPath, std::string& error,
                                const RosImportOptions& options = {});

}  // namespace engine
