// Small raster helpers shared by the free-space grid and the ROS map export: which grid cells a
// wall touches. A grid has `cols` x `rows` square cells of edge `cell` metres; cell (i, j) spans
// [origin.x + i*cell, origin.x + (i+1)*cell] x [origin.y + j*cell, origin.y + (j+1)*cell].
#pragma once

#include <algorithm>
#include <cmath>

#include "engine/geom/geometry.h"

namespace engine {

/// True iff segment ab has a point in the closed axis-aligned box [lo, hi] (Liang-Barsky clip).
inline bool segmentHitsBox(const Vec2& a, const Vec2& b, const Vec2& lo, const Vec2& hi) {
  double t0 = 0.0, t1 = 1.0;
  const Vec2 d = b - a;
  for (int k = 0; k < 2; ++k) {
    if (d[k] == 0.0) {
      if (a[k] < lo[k] || a[k] > hi[k]) return false;
      continue;
    }
    double ta = (lo[k] - a[k]) / d[k], tb = (hi[k] - a[k]) / d[k];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}

/// Calls f(i, j) for every in-grid cell that segment ab touches or whose centre lies within
/// `reach` metres of it; `reach` = 0 gives the cells the segment passes through.
template <class F>
void forEachCellNearSegment(const Vec2& a, const Vec2& b, double reach, const Vec2& origin,
                            double cell, int cols, int rows, F&& f) {
  if (!a.allFinite() || !b.allFinite() || cols <= 0 || rows <= 0) return;
  const double pad = reach + cell;
  auto clampIndex = [](double v, int n) {
    return static_cast<int>(std::clamp(std::floor(v), 0.0, static_cast<double>(n - 1)));
  };
  const int i0 = clampIndex((std::min(a.x(), b.x()) - pad - origin.x()) / cell, cols);
  const int i1 = clampIndex((std::max(a.x(), b.x()) + pad - origin.x()) / cell, cols);
  const int j0 = clampIndex((std::min(a.y(), b.y()) - pad - origin.y()) / cell, rows);
  const int j1 = clampIndex((std::max(a.y(), b.y()) + pad - origin.y()) / cell, rows);
  for (int j = j0; j <= j1; ++j) {
    for (int i = i0; i <= i1; ++i) {
      const Vec2 lo(origin.x() + i * cell, origin.y() + j * cell);
      const Vec2 hi = lo + Vec2(cell, cell);
      const Vec2 centre = 0.5 * (lo + hi);
      if (distancePointSegment(centre, a, b) <= reach || segmentHitsBox(a, b, lo, hi)) f(i, j);
    }
  }
}

}  // namespace engine
