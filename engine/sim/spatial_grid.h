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
    // A box with more cells than there are items: scanning the items is cheaper.
    if (static_cast<size_t>(x1 - x0 + 1) * static_cast<size_t>(y1 - y0 + 1) > ranges_.size()) {
      for (size_t i = 0; i < ranges_.size(); ++i) {
        const CellRange& r = ranges_[i];
        if (r.x1 >= x0 && r.x0 <= x1 && r.y1 >= y0 && r.y0 <= y1) f(static_cast<int>(i));
      }
      return;
    }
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

  /// The cells a segment passes through, in order from its start (Amanatides & Woo, 1987).
  class CellWalk {
   public:
    /// The next cell (index into the grid); false when the walk is over.
    bool next(size_t& cell);

   private:
    friend class SpatialGrid;
    int ix_ = 0, iy_ = 0, ex_ = 0, ey_ = 0, stepX_ = 0, stepY_ = 0, nx_ = 0, left_ = 0;
    double tMaxX_ = 0.0, tMaxY_ = 0.0, tDeltaX_ = 0.0, tDeltaY_ = 0.0;
  };
  /// Starts a walk along segment a-b (the part inside the grid).
  CellWalk walk(const Vec2& a, const Vec2& b) const;

  /// Calls f(index) for the items of each cell the segment a-b passes through (an item may come
  /// more than once) until f returns true; returns whether it did. Never allocates.
  template <class F>
  bool anyAlong(const Vec2& a, const Vec2& b, F&& f) const {
    CellWalk w = walk(a, b);
    size_t c = 0;
    while (w.next(c))
      for (uint32_t k = cellStart_[c]; k < cellStart_[c + 1]; ++k)
        if (f(static_cast<int>(items_[k]))) return true;
    return false;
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
