#include "engine/sim/spatial_grid.h"

#include <cassert>
#include <cmath>
#include <limits>

namespace engine {

SpatialGrid::SpatialGrid(const std::vector<Box>& boxes, const GridConfig& config) {
  assert(config.cell > 0.0 && config.maxCellsPerAxis > 0);
  if (boxes.empty()) return;
  // Extent of all boxes.
  Vec2 lo = boxes[0].lo, hi = boxes[0].hi;
  for (const Box& b : boxes) {
    lo = lo.cwiseMin(b.lo);
    hi = hi.cwiseMax(b.hi);
  }
  origin_ = lo;
  double extent = std::max(hi.x() - lo.x(), hi.y() - lo.y());
  cell_ = std::max(config.cell, extent / static_cast<double>(config.maxCellsPerAxis));
  nx_ = std::max(1, static_cast<int>(std::floor((hi.x() - lo.x()) / cell_)) + 1);
  ny_ = std::max(1, static_cast<int>(std::floor((hi.y() - lo.y()) / cell_)) + 1);

  // Two passes (count, fill) into compressed rows.
  size_t cells = static_cast<size_t>(nx_) * static_cast<size_t>(ny_);
  ranges_.resize(boxes.size());
  std::vector<uint32_t> count(cells + 1, 0);
  for (size_t i = 0; i < boxes.size(); ++i) {
    CellRange& r = ranges_[i];
    r = {cellX(boxes[i].lo.x()), cellY(boxes[i].lo.y()), cellX(boxes[i].hi.x()),
         cellY(boxes[i].hi.y())};
    for (int iy = r.y0; iy <= r.y1; ++iy)
      for (int ix = r.x0; ix <= r.x1; ++ix)
        ++count[static_cast<size_t>(iy) * static_cast<size_t>(nx_) + static_cast<size_t>(ix)];
  }
  cellStart_.assign(cells + 1, 0);
  for (size_t c = 0; c < cells; ++c) cellStart_[c + 1] = cellStart_[c] + count[c];
  items_.resize(cellStart_[cells]);
  std::vector<uint32_t> fill(cellStart_.begin(), cellStart_.end() - 1);
  for (size_t i = 0; i < boxes.size(); ++i) {
    const CellRange& r = ranges_[i];
    for (int iy = r.y0; iy <= r.y1; ++iy)
      for (int ix = r.x0; ix <= r.x1; ++ix)
        items_[fill[static_cast<size_t>(iy) * static_cast<size_t>(nx_) +
                    static_cast<size_t>(ix)]++] = static_cast<uint32_t>(i);
  }
}

int SpatialGrid::cellX(double x) const {
  double c = std::floor((x - origin_.x()) / cell_);
  return static_cast<int>(std::clamp(c, 0.0, static_cast<double>(nx_ - 1)));
}

int SpatialGrid::cellY(double y) const {
  double c = std::floor((y - origin_.y()) / cell_);
  return static_cast<int>(std::clamp(c, 0.0, static_cast<double>(ny_ - 1)));
}

bool SpatialGrid::cellRange(const Vec2& lo, const Vec2& hi, int& x0, int& y0, int& x1,
                            int& y1) const {
  // A query box that misses the grid's extent has no candidates.
  double gx1 = origin_.x() + cell_ * nx_, gy1 = origin_.y() + cell_ * ny_;
  if (hi.x() < origin_.x() || hi.y() < origin_.y() || lo.x() > gx1 || lo.y() > gy1) return false;
  x0 = cellX(lo.x());
  y0 = cellY(lo.y());
  x1 = cellX(hi.x());
  y1 = cellY(hi.y());
  return true;
}

SpatialGrid::CellWalk SpatialGrid::walk(const Vec2& a, const Vec2& b) const {
  CellWalk w;
  if (items_.empty()) return w;
  // Clip the segment to the grid rectangle (Liang-Barsky).
  const Vec2 d = b - a;
  const Vec2 hi = origin_ + cell_ * Vec2(nx_, ny_);
  double t0 = 0.0, t1 = 1.0;
  for (int k = 0; k < 2; ++k) {
    if (d[k] == 0.0) {
      if (a[k] < origin_[k] || a[k] > hi[k]) return w;
      continue;
    }
    double ta = (origin_[k] - a[k]) / d[k], tb = (hi[k] - a[k]) / d[k];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  if (t0 > t1) return w;
  const Vec2 p = a + t0 * d, q = a + t1 * d;
  w.ix_ = cellX(p.x());
  w.iy_ = cellY(p.y());
  const int ex = cellX(q.x()), ey = cellY(q.y());
  w.ex_ = ex;
  w.ey_ = ey;
  w.nx_ = nx_;
  w.left_ = std::abs(ex - w.ix_) + std::abs(ey - w.iy_) + 1;
  // Parameter (along d) of the next cell border in x and y, and between borders.
  const double inf = std::numeric_limits<double>::infinity();
  w.stepX_ = ex > w.ix_ ? 1 : -1;
  w.stepY_ = ey > w.iy_ ? 1 : -1;
  if (d.x() != 0.0) {
    double border = origin_.x() + cell_ * (w.ix_ + (d.x() > 0.0 ? 1 : 0));
    w.tMaxX_ = (border - a.x()) / d.x();
    w.tDeltaX_ = cell_ / std::abs(d.x());
  } else {
    w.tMaxX_ = w.tDeltaX_ = inf;
  }
  if (d.y() != 0.0) {
    double border = origin_.y() + cell_ * (w.iy_ + (d.y() > 0.0 ? 1 : 0));
    w.tMaxY_ = (border - a.y()) / d.y();
    w.tDeltaY_ = cell_ / std::abs(d.y());
  } else {
    w.tMaxY_ = w.tDeltaY_ = inf;
  }
  return w;
}

bool SpatialGrid::CellWalk::next(size_t& cell) {
  if (left_ <= 0) return false;
  cell = static_cast<size_t>(iy_) * static_cast<size_t>(nx_) + static_cast<size_t>(ix_);
  if (--left_ > 0) {
    // Step across whichever border comes first, never past the end cell in either axis.
    if (iy_ == ey_ || (ix_ != ex_ && tMaxX_ < tMaxY_)) {
      ix_ += stepX_;
      tMaxX_ += tDeltaX_;
    } else {
      iy_ += stepY_;
      tMaxY_ += tDeltaY_;
    }
  }
  return true;
}

}  // namespace engine
