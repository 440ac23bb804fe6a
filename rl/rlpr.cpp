// RLPR ψ_S (book §6.3.1-6.3.3; docs/method.md).
#include "rl/rlpr.h"

#include <algorithm>
#include <bit>
#include <cassert>
#include <cmath>
#include <limits>
#include <numbers>

namespace rl {
namespace {

using Bound = RlprBound;
using RegionBounds = RlprRegionBounds;

// Margin of RlprGrid's box tests, metres: far above the rounding of the clipped ends and of
// the crossings overlapsOn computes, far below any region's extent.
constexpr double kGridMargin = 1e-9;

// The five interval kinds of the region table (docs/method.md) along one axis.
enum class Band { kPos, kMid, kNeg, kNearPos, kNearNeg };

// (x band, y band) of R1..R13, rows of the region table.
constexpr std::array<std::array<Band, 2>, kRlprRegions> kRegionBands = {{
    {Band::kPos, Band::kPos},          // R1 front-left
    {Band::kPos, Band::kMid},          // R2 front
    {Band::kPos, Band::kNeg},          // R3 front-right
    {Band::kMid, Band::kNeg},          // R4 right
    {Band::kNeg, Band::kNeg},          // R5 back-right
    {Band::kNeg, Band::kMid},          // R6 back
    {Band::kNeg, Band::kPos},          // R7 back-left
    {Band::kMid, Band::kPos},          // R8 left
    {Band::kMid, Band::kNearPos},      // R9 near left
    {Band::kNearPos, Band::kNearPos},  // R10 near front-left
    {Band::kNearPos, Band::kMid},      // R11 near front
    {Band::kNearPos, Band::kNearNeg},  // R12 near front-right
    {Band::kMid, Band::kNearNeg},      // R13 near right
}};

// Appends the bounds of one band: kPos is f > b, kMid |f| <= b, kNearPos b < f <= b + dNear.
void addBand(const RlprConfig& cfg, Band band, int axis, RegionBounds& rb) {
  const double b = cfg.b;
  const double edge = cfg.b + cfg.dNear;
  auto add = [&](double c, bool upper, bool strict) {
    rb.bounds[rb.n++] = {axis, c, upper, strict};
  };
  switch (band) {
    case Band::kPos:
      add(b, false, true);
      break;
    case Band::kMid:
      add(-b, false, false);
      add(b, true, false);
      break;
    case Band::kNeg:
      add(-b, true, true);
      break;
    case Band::kNearPos:
      add(b, false, true);
      add(edge, true, false);
      break;
    case Band::kNearNeg:
      add(-edge, false, false);
      add(-b, true, true);
      break;
  }
}

RegionBounds regionBounds(const RlprConfig& cfg, int region) {
  assert(region >= 1 && region <= kRlprRegions);
  RegionBounds rb;
  const auto& bands = kRegionBands[static_cast<size_t>(region - 1)];
  addBand(cfg, bands[0], 0, rb);
  addBand(cfg, bands[1], 1, rb);
  return rb;
}

bool satisfies(const Bound& bd, double f) {
  if (bd.upper) return bd.strict ? f < bd.c : f <= bd.c;
  return bd.strict ? f > bd.c : f >= bd.c;
}

// A parameter interval of a segment with open or closed ends.
struct Interval {
  double lo = 0.0, hi = 1.0;
  bool loOpen = false, hiOpen = false;

