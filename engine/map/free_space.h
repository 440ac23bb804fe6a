// The free space of a map for a disc robot on a grid: cells whose centre is collision-free for
// a disc of the given radius, split into 4-connected components. The simulator samples start
// poses from the cells connected to a goal; map checks use it for reachability and enclosure.
#pragma once

#include <cstddef>
#include <vector>

#include "engine/map/map.h"

namespace engine {

/// Upper bound on grid cells; larger maps get a coarser grid (about 16 M cells, 64 MB).
inline constexpr std::size_t kFreeSpaceMaxCells = std::size_t{1} << 24;

/// A point inside a non-degenerate region: a disc's centre, the mean of a polygon's vertices
/// (inside for convex polygons; for others only a hint, e.g. where to show a label).
Vec2 regionAnchor(const Region& region);

/// One 4-connected component of collision-free cells.
struct FreeComponent {
  int cells = 0;               ///< number of cells
  double area = 0.0;           ///< m²
  bool touchesBorder = false;  ///< reaches the grid border, i.e. is not enclosed by walls
  bool hasGoal = false;        ///< contains a free cell of some goal region
  int firstCell = -1;          ///< lowest cell index in the component
};

/// Free space of a map for a disc robot, rasterised on a square grid.
class FreeSpace {
 public:
  /// Grid of `resolution` m cells over the map's walls and regions plus a margin; a cell is free
  /// iff its centre is farther than `radius` m from every wall and no wall passes through it (so
  /// free space never leaks through a wall at any resolution). Walls with non-finite points are
  /// ignored. If the grid would exceed `maxCells`, the cell size grows to fit.
  FreeSpace(const Map& map, double resolution, double radius,
            std::size_t maxCells = kFreeSpaceMaxCells);

  /// True iff p lies in a free cell connected to a goal.
  bool isFree(const Vec2& p) const;
  /// Free cells connected to a goal, ascending cell index.
  const std::vector<int>& freeCells() const { return freeCells_; }
  /// Centre of a cell in metres; cell = i + j * cols().
  Vec2 cellCenter(int cell) const;
  /// Cell edge in metres (the requested resolution unless the grid had to be coarsened).
  double cellSize() const { return cell_; }
  /// Area of the free cells connected to a goal, m².
  double area() const;
  /// True iff no free cell connected to a goal touches the grid border (walls enclose it).
  bool enclosed() const { return enclosed_; }

  /// Index of the cell containing p, -1 outside the grid.
  int cellAt(const Vec2& p) const;
  /// Grid columns (x).
  int cols() const { return cols_; }
  /// Grid rows (y).
  int rows() const { return rows_; }
  /// Lower-left corner of the grid in metres.
  const Vec2& origin() const { return origin_; }
  /// Component of a cell, -1 if the cell is blocked or outside the grid.
  int componentOf(int cell) const;
  /// All components, in order of their first cell.
  const std::vector<FreeComponent>& components() const { return components_; }
  /// Components holding a free cell of goal `goal` (index into map.goals).
  const std::vector<int>& goalComponents(int goal) const;
  /// Free cells connected to a goal whose centre lies inside `region`.
  std::vector<int> cellsIn(const Region& region) const;
  /// Free cells of any component whose centre lies inside `region` (a region smaller than a
  /// cell gets the cell under its centre, if free).
  std::vector<int> allFreeCellsIn(const Region& region) const;
  /// Cells to sample start poses from: freeCells() if `starts` is empty, else the free cells
  /// connected to a goal that lie in some start region.
  std::vector<int> startCells(const std::vector<Region>& starts) const;
  /// True iff goal `goal` can be reached from some start cell (starts empty: anywhere free).
  bool goalReachable(int goal, const std::vector<Region>& starts) const;

 private:
  void rasterise(const Map& map, double radius);
  void label();
  void markGoals(const Map& map);

  double cell_ = 0.05;
  int cols_ = 0;
  int rows_ = 0;
  Vec2 origin_ = Vec2::Zero();
  std::vector<int> component_;  ///< per cell, -1 blocked
  std::vector<FreeComponent> components_;
  std::vector<std::vector<int>> goalComponents_;
  std::vector<int> noComponents_;  ///< returned for an out-of-range goal index
  std::vector<int> freeCells_;
  bool enclosed_ = true;
};

}  // namespace engine
