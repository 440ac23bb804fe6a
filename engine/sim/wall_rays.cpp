// Why the exact answer is Box2D's (World::castRay: Box2D's float ray cast reports walls, the
// nearest by the exact double distance is kept). With coordinates within kMaxCoord, Box2D's
// float test of one wall is off the exact geometry by less than kFloatError metres across the
// wall, hence by less than kFloatError / sin(angle) along the ray or the wall. So:
// - a wall meeting the ray farther than kSure / sin from every end of the wall and the ray is
//   reported by Box2D exactly when it is hit, with a float distance within that of the exact one;
// - a wall farther than kSure from the ray is never reported;
// - Box2D keeps the exact-nearest wall W unless a wall it reports first has a smaller float
//   distance: no other wall may come within the tolerances of W's distance.
// Walls nearly along the ray (sin < kParallel) are decided by their distance to the ray alone.
// The walk visits the grid cells along the ray in order; every wall within kPad of a point of
// the ray lies in that point's cell, so walls of cells not yet visited are farther than kPad from
// the part of the ray walked so far, and when the nearest hit lies well inside that part (and no
// wall runs nearly along the ray) the rest of the ray cannot change the answer.
#include "engine/sim/wall_rays.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace engine {

namespace {

constexpr double kMaxCoord = 100.0;    // metres: float spacing there is 7.6e-6 m
constexpr double kFloatError = 5e-5;   // metres, Box2D's float error across a wall (bound)
constexpr double kSure = 1e-3;         // metres over the sine: 20 times kFloatError
constexpr double kMissed = kSure + 1e-9;  // metres from the ray's line: surely missed
constexpr double kParallel = 0.05;     // sine below which a wall counts as along the ray
constexpr double kPad = 1e-2;          // metres: walls are registered in the cells within this
constexpr size_t kMaxDirections = 16;  // more distinct wall directions: never stop a walk early
constexpr double kCell = 1.0;          // grid cell edge, metres (speed only)

static_assert(kFloatError < kSure && kFloatError / kParallel < kPad);

bool within(const Vec2& p, double bound) { return std::abs(p.x()) <= bound && std::abs(p.y()) <= bound; }

}  // namespace

WallRays::WallRays(const std::vector<Wall>& walls) {
  if (walls.empty()) return;
  exact_ = true;
  std::vector<std::array<Vec2, 2>> boxes;  // lo, hi
  boxes.reserve(walls.size());
  edges_.reserve(walls.size());
  for (const Wall& w : walls) {
    Edge ed{w.a, w.b, w.b - w.a, (w.b - w.a).norm()};
    edges_.push_back(ed);
    boxes.push_back({Vec2(w.a.cwiseMin(w.b).array() - kPad), Vec2(w.a.cwiseMax(w.b).array() + kPad)});
    exact_ = exact_ && within(w.a, kMaxCoord) && within(w.b, kMaxCoord);
    if (ed.len == 0.0 || directions_.size() > kMaxDirections) continue;
    // One direction per line orientation (u and -u are the same).
    Vec2 u = ed.e / ed.len;
    if (u.x() < 0.0 || (u.x() == 0.0 && u.y() < 0.0)) u = -u;
    const bool known = std::any_of(directions_.begin(), directions_.end(),
                                   [&](const Vec2& k) { return (k - u).norm() < 1e-9; });
    if (!known) directions_.push_back(u);
  }
  if (!exact_) return;
  Vec2 lo = boxes[0][0], hi = boxes[0][1];
  for (const auto& b : boxes) {
    lo = lo.cwiseMin(b[0]);
    hi = hi.cwiseMax(b[1]);
  }
  gridOrigin_ = lo;
  cell_ = kCell;
  nx_ = static_cast<int>(std::floor((hi.x() - lo.x()) / cell_)) + 1;
  ny_ = static_cast<int>(std::floor((hi.y() - lo.y()) / cell_)) + 1;
  auto cellOf = [&](double v, double o, int n) {
    return std::clamp(static_cast<int>(std::floor((v - o) / cell_)), 0, n - 1);
  };
  // Two passes (count, fill) into compressed rows.
  const size_t cells = static_cast<size_t>(nx_) * static_cast<size_t>(ny_);
  cellStart_.assign(cells + 1, 0);
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<uint32_t> fill(cellStart_.begin(), cellStart_.end() - 1);
    for (size_t i = 0; i < boxes.size(); ++i) {
      const int x0 = cellOf(boxes[i][0].x(), lo.x(), nx_), x1 = cellOf(boxes[i][1].x(), lo.x(), nx_);
      const int y0 = cellOf(boxes[i][0].y(), lo.y(), ny_), y1 = cellOf(boxes[i][1].y(), lo.y(), ny_);
      for (int iy = y0; iy <= y1; ++iy) {
        for (int ix = x0; ix <= x1; ++ix) {
          const size_t c = static_cast<size_t>(iy) * static_cast<size_t>(nx_) + static_cast<size_t>(ix);
          if (pass == 0) ++cellStart_[c + 1];
          else items_[fill[c]++] = static_cast<uint32_t>(i);
        }
      }
    }
    if (pass == 0) {
      for (size_t c = 0; c < cells; ++c) cellStart_[c + 1] += cellStart_[c];
      items_.resize(cellStart_[cells]);
    }
  }
}