  void raiseLo(double t, bool open) {
    if (t > lo) {
      lo = t;
      loOpen = open;
    } else if (t == lo) {
      loOpen = loOpen || open;
    }
  }
  void lowerHi(double t, bool open) {
    if (t < hi) {
      hi = t;
      hiOpen = open;
    } else if (t == hi) {
      hiOpen = hiOpen || open;
    }
  }
  bool empty() const { return lo > hi || (lo == hi && (loOpen || hiOpen)); }
};

// Parameter range [t0, t1] of segment s within the closed RLPR disc; false if none.
bool clipParams(const RlprConfig& cfg, const Segment& s, double& t0, double& t1) {
  const double r2 = cfg.dRlpr * cfg.dRlpr;
  const double ca = s.a.squaredNorm() - r2;
  const double cb = s.b.squaredNorm() - r2;
  t0 = 0.0;
  t1 = 1.0;
  // The disc is convex: both ends inside means all of it (exact, no rounding).
  if (ca <= 0.0 && cb <= 0.0) return true;
  const Vec2 d = s.b - s.a;
  const double qa = d.squaredNorm();
  if (qa <= 0.0) return false;  // a point outside the disc
  // |a + t d|^2 = r^2  <=>  qa t^2 + 2 hb t + ca = 0.
  const double hb = s.a.dot(d);
  const double disc = hb * hb - qa * ca;
  if (disc < 0.0) return false;
  const double sq = std::sqrt(disc);
  if (ca > 0.0) t0 = std::max(0.0, (-hb - sq) / qa);
  if (cb > 0.0) t1 = std::min(1.0, (-hb + sq) / qa);
  return t0 <= t1;
}

// τ(R, l) on the parameter range [t0, t1] of segment s: intersects the half-open intervals
// each bound admits along s (f(t) = f0 + t df).
bool overlapsOn(const RegionBounds& rb, const Segment& s, double t0, double t1) {
  Interval iv{t0, t1, false, false};
  for (int i = 0; i < rb.n; ++i) {
    const Bound& bd = rb.bounds[static_cast<size_t>(i)];
    const double f0 = s.a[bd.axis];
    const double df = s.b[bd.axis] - f0;
    if (df == 0.0) {
      if (!satisfies(bd, f0)) return false;
      continue;
    }
    const double ts = (bd.c - f0) / df;
    // f grows with t: a lower bound cuts from below, an upper bound from above; else swapped.
    if ((df > 0.0) != bd.upper) {
      iv.raiseLo(ts, bd.strict);
    } else {
      iv.lowerHi(ts, bd.strict);
    }
    if (iv.empty()) return false;
  }
  return true;
}

// Sutherland-Hodgman: clips a polygon by the half-plane left of the directed line p->q.
void clipLeftOf(const Vec2& p, const Vec2& q, std::vector<Vec2>& poly) {
  if (poly.empty()) return;
  std::vector<Vec2> out;
  const Vec2 dir = q - p;
  auto side = [&](const Vec2& v) { return dir.x() * (v.y() - p.y()) - dir.y() * (v.x() - p.x()); };
  for (size_t i = 0; i < poly.size(); ++i) {
    const Vec2& cur = poly[i];
    const Vec2& nxt = poly[(i + 1) % poly.size()];
    const double sc = side(cur), sn = side(nxt);
    if (sc >= 0.0) out.push_back(cur);
    if ((sc >= 0.0) != (sn >= 0.0)) out.push_back(cur + (sc / (sc - sn)) * (nxt - cur));
  }
  poly.swap(out);
}

// Extent of one band along its axis, far bands cut at +-extent.
void bandRange(const RlprConfig& cfg, Band band, double extent, double& lo, double& hi) {
  const double edge = cfg.b + cfg.dNear;
  switch (band) {
    case Band::kPos:
      lo = cfg.b;
      hi = extent;
      break;
    case Band::kMid:
      lo = -cfg.b;
      hi = cfg.b;
      break;
    case Band::kNeg:
      lo = -extent;
      hi = -cfg.b;
      break;
    case Band::kNearPos:
      lo = cfg.b;
      hi = edge;
      break;
    case Band::kNearNeg:
      lo = -edge;
      hi = -cfg.b;
      break;
  }
}

}  // namespace

bool rlprRegionContains(const RlprConfig& config, int region, const Vec2& p) {
  const RegionBounds rb = regionBounds(config, region);
  for (int i = 0; i < rb.n; ++i) {
    const Bound& bd = rb.bounds[static_cast<size_t>(i)];
    if (!satisfies(bd, p[bd.axis])) return false;
  }
  return true;
}

bool clipToRlprRange(const RlprConfig& config, const Segment& s, Segment& clipped) {
  double t0 = 0.0, t1 = 1.0;
  if (!clipParams(config, s, t0, t1)) return false;
  const Vec2 d = s.b - s.a;
  clipped.a = t0 == 0.0 ? s.a : Vec2(s.a + t0 * d);
  clipped.b = t1 == 1.0 ? s.b : Vec2(s.a + t1 * d);
  return true;
}

bool rlprOverlaps(const RlprConfig& config, int region, const Segment& s) {
  double t0 = 0.0, t1 = 1.0;
  if (!clipParams(config, s, t0, t1)) return false;
  return overlapsOn(regionBounds(config, region), s, t0, t1);
}

RlprGrid::RlprGrid(const RlprConfig& config) : config_(config) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  for (size_t r = 0; r < regions_.size(); ++r)
    regions_[r] = regionBounds(config, static_cast<int>(r) + 1);
  keptCount_ = rlprKeptRegions(config, kept_);
  for (int k = 0; k < 5; ++k)
    bandRange(config, static_cast<Band>(k), kInf, bandBoxes_[static_cast<size_t>(k)][0],
              bandBoxes_[static_cast<size_t>(k)][1]);
  for (size_t r = 0; r < regions_.size(); ++r) {
    const auto& x = bandBoxes_[static_cast<size_t>(kRegionBands[r][0])];
    const auto& y = bandBoxes_[static_cast<size_t>(kRegionBands[r][1])];
    inner_[r] = {x[0] + kGridMargin, x[1] - kGridMargin, y[0] + kGridMargin, y[1] - kGridMargin};
  }
}

