// A uniform grid over axis-aligned boxes (walls, landmarks), so that "what is near here" costs
// the same in a small room and in a large office floor.
#pragma once

#include <cstdint>
#include <vector>

#include "engine/geom/geometry.h"

namespace engine {

/// An axis-aligned box in metres.
struct Box {
  Vec2 lo = Vec2::Zero();
  Vec2 hi = Vec2::Zero();
};

/// Parameters of a spatial grid.
struct GridConfig {
  double cell = 1.0;          ///< cell edge, metres (performance only, never changes results)
  int maxCellsPerAxis = 4096; ///< the cell grows on huge maps so memory stays bounded
};

/// Items (by index) registered in every cell their box overlaps; queries report each item once.
class SpatialGrid {
 public:
  SpatialGrid() = default;
  /// Indexes items 0..boxes.size()-1 by their boxes.
  explicit SpatialGrid(const std::vector<Box>& boxes, const GridConfig& config = {});

  /// Calls f(index) once for every item whose cells overlap the query box [lo, hi].
  /// Candidates only: callers test the exact geometry. Never allocates.
  template <class F>
  void forEachNear(const Vec2& lo, const Vec2& hi, F&& f) const {
    if (items_.empty()) return;
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    if (!cellRange(lo, hi, x0, y0, x1, y1)) return;
    for (int iy = y0; iy <= y1; ++iy) {
      for (int ix = x0; ix <= x1; ++ix) {
        size_t c = static_cast<size_t>(iy) * static_cast<size_t>(nx_) + static_cast<size_t>(ix);
        for (uint32_t k = cellStart_[c]; k < cellStart_[c + 1]; ++k) {
          uint32_t item = items_[k];
          const CellRange& r = ranges_[item];
          // Report the item only from the first query cell (row-major) it occupies.
          if (ix == std::max(x0, r.x0) && iy == std::max(y0, r.y0)) f(static_cast<int>(item));
        }
      }
    }
  }

  /// Number of indexed items.
  int size() const { return static_cast<int>(ranges_.size()); }
  /// Cell edge actually used, metres.
  double cell() const { return cell_; }

 private:
  struct CellRange {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  };
  bool cellRange(const Vec2& lo, const Vec2& hi, int& x0, int& y0, int& x1, int& y1) const;
  int cellX(double x) const;
  int cellY(double y) const;

  Vec2 origin_ = Vec2::Zero();
  double cell_ = 1.0;
  int nx_ = 0, ny_ = 0;
  std::vector<uint32_t> cellStart_;  ///< CSR offsets, nx*ny+1 entries
  std::vector<uint32_t> items_;      ///< item indices per cell
  std::vector<CellRange> ranges_;    ///< per item: its cell rectangle
};

}  // namespace engine
