// The automatic landmarks make places look different: on an imported SLAM map (plain walls) the
// le-RLPR observations of a census grid are few; coloured by `map landmarks --auto` they are
// many more (docs/map-format.md, maps/README.md).
#include <gtest/gtest.h>

#include <cstdio>

#include "app/lab/session.h"
#include "engine/map/auto_landmarks.h"
#include "engine/map/building_import.h"
#include "tests/engine/map/slam_grid.h"

namespace {

lab::ObservationCensus censusOf(const engine::Map& map) {
  lab::TrainConfig c;
  c.map = "slam.json";
  std::string error;
  auto s = lab::startRun(map, c, error);
  EXPECT_TRUE(s) << error;
  lab::ObservationCensus census;
  if (s) {
    EXPECT_TRUE(lab::observationCensus(s->perception(), 0.5, 8, census, error)) << error;
  }
  return census;
}

TEST(AutoLandmarksCensus, ColouredImportDistinguishesMorePoses) {
  const engine::test::SlamGrid s = engine::test::makeSlamGrid({});
  engine::BuildingImportOptions o;
  o.inside = s.truth.map.goals[0].center;
  engine::BuildingImportReport report;
  std::string error;
  std::optional<engine::Map> plain = engine::cleanOccupancyToMap(s.grid, "slam", o, report, error);
  ASSERT_TRUE(plain) << error;
  plain->goals = s.truth.map.goals;
  const engine::AutoLandmarkResult coloured = engine::autoLandmarks(*plain, {});
  const lab::ObservationCensus before = censusOf(*plain), after = censusOf(coloured.map);
  EXPECT_EQ(before.poses, after.poses);
  // Plain walls: one colour view (no colour seen) for every pose.
  EXPECT_EQ(before.distinctTask, 1u);
  EXPECT_GT(after.distinctTask, 50u);
  EXPECT_GT(after.distinct, 3 * before.distinct);
  RecordProperty("distinct_plain", static_cast<int>(before.distinct));
  RecordProperty("distinct_coloured", static_cast<int>(after.distinct));
  std::printf("poses %zu: distinct observations %zu plain, %zu coloured\n", before.poses,
              before.distinct, after.distinct);
}

}  // namespace