namespace {

// The regions (bit r for R(r + 1)) whose band along `axis` (0 = x, 1 = y) is each of the five.
constexpr std::array<unsigned, 5> bandRegions(int axis) {
  std::array<unsigned, 5> m{};
  for (size_t r = 0; r < kRegionBands.size(); ++r)
    m[static_cast<size_t>(kRegionBands[r][static_cast<size_t>(axis)])] |= 1u << r;
  return m;
}
constexpr std::array<unsigned, 5> kXBandRegions = bandRegions(0);
constexpr std::array<unsigned, 5> kYBandRegions = bandRegions(1);

}  // namespace

// Counts, per region, the segments that overlap it, up to `cap[r]` (a region at its cap is not
// tested again). The clipped segment's box against the region's box rejects most pairs; the
// margin keeps the reject from deciding a boundary case. The box test is decided per band and
// axis (a region's box is the product of its two bands' extents), and only the regions it
// passes are visited, in ascending order. A region that holds an end of the clipped segment by
// more than the margin on every side overlaps it: overlapsOn's interval keeps that end (each
// bound's crossing lies beyond the margin along the segment, far above the rounding of the end
// and of the crossing), so it is counted without overlapsOn's division per bound.
void RlprGrid::countRegions(std::span<const Segment> segments,
                            const std::array<int, kRlprRegions>& cap, RlprCounts& counts) const {
  constexpr double kMargin = kGridMargin;
  counts.fill(0);
  unsigned open = 0;  // regions below their cap
  for (size_t r = 0; r < regions_.size(); ++r)
    if (cap[r] > 0) open |= 1u << r;
  for (const Segment& s : segments) {
    if (open == 0) break;
    double t0 = 0.0, t1 = 1.0;
    if (!clipParams(config_, s, t0, t1)) continue;
    const Vec2 d = s.b - s.a;
    const Vec2 p0 = s.a + t0 * d, p1 = s.a + t1 * d;
    const Vec2 lo = p0.cwiseMin(p1).array() - kMargin, hi = p0.cwiseMax(p1).array() + kMargin;
    unsigned xr = 0, yr = 0;
    for (size_t k = 0; k < bandBoxes_.size(); ++k) {
      const auto& bb = bandBoxes_[k];
      if (!(hi.x() < bb[0] || lo.x() > bb[1])) xr |= kXBandRegions[k];
      if (!(hi.y() < bb[0] || lo.y() > bb[1])) yr |= kYBandRegions[k];
    }
    for (unsigned todo = xr & yr & open; todo != 0; todo &= todo - 1) {
      const auto r = static_cast<size_t>(std::countr_zero(todo));
      const auto& in = inner_[r];
      auto holds = [&in](const Vec2& p) {
        return p.x() > in[0] && p.x() < in[1] && p.y() > in[2] && p.y() < in[3];
      };
      const bool overlaps = holds(p0) || holds(p1) || overlapsOn(regions_[r], s, t0, t1);
      if (overlaps && ++counts[r] >= cap[r]) open &= ~(1u << r);
    }
  }
}