bool WallRays::cast(const Vec2& origin, const Vec2& dir, double range, int& wall,
                    double& distance) const {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  wall = -1;
  distance = range;
  if (!exact_ || !(range > 0.0) || !within(origin, kMaxCoord) ||
      !within(origin + range * dir, kMaxCoord))
    return false;
  const Vec2 end = origin + range * dir;
  // A wall direction nearly along the ray: walk the whole ray.
  bool walkAll = directions_.size() > kMaxDirections;
  for (const Vec2& u : directions_) walkAll = walkAll || std::abs(cross(dir, u)) < kParallel;

  double best = kInf, bestTol = 0.0;
  double unsureFrom = kInf;  // the least distance minus tolerance of an undecided wall
  double othersFrom = kInf;  // ... of a hit wall other than the nearest
  auto visit = [&](int i) {
    const Edge& w = edges_[static_cast<size_t>(i)];
    if (w.len == 0.0 || i == wall) return;  // no Box2D edge; the nearest seen from another cell
    // Both ends farther than kSure from the ray's line, on the same side: surely missed, along
    // the ray or not (the tests below say the same after three divisions). kMissed exceeds kSure
    // by far more than the rounding of either computation.
    const double sa = cross(dir, w.a - origin), sb = cross(dir, w.b - origin);
    if ((sa > kMissed && sb > kMissed) || (sa < -kMissed && sb < -kMissed)) return;
    const double denom = cross(dir, w.e);
    if (std::abs(denom) < kParallel * w.len) {
      if (distanceSegmentSegment(origin, end, w.a, w.b) < kSure) unsureFrom = -kInf;
      return;
    }
    // The same distance as World's exact refinement (ray against the wall's line), and the
    // place along the wall, metres.
    const Vec2 v = w.a - origin;
    const double t = cross(v, w.e) / denom, s = cross(v, dir) / denom * w.len;
    const double tol = kSure * w.len / std::abs(denom);
    if (t < -tol || t > range + tol || s < -tol || s > w.len + tol) return;  // surely missed
    if (t < tol || t > range - tol || s < tol || s > w.len - tol) {
      unsureFrom = std::min(unsureFrom, t - tol);
      return;
    }
    if (t < best) {
      if (wall >= 0) othersFrom = std::min(othersFrom, best - bestTol);
      best = t;
      bestTol = tol;
      wall = i;
    } else {
      othersFrom = std::min(othersFrom, t - tol);
    }
  };

  // Amanatides & Woo over the lattice of the grid's cells; a cell outside the grid holds nothing.
  const double cell = cell_;
  int ix = static_cast<int>(std::floor((origin.x() - gridOrigin_.x()) / cell));
  int iy = static_cast<int>(std::floor((origin.y() - gridOrigin_.y()) / cell));
  const int stepX = dir.x() > 0.0 ? 1 : -1, stepY = dir.y() > 0.0 ? 1 : -1;
  auto firstBorder = [&](double o, double p, double d, int i) {
    return d == 0.0 ? kInf : (o + cell * (i + (d > 0.0 ? 1 : 0)) - p) / d;
  };
  double tMaxX = firstBorder(gridOrigin_.x(), origin.x(), dir.x(), ix);
  double tMaxY = firstBorder(gridOrigin_.y(), origin.y(), dir.y(), iy);
  const double tDeltaX = dir.x() == 0.0 ? kInf : cell / std::abs(dir.x());
  const double tDeltaY = dir.y() == 0.0 ? kInf : cell / std::abs(dir.y());
  for (;;) {
    if (ix >= 0 && ix < nx_ && iy >= 0 && iy < ny_) {
      const size_t c = static_cast<size_t>(iy) * static_cast<size_t>(nx_) + static_cast<size_t>(ix);
      for (uint32_t k = cellStart_[c]; k < cellStart_[c + 1]; ++k) visit(static_cast<int>(items_[k]));
    }
    const double exit = std::min(tMaxX, tMaxY);
    if (exit >= range) break;
    if (wall >= 0 && !walkAll && best + bestTol + kPad < exit) break;
    if (tMaxX < tMaxY) {
      ix += stepX;
      tMaxX += tDeltaX;
    } else {
      iy += stepY;
      tMaxY += tDeltaY;
    }
  }
  if (wall < 0) return unsureFrom == kInf;
  distance = best;
  return unsureFrom > best + bestTol && othersFrom > best + bestTol;
}

}  // namespace engine
