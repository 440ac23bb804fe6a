// Observers: schemas and names, the factory and its errors, le-RLPR = (colour views, RLPR),
// point landmarks per sector, the metric baseline and the geometry for the views.
#include "rl/observers.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "rl/abstraction.h"

namespace rl {
namespace {

constexpr double kPi = std::numbers::pi;

std::vector<int16_t> values(const Observation& o) {
  return std::vector<int16_t>(o.v.begin(), o.v.begin() + o.n);
}

std::vector<std::string> seq(const std::string& prefix, int from, int to) {
  std::vector<std::string> v;
  for (int i = from; i <= to; ++i) {
    // Appended: GCC 12 at -O3 misreports -Wrestrict on prefix + std::to_string(i).
    std::string s = prefix;
    s += std::to_string(i);
    v.push_back(s);
  }
  return v;
}

std::vector<int> range(int from, int to) {
  std::vector<int> v;
  for (int i = from; i <= to; ++i) v.push_back(i);
  return v;
}

// ---- Schemas and names ------------------------------------------------------------------------

TEST(Observers, LeRlprSchema) {
  const LeRlprObserver o{ObserverConfig{}};
  EXPECT_EQ(o.name(), "le-rlpr");
  const Schema& s = o.schema();
  std::vector<std::string> names = seq("c", 1, 7);
  for (const std::string& r : seq("R", 1, 13)) names.push_back(r);
  EXPECT_EQ(s.names, names);
  std::vector<int> maxValues(7, 7);
  maxValues.resize(20, 1);
  EXPECT_EQ(s.maxValues, maxValues);
  EXPECT_EQ(s.taskDims, range(0, 6));
  EXPECT_EQ(s.structureDims, range(7, 19));
  EXPECT_TRUE(s.continuousNames.empty());
}

TEST(Observers, RlprSchemaOfVariants) {
  const RlprObserver o{RlprConfig{}};
  EXPECT_EQ(o.name(), "rlpr");
  EXPECT_EQ(o.schema().names, seq("R", 1, 13));
  EXPECT_EQ(o.schema().structureDims, range(0, 12));
  EXPECT_TRUE(o.schema().taskDims.empty());
  RlprConfig v;
  v.noBack = true;
  v.counts = true;
  const RlprObserver ov{v};
  EXPECT_EQ(ov.schema().names, (std::vector<std::string>{"R1", "R2", "R3", "R4", "R8", "R9", "R10",
                                                         "R11", "R12", "R13"}));
  EXPECT_EQ(ov.schema().maxValues, std::vector<int>(10, 2));
  v.farOnly = true;
  v.noBack = false;
  EXPECT_EQ(RlprObserver{v}.schema().names, seq("R", 1, 8));
}

TEST(Observers, TaskSpaceSchemaAndValues) {
  ObserverConfig c;
  c.views = 3;
  c.colors = 5;
  const ColorViewObserver o{c};
  EXPECT_EQ(o.name(), "task-space");
  EXPECT_EQ(o.schema().names, (std::vector<std::string>{"c1", "c2", "c3"}));
  EXPECT_EQ(o.schema().maxValues, (std::vector<int>{5, 5, 5}));
  EXPECT_EQ(o.schema().taskDims, range(0, 2));
  EXPECT_TRUE(o.schema().structureDims.empty());
  Percept p;
  p.colors = {4, 0, 5, 1};  // the extra view is ignored
  Observation out;
  o.observe(p, out);
  EXPECT_EQ(values(out), (std::vector<int16_t>{4, 0, 5}));
  p.colors = {2};  // missing views read 0
  o.observe(p, out);
  EXPECT_EQ(values(out), (std::vector<int16_t>{2, 0, 0}));
}

TEST(Observers, PointLandmarkSchema) {
  ObserverConfig c;
  const PointLandmarkObserver o{c};
  EXPECT_EQ(o.name(), "point-landmarks");
  std::vector<std::string> names = seq("L", 1, 4);
  for (const std::string& r : seq("R", 1, 13)) names.push_back(r);
  EXPECT_EQ(o.schema().names, names);
  EXPECT_EQ(o.schema().taskDims, range(0, 3));
  EXPECT_EQ(o.schema().structureDims, range(4, 16));
  c.sectors = 2;
  c.lMax = 2;
  const PointLandmarkObserver o2{c};
  EXPECT_EQ(std::vector<std::string>(o2.schema().names.begin(), o2.schema().names.begin() + 5),
            (std::vector<std::string>{"L1.1", "L1.2", "L2.1", "L2.2", "R1"}));
  EXPECT_EQ(o2.schema().maxValues[0], 7);
}

TEST(Observers, MetricIsContinuousPose) {
  const MetricObserver o;
  EXPECT_EQ(o.name(), "metric");
  EXPECT_TRUE(o.schema().names.empty());
  EXPECT_EQ(o.schema().continuousNames, (std::vector<std::string>{"x", "y", "theta"}));
  Percept p;
  p.x = 3.5;
  p.y = -1.25;
  p.theta = 0.5;
  p.segments.push_back({Vec2(0.5, 0), Vec2(0.5, 1)});
  Observation out;
  out.n = 5;
  o.observe(p, out);
  EXPECT_EQ(out.n, 0);
  ASSERT_EQ(out.nc, 3);
  EXPECT_EQ(out.c[0], 3.5);
  EXPECT_EQ(out.c[1], -1.25);
  EXPECT_EQ(out.c[2], 0.5);
}

// ---- Factory ----------------------------------------------------------------------------------

TEST(ObserverFactory, BuildsEveryName) {
  EXPECT_EQ(observerNames(), (std::vector<std::string>{"le-rlpr", "rlpr", "task-space",
                                                       "point-landmarks", "metric"}));
  for (const std::string& n : observerNames()) {
    std::string error = "stale";
    auto o = makeObserver(n, ObserverConfig{}, error);
    ASSERT_NE(o, nullptr) << n;
    EXPECT_EQ(o->name(), n);
    EXPECT_EQ(error, "");
  }
  std::string error;
  ObserverConfig c;
  c.rlpr.farOnly = true;
  EXPECT_EQ(makeObserver("rlpr", c, error)->schema().names.size(), 8u);
}

TEST(ObserverFactory, UnknownNameListsValidOnes) {
  std::string error;
  EXPECT_EQ(makeObserver("lerlpr", ObserverConfig{}, error), nullptr);
  EXPECT_EQ(error,
            "unknown observer 'lerlpr' (valid: le-rlpr, rlpr, task-space, point-landmarks, "
            "metric)");
  ObserverConfig bad;
  bad.views = 0;
  EXPECT_EQ(makeObserver("", bad, error), nullptr);
  EXPECT_EQ(error,
            "unknown observer '' (valid: le-rlpr, rlpr, task-space, point-landmarks, metric)");
}

TEST(ObserverFactory, InvalidConfigNamesTheField) {
  auto errorOf = [](const std::string& name, const ObserverConfig& c) {
    std::string error;
    EXPECT_EQ(makeObserver(name, c, error), nullptr) << name;
    return error;
  };
  ObserverConfig c;
  c.views = 0;
  EXPECT_EQ(errorOf("le-rlpr", c), "observer 'le-rlpr': sensors.color_views must be in 1..19, got 0");
  c.views = 20;
  EXPECT_EQ(errorOf("le-rlpr", c), "observer 'le-rlpr': sensors.color_views must be in 1..19, got 20");
  c.rlpr.farOnly = true;  // 8 RLPR dims leave room for 24 views
  std::string error;
  EXPECT_NE(makeObserver("le-rlpr", c, error), nullptr);
  c.views = 33;
  EXPECT_EQ(errorOf("task-space", c), "observer 'task-space': sensors.color_views must be in 1..32, got 33");
  c = ObserverConfig{};
  c.colors = 16;
  EXPECT_EQ(errorOf("task-space", c), "observer 'task-space': colors must be in 1..15, got 16");
  EXPECT_EQ(errorOf("point-landmarks", c),
            "observer 'point-landmarks': colors must be in 1..15, got 16");
  c = ObserverConfig{};
  c.rlpr.dRlpr = 0.0;
  EXPECT_EQ(errorOf("rlpr", c), "observer 'rlpr': rlpr.d_rlpr must be a finite value > 0");
  c.rlpr.dRlpr = 2.5;
  c.rlpr.dNear = -1.0;
  EXPECT_EQ(errorOf("le-rlpr", c), "observer 'le-rlpr': rlpr.d_near must be a finite value > 0");
  c.rlpr.dNear = 0.5;
  c.rlpr.b = std::nan("");
  EXPECT_EQ(errorOf("point-landmarks", c),
            "observer 'point-landmarks': rlpr.b must be a finite value >= 0");
  c = ObserverConfig{};
  c.sectors = 0;
  EXPECT_EQ(errorOf("point-landmarks", c),
            "observer 'point-landmarks': landmarks.sectors must be in 1..32, got 0");
  c.sectors = 10;
  c.lMax = 2;
  EXPECT_EQ(errorOf("point-landmarks", c),
            "observer 'point-landmarks': landmarks.sectors * landmarks.l_max = 20 plus 13 RLPR dims exceeds 32 dims");
  c.sectors = 4;
  c.lMax = 0;
  EXPECT_EQ(errorOf("point-landmarks", c),
            "observer 'point-landmarks': landmarks.l_max must be in 1..32, got 0");
  // The metric baseline ignores the representation settings.
  EXPECT_NE(makeObserver("metric", c, error), nullptr);
}

// ---- le-RLPR ----------------------------------------------------------------------------------

TEST(LeRlpr, IsColourViewsThenRlprAndSplitsByTsdSsd) {
  const ObserverConfig c;
  Percept p;
  p.colors = {0, 3, 3, 0, 5, 5, 1};
  p.segments = {{Vec2(-5, 0.5), Vec2(5, 0.5)}, {Vec2(-5, -1), Vec2(5, -1)}};
  const LeRlprObserver le{c};
  Observation o;
  le.observe(p, o);
  //        c1..c7                  R1..R8                  R9..R13
  EXPECT_EQ(values(o),
            (std::vector<int16_t>{0, 3, 3, 0, 5, 5, 1, 1, 0, 1, 1, 1, 0, 1, 1, 1, 1, 0, 0, 0}));
  Observation task, structure, colorsOnly, rlprOnly;
  tsd(le.schema()).apply(o, task);
  ssd(le.schema()).apply(o, structure);
  ColorViewObserver{c}.observe(p, colorsOnly);
  RlprObserver{c.rlpr}.observe(p, rlprOnly);
  EXPECT_EQ(task, colorsOnly);
  EXPECT_EQ(structure, rlprOnly);
}

// ---- Point landmarks --------------------------------------------------------------------------

TEST(PointLandmarks, SectorsAreCentredOnTheHeading) {
  const PointLandmarkObserver o{ObserverConfig{}};
  EXPECT_EQ(o.sectorOf(0.0), 0);
  EXPECT_EQ(o.sectorOf(0.3), 0);
  EXPECT_EQ(o.sectorOf(kPi / 2), 1);  // left
  EXPECT_EQ(o.sectorOf(kPi), 2);      // back
  EXPECT_EQ(o.sectorOf(-kPi), 2);
  EXPECT_EQ(o.sectorOf(-kPi / 2), 3);  // right
  // A border bearing belongs to the sector counter-clockwise of it.
  EXPECT_EQ(o.sectorOf(kPi / 4), 1);
  EXPECT_EQ(o.sectorOf(-kPi / 4), 0);
  EXPECT_EQ(o.sectorOf(3 * kPi / 4), 2);
  EXPECT_EQ(o.sectorOf(-3 * kPi / 4), 3);
  EXPECT_EQ(o.sectorOf(2 * kPi + 0.1), 0);
}

TEST(PointLandmarks, NearestColoursPerSectorThenRlpr) {
  ObserverConfig c;
  c.lMax = 2;
  const PointLandmarkObserver o{c};
  Percept p;
  // Front: colours 4 (3 m), 6 (1 m), 2 (5 m); left: colour 3; back: none; right: two at 2 m.
  p.landmarks = {{1, 4, 0.1, 3.0}, {2, 6, -0.2, 1.0}, {3, 2, 0.0, 5.0},
                 {4, 3, 1.6, 4.0}, {9, 1, -1.5, 2.0}, {5, 7, -1.6, 2.0}};
  p.segments = {{Vec2(1, -1), Vec2(1, 1)}};
  Observation out;
  o.observe(p, out);
  //  L1.1 L1.2 L2.1 L2.2 L3.1 L3.2 L4.1 L4.2 (ties: lower id first)    R1..R13
  EXPECT_EQ(values(out),
            (std::vector<int16_t>{6, 4, 3, 0, 0, 0, 7, 1, 1, 1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}));
  ObserverConfig one;
  Observation single;
  PointLandmarkObserver{one}.observe(p, single);
  EXPECT_EQ(std::vector<int16_t>(single.v.begin(), single.v.begin() + 4),
            (std::vector<int16_t>{6, 3, 0, 7}));
  EXPECT_EQ(single.n, 17);
}

// ---- Geometry ---------------------------------------------------------------------------------

TEST(ObserverGeometry, LeRlprRegionsAndRays) {
  const ObserverConfig c;
  const LeRlprObserver le{c};
  Percept p;
  p.colors = {1, 2, 3, 4, 5, 6, 7};
  p.segments = {{Vec2(-5, 0.5), Vec2(5, 0.5)}, {Vec2(0.5, 0.5), Vec2(0.5, 1.0)}};
  ObserverGeometry g;
  g.sectors.push_back({});  // stale content is cleared
  le.geometry(p, g);
  EXPECT_TRUE(g.sectors.empty());
  EXPECT_EQ(g.rlprRange, 2.5);
  ASSERT_EQ(g.regions.size(), 13u);
  Observation o;
  le.observe(p, o);
  const std::vector<std::string> labels = seq("R", 1, 13);
  for (size_t r = 0; r < 13; ++r) {
    EXPECT_EQ(g.regions[r].label, labels[r]);
    EXPECT_EQ(g.regions[r].occupied, o.v[7 + r] == 1) << r;
    EXPECT_FALSE(g.regions[r].polygon.empty());
  }
  EXPECT_EQ(g.regions[0].count, 2);  // R1: both segments
  EXPECT_EQ(g.regions[7].count, 1);  // R8: the long one
  ASSERT_EQ(g.rays.size(), 7u);
  for (size_t i = 0; i < 7; ++i) {
    EXPECT_NEAR(g.rays[i].angle, (-90.0 + 30.0 * static_cast<double>(i)) * kPi / 180.0, 1e-12);
    EXPECT_EQ(g.rays[i].color, static_cast<int>(i) + 1);
  }
}

TEST(ObserverGeometry, RlprVariantAndPointLandmarks) {
  RlprConfig v;
  v.noBack = true;
  ObserverGeometry g;
  RlprObserver{v}.geometry(Percept{}, g);
  ASSERT_EQ(g.regions.size(), 10u);
  EXPECT_EQ(g.regions[4].label, "R8");
  EXPECT_TRUE(g.rays.empty());

  ObserverConfig c;
  const PointLandmarkObserver o{c};
  Percept p;
  p.landmarks = {{1, 4, 0.1, 3.0}, {2, 6, -0.2, 1.0}, {4, 3, 1.6, 4.0}};
  o.geometry(p, g);
  ASSERT_EQ(g.sectors.size(), 4u);
  EXPECT_NEAR(g.sectors[0].from, -kPi / 4, 1e-12);
  EXPECT_NEAR(g.sectors[0].to, kPi / 4, 1e-12);
  EXPECT_NEAR(g.sectors[2].from, 3 * kPi / 4, 1e-12);
  ASSERT_EQ(g.landmarks.size(), 2u);
  EXPECT_EQ(g.landmarks[0].sector, 0);
  EXPECT_EQ(g.landmarks[0].landmark.id, 2);
  EXPECT_EQ(g.landmarks[1].sector, 1);
  EXPECT_EQ(g.landmarks[1].landmark.id, 4);
  EXPECT_EQ(g.regions.size(), 13u);

  MetricObserver{}.geometry(p, g);
  EXPECT_TRUE(g.regions.empty() && g.landmarks.empty() && g.sectors.empty());
}

}  // namespace
}  // namespace rl
