// libFuzzer target: the ROS map_server YAML (engine::parseRosYaml) and its image. The input is
// the YAML text, a NUL byte, then the image bytes (PGM or PNG); without a NUL it is YAML only.
// Properties: never a crash; errors name the file; an accepted pair gives a grid of the image's
// size whose walls (occupancyToMap, and cleanOccupancyToMap for small grids) have finite end
// points.
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "engine/map/building_import.h"
#include "engine/map/gray_image.h"
#include "engine/map/ros_map.h"
#include "fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string input = fuzz::asString(data, size);
  const size_t nul = input.find('\0');
  const std::string yamlText = input.substr(0, nul);
  std::string error;
  std::optional<engine::RosMapYaml> yaml = engine::parseRosYaml(yamlText, "fuzz.yaml", error);
  if (!yaml) {
    fuzz::require(error.rfind("fuzz.yaml", 0) == 0, "a YAML error names the file", error);
    return 0;
  }
  fuzz::require(yaml->resolution > 0.0 && std::isfinite(yaml->resolution), "resolution > 0");
  fuzz::require(yaml->freeThresh < yaml->occupiedThresh, "free_thresh < occupied_thresh");
  if (nul == std::string::npos) return 0;
  std::optional<engine::GrayImage> image =
      engine::decodeImage(input.substr(nul + 1), "fuzz.pgm", error);
  if (!image) {
    fuzz::require(error.rfind("fuzz.pgm", 0) == 0, "an image error names the file", error);
    return 0;
  }
  const engine::OccupancyGrid grid = engine::classifyOccupancy(*yaml, *image);
  fuzz::require(grid.cells.size() == static_cast<size_t>(grid.width) * grid.height,
                "one cell per pixel");
  // Vectorising is linear in the pixels; bound one input's time.
  if (grid.cells.size() > 256 * 256) return 0;
  const engine::Map map = engine::occupancyToMap(grid, "fuzz");
  for (const engine::Wall& w : map.walls)
    fuzz::require(w.a.allFinite() && w.b.allFinite(), "imported walls are finite");
  // The cleaning import does a few passes over the grid; smaller grids keep inputs fast.
  if (grid.cells.size() > 32 * 32) return 0;
  engine::BuildingImportReport report;
  std::optional<engine::Map> cleaned = engine::cleanOccupancyToMap(grid, "fuzz", {}, report, error);
  if (!cleaned) return 0;
  for (const engine::Wall& w : cleaned->walls)
    fuzz::require(w.a.allFinite() && w.b.allFinite(), "cleaned walls are finite");
  fuzz::require(report.keptCells <= report.freeCells, "kept cells are free cells");
  return 0;
}