void RlprGrid::counts(std::span<const Segment> segments, RlprCounts& counts) const {
  std::array<int, kRlprRegions> cap;
  cap.fill(std::numeric_limits<int>::max());
  countRegions(segments, cap, counts);
}

int RlprGrid::write(std::span<const Segment> segments, Observation& out, int offset) const {
  assert(offset >= 0 && offset + keptCount_ <= kMaxDims);
  // Regions not kept by the variant need no test at all.
  std::array<int, kRlprRegions> cap;
  cap.fill(0);
  const int most = config_.counts ? kRlprMaxCount : 1;
  for (int i = 0; i < keptCount_; ++i)
    cap[static_cast<size_t>(kept_[static_cast<size_t>(i)] - 1)] = most;
  RlprCounts counts;
  countRegions(segments, cap, counts);
  for (int i = 0; i < keptCount_; ++i) {
    const int c = counts[static_cast<size_t>(kept_[static_cast<size_t>(i)] - 1)];
    out.v[static_cast<size_t>(offset + i)] = static_cast<int16_t>(c);
  }
  return keptCount_;
}

void rlprCounts(const RlprConfig& config, std::span<const Segment> segments, RlprCounts& counts) {
  RlprGrid(config).counts(segments, counts);
}

int rlprKeptRegions(const RlprConfig& config, std::array<int, kRlprRegions>& regions) {
  int n = 0;
  const int last = config.farOnly ? 8 : kRlprRegions;
  for (int r = 1; r <= last; ++r) {
    if (config.noBack && r >= 5 && r <= 7) continue;
    regions[static_cast<size_t>(n++)] = r;
  }
  return n;
}

int rlprDims(const RlprConfig& config) {
  std::array<int, kRlprRegions> regions{};
  return rlprKeptRegions(config, regions);
}

int rlprMaxValue(const RlprConfig& config) { return config.counts ? kRlprMaxCount : 1; }

int writeRlpr(const RlprConfig& config, const RlprCounts& counts, Observation& out, int offset) {
  std::array<int, kRlprRegions> regions{};
  const int n = rlprKeptRegions(config, regions);
  assert(offset >= 0 && offset + n <= kMaxDims);
  for (int i = 0; i < n; ++i) {
    const int c = counts[static_cast<size_t>(regions[static_cast<size_t>(i)] - 1)];
    const int value = config.counts ? std::min(c, kRlprMaxCount) : (c > 0 ? 1 : 0);
    out.v[static_cast<size_t>(offset + i)] = static_cast<int16_t>(value);
  }
  return n;
}

void computeRlpr(const RlprConfig& config, std::span<const Segment> segments, Observation& out) {
  out.n = RlprGrid(config).write(segments, out, 0);
  out.nc = 0;
}

std::string rlprRegionLabel(int region) {
  // Appended, not "R" + to_string(): GCC 12 misreports -Wrestrict on the latter.
  std::string label = "R";
  label += std::to_string(region);
  return label;
}

std::vector<std::vector<Vec2>> rlprRegionPolygons(const RlprConfig& config, double extent) {
  // The disc of radius extent as a counter-clockwise polygon of chords of at most 5 degrees.
  constexpr int kChords = 72;
  std::vector<Vec2> disc;
  for (int i = 0; i < kChords; ++i) {
    const double a = 2.0 * std::numbers::pi * static_cast<double>(i) / kChords;
    disc.emplace_back(extent * std::cos(a), extent * std::sin(a));
  }
  std::vector<std::vector<Vec2>> polys(kRlprRegions);
  for (int r = 0; r < kRlprRegions; ++r) {
    const auto& bands = kRegionBands[static_cast<size_t>(r)];
    double x0 = 0, x1 = 0, y0 = 0, y1 = 0;
    bandRange(config, bands[0], extent, x0, x1);
    bandRange(config, bands[1], extent, y0, y1);
    if (!(x0 < x1 && y0 < y1)) continue;
    std::vector<Vec2> poly = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
    for (int i = 0; i < kChords; ++i)
      clipLeftOf(disc[static_cast<size_t>(i)], disc[static_cast<size_t>((i + 1) % kChords)], poly);
    if (poly.size() >= 3) polys[static_cast<size_t>(r)] = std::move(poly);
  }
  return polys;
}

}  // namespace rl
