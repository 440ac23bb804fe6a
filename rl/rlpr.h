// RLPR, the Relative Line Position Representation ψ_S (book §6.3; docs/method.md): which of 13
// regions around the robot's bounding box contain a part of a wall segment. Robot frame:
// x forward, y left, metres.
#pragma once

#include <array>
#include <span>
#include <string>
#include <vector>

#include "rl/observation.h"
#include "rl/percept.h"

namespace rl {

/// RLPR grid and variant settings (defaults of docs/method.md; variants of book §6.3.3).
struct RlprConfig {
  double b = 0.2;        ///< half-width of the robot's bounding box, metres (robot radius)
  double dNear = 0.5;    ///< depth of the near regions R9..R13, metres
  double dRlpr = 2.5;    ///< RLPR range: segments are clipped to this disc, metres
  bool farOnly = false;  ///< variant: far bits R1..R8 only
  bool noBack = false;   ///< variant: drop the back regions R5, R6, R7
  bool counts = false;   ///< variant: τ̄ capped at kRlprMaxCount instead of booleans τ̄̄
};

/// Number of RLPR regions R1..R13.
inline constexpr int kRlprRegions = 13;
/// Cap of the counting variant: values 0..kRlprMaxCount.
inline constexpr int kRlprMaxCount = 2;

/// τ̄ per region, index 0..12 for R1..R13 (uncapped segment counts).
using RlprCounts = std::array<int, kRlprRegions>;

/// True iff point p (robot frame) lies in region R`region` (1..13), exactly as the region table of
/// docs/method.md.
bool rlprRegionContains(const RlprConfig& config, int region, const Vec2& p);

/// Clips segment s to the closed disc of radius config.dRlpr around the origin; false if
/// nothing of it lies within.
bool clipToRlprRange(const RlprConfig& config, const Segment& s, Segment& clipped);

/// τ(R, l): true iff the (clipped) segment has a point in region R`region` (1..13).
bool rlprOverlaps(const RlprConfig& config, int region, const Segment& s);

/// τ̄ for all 13 regions over a scene: segments clipped to dRlpr, then counted per region.
/// Allocation-free.
void rlprCounts(const RlprConfig& config, std::span<const Segment> segments, RlprCounts& counts);

/// One side of a region along one axis (f > c, f >= c, f < c or f <= c).
struct RlprBound {
  int axis = 0;  ///< 0 = x, 1 = y
  double c = 0.0;
  bool upper = false;
  bool strict = false;
};

/// A region as the conjunction of at most four bounds.
struct RlprRegionBounds {
  std::array<RlprBound, 4> bounds{};
  int n = 0;
};

/// The RLPR regions of one configuration, prepared once for the per-step counts (an observer
/// holds one; rlprCounts and computeRlpr build one per call).
class RlprGrid {
 public:
  /// The regions of `config`.
  explicit RlprGrid(const RlprConfig& config);
  /// The configuration.
  const RlprConfig& config() const { return config_; }
  /// τ̄ for all 13 regions, exactly as rlprCounts. Allocation-free.
  void counts(std::span<const Segment> segments, RlprCounts& counts) const;
  /// ψ_S of a scene into out.v[offset ..], exactly as writeRlpr of the counts, but counting each
  /// region only up to the value it can show (1, or kRlprMaxCount for the counting variant);
  /// returns the number of values written. Allocation-free.
  int write(std::span<const Segment> segments, Observation& out, int offset) const;

 private:
  /// τ̄ per region, each counted only up to cap[r] (0: not tested).
  void countRegions(std::span<const Segment> segments, const std::array<int, kRlprRegions>& cap,
                    RlprCounts& counts) const;

  RlprConfig config_;
  std::array<RlprRegionBounds, kRlprRegions> regions_{};
  /// Closed extent (lo, hi) of each of the five bands along either axis (infinite far sides).
  std::array<std::array<double, 2>, 5> bandBoxes_{};
  /// Each region's box shrunk by the grid's margin (x lo, x hi, y lo, y hi): an end strictly
  /// inside lies in the region whatever the rounding.
  std::array<std::array<double, 4>, kRlprRegions> inner_{};
  std::array<int, kRlprRegions> kept_{};  ///< kept region numbers 1..13, output order
  int keptCount_ = 0;
};

/// Region numbers (1..13) the variant keeps, in output order; returns how many.
int rlprKeptRegions(const RlprConfig& config, std::array<int, kRlprRegions>& regions);

/// Number of ψ_S dimensions of the variant (13 by default).
int rlprDims(const RlprConfig& config);

/// Largest value of one ψ_S dimension: 1, or kRlprMaxCount for the counting variant.
int rlprMaxValue(const RlprConfig& config);

/// Writes ψ_S = (τ̄̄(R1..R8), τ̄̄′(R9..R13)) (variant-reduced) from counts into
/// out.v[offset ..]; returns the number of values written. Does not touch out.n.
int writeRlpr(const RlprConfig& config, const RlprCounts& counts, Observation& out, int offset);

/// ψ_S of a scene into out (out.n = rlprDims, out.nc = 0). Allocation-free.
void computeRlpr(const RlprConfig& config, std::span<const Segment> segments, Observation& out);

/// Label of region R`region`: "R1" .. "R13".
std::string rlprRegionLabel(int region);

/// The 13 regions R1..R13 as convex polygons (counter-clockwise) in the robot frame, each cut to
/// the disc of radius `extent` (metres; arcs as chords of at most 5°), e.g. extent = dRlpr.
/// Index 0..12 for R1..R13; empty if a region has no area within the extent.
std::vector<std::vector<Vec2>> rlprRegionPolygons(const RlprConfig& config, double extent);

}  // namespace rl
