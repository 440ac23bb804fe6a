// RLPR ψ_S on hand-built scenes (book §6.3): each scene with its expected bit vector written out,
// in the order (R1..R8, R9..R13). Defaults b = 0.2, dNear = 0.5 (near edge 0.7), dRlpr = 2.5.
#include "rl/rlpr.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <ostream>
#include <random>
#include <string>
#include <vector>

#include "base/random.h"

namespace rl {
namespace {

Segment seg(double x1, double y1, double x2, double y2) { return {Vec2(x1, y1), Vec2(x2, y2)}; }

// ψ_S of a scene as a digit string, e.g. "1011101100000".
std::string rlprString(const RlprConfig& config, const std::vector<Segment>& scene) {
  Observation o;
  computeRlpr(config, scene, o);
  std::string s;
  for (int i = 0; i < o.n; ++i) s += std::to_string(o.v[static_cast<size_t>(i)]);
  return s;
}

struct Scene {
  std::string name;
  std::vector<Segment> segments;
  std::string expected;
  RlprConfig config{};
};

// gtest prints a failing parameter by its name.
void PrintTo(const Scene& s, std::ostream* os) { *os << s.name; }

const double kEdge = RlprConfig{}.b + RlprConfig{}.dNear;  // x or y = b + dNear

RlprConfig withRange(double range) {
  RlprConfig c;
  c.dRlpr = range;
  return c;
}
RlprConfig withB(double b) {
  RlprConfig c;
  c.b = b;
  return c;
}

std::vector<Scene> scenes() {
  const std::vector<Segment> corridor = {seg(-5, 1, 5, 1), seg(-5, -1, 5, -1)};
  const std::vector<Segment> narrow = {seg(-5, 0.5, 5, 0.5), seg(-5, -0.5, 5, -0.5)};
  const std::vector<Segment> deadEnd = {seg(-5, 0.6, 0.5, 0.6), seg(-5, -0.6, 0.5, -0.6),
                                        seg(0.5, -0.6, 0.5, 0.6)};
  RlprConfig farOnly, noBack, both, counts;
  farOnly.farOnly = true;
  noBack.noBack = true;
  both.farOnly = both.noBack = true;
  counts.counts = true;
  //                     R1..R8   R9..R13
  return {
      {"Empty", {}, "0000000000000"},
      {"Corridor", corridor, "1011101100000"},
      {"NarrowCorridor", narrow, "1011101111011"},
      {"CornerLeftAndAhead", {seg(-3, 1, 1.5, 1), seg(1.5, -3, 1.5, 1)}, "1110001100000"},
      {"TJunction", {seg(-5, 1, -1, 1), seg(-5, -1, -1, -1), seg(1, -5, 1, 5)}, "1110101000000"},
      {"DoorwayAhead", {seg(1, 0.5, 1, 3), seg(1, -3, 1, -0.5)}, "1010000000000"},
      {"DeadEnd", deadEnd, "1111101111111"},
      {"NearLeftR9", {seg(-0.1, 0.5, 0.1, 0.5)}, "0000000110000"},
      {"NearFrontLeftR10", {seg(0.4, 0.4, 0.5, 0.5)}, "1000000001000"},
      {"NearFrontR11", {seg(0.5, -0.1, 0.5, 0.1)}, "0100000000100"},
      {"NearFrontRightR12", {seg(0.4, -0.4, 0.5, -0.5)}, "0010000000010"},
      {"NearRightR13", {seg(-0.1, -0.5, 0.1, -0.5)}, "0001000000001"},
      // Boundaries: |x| <= b and |y| <= b are closed, x > b and y > b open.
      {"OnXEqualsB", {seg(0.2, 0.5, 0.2, 1.0)}, "0000000110000"},
      {"OnXEqualsBThroughSides", {seg(0.2, -1, 0.2, 1)}, "0001000110001"},
      {"OnXEqualsMinusB", {seg(-0.2, -1, -0.2, -0.5)}, "0001000000001"},
      {"OnYEqualsB", {seg(0.5, 0.2, 2, 0.2)}, "0100000000100"},
      {"OnYEqualsMinusB", {seg(0.5, -0.2, 2, -0.2)}, "0100000000100"},
      {"OnYEqualsMinusBBehind", {seg(-2, -0.2, -0.5, -0.2)}, "0000010000000"},
      {"OnXEqualsBPlusDNear", {seg(kEdge, -0.1, kEdge, 0.1)}, "0100000000100"},
      {"JustBeyondBPlusDNear", {seg(kEdge + 1e-9, -0.1, kEdge + 1e-9, 0.1)}, "0100000000000"},
      {"OnYEqualsBPlusDNear", {seg(-0.1, kEdge, 0.1, kEdge)}, "0000000110000"},
      {"JustBeyondYEqualsBPlusDNear",
       {seg(-0.1, kEdge + 1e-9, 0.1, kEdge + 1e-9)},
       "0000000100000"},
      {"EndpointOnXEqualsB", {seg(1, 0.5, 0.2, 0.5)}, "1000000111000"},
      {"EndsOnNearEdge", {seg(1.5, 0, kEdge, 0)}, "0100000000100"},
      {"InsideBoxEndingOnX", {seg(0, 0, 0.2, 0)}, "0000000000000"},
      {"PokesOutOfBox", {seg(0, 0, 0.2 + 1e-12, 0)}, "0100000000100"},
      // Segments crossing several regions.
      {"VerticalThroughFrontNear", {seg(0.5, 1, 0.5, -1)}, "1110000001110"},
      {"HorizontalLeftNear", {seg(-2, 0.5, 2, 0.5)}, "1000001111000"},
      {"DiagonalThroughCorners", {seg(-1, -1, 1, 1)}, "1000100001000"},
      {"InsideBoxOnly", {seg(0, -0.1, 0, 0.1)}, "0000000000000"},
      {"PointSegment", {seg(1, 0, 1, 0)}, "0100000000000"},
      // The RLPR range: beyond is ignored, the disc is closed, partial segments are clipped.
      {"BeyondRange", {seg(3, -1, 3, 1)}, "0000000000000"},
      {"TouchesRangeCircle", {seg(2.5, -1, 2.5, 1)}, "0100000000000"},
      {"PointBeyondRange", {seg(3, 0, 3, 0)}, "0000000000000"},
      {"ClippedDiagonal", {seg(3, 0, 0, 3)}, "1000000000000"},
      {"UnclippedDiagonalRange10", {seg(3, 0, 0, 3)}, "1100000100000", withRange(10.0)},
      {"WiderBox", {seg(0.25, 0.5, 0.25, 1.0)}, "0000000110000", withB(0.3)},
      {"DefaultBoxSameSegment", {seg(0.25, 0.5, 0.25, 1.0)}, "1000000001000"},
      // Variants (6.3.3).
      {"FarOnly", narrow, "10111011", farOnly},
      {"NoBack", narrow, "1011111011", noBack},
      {"FarOnlyNoBack", narrow, "10111", both},
      {"CountsDeadEnd", deadEnd, "2121101112121", counts},
      {"CountsCappedAt2",
       {seg(1, -0.1, 1, 0.1), seg(1.5, -0.1, 1.5, 0.1), seg(2, -0.1, 2, 0.1)},
       "0200000000000",
       counts},
      {"BooleanDespiteThree",
       {seg(1, -0.1, 1, 0.1), seg(1.5, -0.1, 1.5, 0.1), seg(2, -0.1, 2, 0.1)},
       "0100000000000"},
  };
}

class RlprScene : public ::testing::TestWithParam<Scene> {};

TEST_P(RlprScene, ExpectedBits) {
  const Scene& s = GetParam();
  EXPECT_EQ(rlprString(s.config, s.segments), s.expected);
  // Reversing every segment's direction must not change anything.
  std::vector<Segment> reversed;
  for (const Segment& l : s.segments) reversed.push_back({l.b, l.a});
  EXPECT_EQ(rlprString(s.config, reversed), s.expected);
}

INSTANTIATE_TEST_SUITE_P(Scenes, RlprScene, ::testing::ValuesIn(scenes()),
                         [](const ::testing::TestParamInfo<Scene>& i) { return i.param.name; });

TEST(Rlpr, RegionPredicateFollowsTable) {
  const RlprConfig c;
  // One interior point per region, and the boundary points of the table.
  const std::vector<std::pair<Vec2, std::vector<int>>> points = {
      {{1, 1}, {1}},          {{1, 0}, {2}},
      {{1, -1}, {3}},         {{0, -1}, {4}},
      {{-1, -1}, {5}},        {{-1, 0}, {6}},
      {{-1, 1}, {7}},         {{0, 1}, {8}},
      {{0, 0.5}, {8, 9}},     {{0.5, 0.5}, {1, 10}},
      {{0.5, 0}, {2, 11}},    {{0.5, -0.5}, {3, 12}},
      {{0, -0.5}, {4, 13}},   {{0.2, 0.2}, {}},
      {{0.2, 0.5}, {8, 9}},   {{0.5, 0.2}, {2, 11}},
      {{0.5, -0.2}, {2, 11}}, {{-0.2, -0.2}, {}},
      {{-0.2, 0.5}, {8, 9}},  {{kEdge, 0}, {2, 11}},
      {{0, -kEdge}, {4, 13}}, {{kEdge, kEdge}, {1, 10}},
      {{0, 0}, {}},
  };
  for (const auto& [p, regions] : points) {
    for (int r = 1; r <= kRlprRegions; ++r) {
      const bool expected = std::find(regions.begin(), regions.end(), r) != regions.end();
      EXPECT_EQ(rlprRegionContains(c, r, p), expected) << "R" << r << " at " << p.transpose();
    }
  }
}

TEST(Rlpr, OverlapAgreesWithDenseSampling) {
  // τ(R, l) against the region predicate on 1001 points of the clipped segment: a sampled point
  // in R implies overlap; overlaps the samples miss must be rare slivers.
  const RlprConfig c;
  std::mt19937_64 rng(7);
  auto u = [&rng] { return base::uniformReal(rng, -3.0, 3.0); };
  int missed = 0, checked = 0;
  for (int trial = 0; trial < 600; ++trial) {
    const double ax = u(), ay = u(), bx = u(), by = u();  // in this order
    const Segment s = seg(ax, ay, bx, by);
    Segment clipped;
    const bool inRange = clipToRlprRange(c, s, clipped);
    for (int r = 1; r <= kRlprRegions; ++r) {
      bool sampled = false;
      for (int k = 0; inRange && k <= 1000 && !sampled; ++k) {
        const double t = k / 1000.0;
        sampled = rlprRegionContains(c, r, clipped.a + t * (clipped.b - clipped.a));
      }
      const bool overlaps = rlprOverlaps(c, r, s);
      if (sampled) {
        EXPECT_TRUE(overlaps) << "R" << r << " trial " << trial;
      }
      if (overlaps && !sampled) ++missed;
      ++checked;
    }
  }
  EXPECT_LT(missed, checked / 200);
}

TEST(Rlpr, ClipKeepsEndpointsInsideAndCutsAtRange) {
  const RlprConfig c;
  Segment out;
  ASSERT_TRUE(clipToRlprRange(c, seg(0, 2.4, 0, -5), out));
  EXPECT_DOUBLE_EQ(out.a.y(), 2.4);  // inside: untouched
  EXPECT_NEAR(out.b.y(), -2.5, 1e-12);
  ASSERT_TRUE(clipToRlprRange(c, seg(-5, 2.4, 5, 2.4), out));
  EXPECT_NEAR(out.a.x(), -0.7, 1e-9);
  EXPECT_NEAR(out.b.x(), 0.7, 1e-9);
  EXPECT_DOUBLE_EQ(out.a.y(), 2.4);
  EXPECT_FALSE(clipToRlprRange(c, seg(3, -1, 3, 1.0), out));
  EXPECT_FALSE(clipToRlprRange(c, seg(3, 0, 5, 0), out));
}

TEST(Rlpr, DimsAndMaxValuesOfVariants) {
  RlprConfig c;
  EXPECT_EQ(rlprDims(c), 13);
  EXPECT_EQ(rlprMaxValue(c), 1);
  c.noBack = true;
  EXPECT_EQ(rlprDims(c), 10);
  std::array<int, kRlprRegions> kept{};
  ASSERT_EQ(rlprKeptRegions(c, kept), 10);
  EXPECT_EQ(std::vector<int>(kept.begin(), kept.begin() + 10),
            (std::vector<int>{1, 2, 3, 4, 8, 9, 10, 11, 12, 13}));
  c.farOnly = true;
  EXPECT_EQ(rlprDims(c), 5);
  c.counts = true;
  EXPECT_EQ(rlprMaxValue(c), 2);
  EXPECT_EQ(rlprRegionLabel(1), "R1");
  EXPECT_EQ(rlprRegionLabel(13), "R13");
}

TEST(Rlpr, CountsAreUncappedPerRegion) {
  RlprCounts counts{};
  const std::vector<Segment> three = {seg(1, -0.1, 1, 0.1), seg(1.5, -0.1, 1.5, 0.1),
                                      seg(2, -0.1, 2, 0.1), seg(5, 0, 6, 0)};
  rlprCounts(RlprConfig{}, three, counts);
  EXPECT_EQ(counts, (RlprCounts{0, 3, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}));
}

// RlprGrid decides which regions to test from the segment's box per band and axis; the counts
// and bits must be those of the plain per-region test (rlprOverlaps) on every region, on random
// scenes with ends on the region boundaries, axis-parallel and point segments, for the variants.
TEST(Rlpr, GridCountsAreThePlainPerRegionTests) {
  std::mt19937_64 rng(17);
  auto u = [&rng](double lo, double hi) { return base::uniformReal(rng, lo, hi); };
  int occupied = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    RlprConfig c;
    c.b = trial % 5 == 0 ? u(0.05, 0.4) : 0.2;
    c.dNear = trial % 7 == 0 ? u(0.1, 1.0) : 0.5;
    c.dRlpr = trial % 3 == 0 ? u(0.5, 4.0) : 2.5;
    c.counts = trial % 2 == 1;
    c.noBack = trial % 11 == 0;
    c.farOnly = trial % 13 == 0;
    const double edges[] = {0.0, c.b, -c.b, c.b + c.dNear, -c.b - c.dNear, c.dRlpr};
    // On a band edge, within a few metres, or just beside an edge (an end held by a region
    // within or beyond the grid's margin).
    const double beside[] = {1e-12, -1e-12, 1e-10, -1e-10, 3e-9, -3e-9, 1e-6, -1e-6};
    auto coord = [&] {
      const int k = base::uniformInt(rng, 0, 11);
      if (k >= 10)
        return edges[static_cast<size_t>(base::uniformInt(rng, 0, 5))] +
               beside[static_cast<size_t>(base::uniformInt(rng, 0, 7))];
      return k < 6 ? edges[static_cast<size_t>(k)] : u(-3.0, 3.0);
    };
    std::vector<Segment> scene;
    const int n = base::uniformInt(rng, 0, 12);
    for (int i = 0; i < n; ++i) {
      Segment s = seg(coord(), coord(), coord(), coord());
      if (i % 4 == 1) s.b.x() = s.a.x();  // parallel to y
      if (i % 4 == 2) s.b.y() = s.a.y();  // parallel to x
      if (i % 9 == 3) s.b = s.a;          // a point
      scene.push_back(s);
    }
    RlprCounts want{};
    for (int r = 1; r <= kRlprRegions; ++r)
      for (const Segment& s : scene) want[static_cast<size_t>(r - 1)] += rlprOverlaps(c, r, s);
    const RlprGrid grid(c);
    RlprCounts got{};
    grid.counts(scene, got);
    ASSERT_EQ(got, want) << "trial " << trial;
    Observation bits, plain;
    ASSERT_EQ(grid.write(scene, bits, 0), writeRlpr(c, want, plain, 0));
    for (int i = 0; i < rlprDims(c); ++i)
      ASSERT_EQ(bits.v[static_cast<size_t>(i)], plain.v[static_cast<size_t>(i)]) << "trial " << trial;
    for (int count : want) occupied += count > 0;
  }
  EXPECT_GT(occupied, 3000);
}

// ---- Region polygons --------------------------------------------------------------------------

bool inConvex(const std::vector<Vec2>& poly, const Vec2& p) {
  for (size_t i = 0; i < poly.size(); ++i) {
    const Vec2 e = poly[(i + 1) % poly.size()] - poly[i];
    const Vec2 d = p - poly[i];
    if (e.x() * d.y() - e.y() * d.x() < 0.0) return false;
  }
  return true;
}

double area(const std::vector<Vec2>& poly) {
  double s = 0.0;
  for (size_t i = 0; i < poly.size(); ++i) {
    const Vec2& a = poly[i];
    const Vec2& b = poly[(i + 1) % poly.size()];
    s += a.x() * b.y() - a.y() * b.x();
  }
  return 0.5 * s;
}

TEST(RlprPolygons, CoverTheirRegionsWithinExtent) {
  const RlprConfig c;
  const double extent = c.dRlpr;
  const auto polys = rlprRegionPolygons(c, extent);
  ASSERT_EQ(polys.size(), 13u);
  // The arc is approximated by 5° chords: points closer than the chord's apothem are covered.
  const double apothem = extent * std::cos(std::numbers::pi / 72.0) - 1e-9;
  int inside = 0;
  // Grid offset so that no sample lies on a region border.
  for (double x = -2.6 + 0.00731; x < 2.6; x += 0.0213) {
    for (double y = -2.6 + 0.00417; y < 2.6; y += 0.0197) {
      const Vec2 p(x, y);
      for (int r = 1; r <= kRlprRegions; ++r) {
        const auto& poly = polys[static_cast<size_t>(r - 1)];
        const bool inPoly = inConvex(poly, p);
        const bool inRegion = rlprRegionContains(c, r, p);
        if (inPoly) {
          EXPECT_TRUE(inRegion) << "R" << r << " at " << p.transpose();
          EXPECT_LE(p.norm(), extent);
          ++inside;
        }
        if (inRegion && p.norm() < apothem) {
          EXPECT_TRUE(inPoly) << "R" << r << " " << p.transpose();
        }
      }
    }
  }
  EXPECT_GT(inside, 10000);
  // Near regions are rectangles b x dNear, dNear x dNear, dNear x 2b (counter-clockwise).
  EXPECT_NEAR(area(polys[8]), 0.4 * 0.5, 1e-12);
  EXPECT_NEAR(area(polys[9]), 0.5 * 0.5, 1e-12);
  EXPECT_NEAR(area(polys[10]), 0.5 * 0.4, 1e-12);
  EXPECT_NEAR(area(polys[11]), 0.5 * 0.5, 1e-12);
  EXPECT_NEAR(area(polys[12]), 0.4 * 0.5, 1e-12);
  for (const auto& p : polys) EXPECT_GT(area(p), 0.0);
}

TEST(RlprPolygons, EmptyWhenExtentInsideTheBox) {
  const auto polys = rlprRegionPolygons(RlprConfig{}, 0.1);
  ASSERT_EQ(polys.size(), 13u);
  for (const auto& p : polys) EXPECT_TRUE(p.empty());
}

}  // namespace
}  // namespace rl
