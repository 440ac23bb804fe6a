// Cleaning an occupancy grid made by a robot's SLAM into a map of walls (`rlpr-lab map import
// --format ros`). Real grids have unknown cells, laser "rays" of free cells reaching into unknown
// space, furniture clutter, walls with holes and borders that are not closed, so the occupied
// cells are not a good outline of the building. Instead the walls are the boundary of the free
// space the robot can reach from one place:
//   1. the places where the robot's disc fits (free cells at least the radius from every
//      non-free cell and from the image border), and among them the connected part that holds
//      the seed point (the goal) or, without one, the largest part;
//   2. the free space that disc sweeps from there: so passages and spikes narrower than the
//      robot's diameter are cut off, and the region never leaves the image;
//   3. of the free cells cut off, pieces that bridge two places of the region or hide space the
//      robot fits in are gaps (closed), shallow dents (corners the disc cannot reach) are given
//      back, the rest are spikes (dropped);
//   4. obstacles enclosed by the region that fit in a square of `maxClutterSize` are clutter
//      (dropped; long free-standing walls are kept);
//   5. the region's cell boundary, simplified (Douglas-Peucker) within `tolerance`, becomes the
//      walls. The region is closed, so the walls enclose the free space by construction.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/map/map.h"
#include "engine/map/ros_map.h"

namespace engine {

/// Largest grid the cleaning import takes, in cells (about 60 bytes of memory per cell: 1 GB).
inline constexpr int64_t kMaxCleanCells = int64_t{1} << 24;

/// Settings of the cleaning import (our choices, docs/map-format.md).
struct BuildingImportOptions {
  double robotRadius = 0.2;  ///< metres, > 0: passages up to 2x this wide are closed
  double tolerance = 0.05;   ///< metres, >= 0: walls within this of the cleaned boundary
  double maxClutterSize =
      1.0;  ///< metres, >= 0: enclosed obstacles fitting a square this big are dropped
  std::optional<Vec2> inside;  ///< a point of the building (the goal); empty: largest area
  double insideRadius = 0.0;   ///< metres: the robot may stand this far from `inside`
};

/// What the cleaning did, in cells of the image.
struct BuildingImportReport {
  int freeCells = 0;         ///< free cells of the image
  int occupiedCells = 0;     ///< occupied cells of the image
  int unknownCells = 0;      ///< unknown cells of the image
  int keptCells = 0;         ///< free cells of the cleaned free space (clutter filled in)
  int unreachableCells = 0;  ///< free cells not connected to the kept space at all
  int gapsClosed = 0;        ///< passages narrower than the robot that were closed
  int gapCells = 0;          ///< free cells in and behind them
  int spikesDropped = 0;     ///< dead-end free spikes narrower than the robot (laser rays)
  int spikeCells = 0;        ///< free cells in them
  int clutterDropped = 0;    ///< enclosed obstacles within maxClutterSize, removed
  int clutterCells = 0;      ///< their cells
  int obstaclesKept = 0;     ///< enclosed obstacles larger than that, kept as walls
  int wallsBefore = 0;       ///< straight runs of the cell boundary, before simplification
  int wallsAfter = 0;        ///< walls after simplification
};

/// The walls of the free space reachable from `options.inside` (module comment); `name` becomes
/// the map's name, the map's robot radius is `options.robotRadius`, no goal. Nullopt with
/// `error` set ("inside: ...", "robot-radius: ...") if the options are out of range or no place
/// fits the robot.
std::optional<Map> cleanOccupancyToMap(const OccupancyGrid& grid, const std::string& name,
                                       const BuildingImportOptions& options,
                                       BuildingImportReport& report, std::string& error);

/// A picture of the grid (free white, occupied black, unknown grey) with `walls` drawn over it
/// in red, `scale` >= 1 pixels per cell: RGBA8, row-major, top row first, `width` x `height`.
std::vector<uint8_t> drawWallsOverGrid(const OccupancyGrid& grid, const std::vector<Wall>& walls,
                                       int scale, int& width, int& height);

/// The report as a few lines of text (cells, gaps, spikes, clutter, walls before/after).
std::string formatBuildingReport(const BuildingImportReport& report, double resolution);

}  // namespace engine
