// A building made by a robot, end to end: a synthetic SLAM-like occupancy grid of a 12 x 9 m
// office (tests/engine/map/slam_grid.h) is imported (engine/map/building_import.h), coloured by
// the automatic landmarks (engine/map/auto_landmarks.h) and learned with le-RLPR + TSTC
// (docs/buildings.md).
#include <gtest/gtest.h>

#include "app/lab/session.h"
#include "app/lab/training.h"
#include "engine/map/auto_landmarks.h"
#include "engine/map/building_import.h"
#include "engine/map/map_check.h"
#include "engine/map/shortest_path.h"
#include "tests/engine/map/slam_grid.h"

namespace {

TEST(BuildingLearning, ImportedAutoLandmarkedSlamOfficeIsLearned) {
  engine::test::SlamGridConfig g;
  g.seed = 1;
  g.width = 12;
  g.height = 9;
  const engine::test::SlamGrid s = engine::test::makeSlamGrid(g);
  engine::BuildingImportOptions o;
  o.inside = s.truth.map.goals[0].center;
  o.insideRadius = s.truth.map.goals[0].radius;
  engine::BuildingImportReport report;
  std::string error;
  std::optional<engine::Map> plain = engine::cleanOccupancyToMap(s.grid, "slam", o, report, error);
  ASSERT_TRUE(plain) << error;
  plain->goals = s.truth.map.goals;
  const engine::Map map = engine::autoLandmarks(*plain, {}).map;
  ASSERT_TRUE(engine::noErrors(engine::checkMap(map)));

  lab::TrainConfig c;  // le-RLPR, TSTC, every other default
  c.map = "slam-12x9.json";
  c.seed = 1;
  c.episodes = 12000;
  c.eval.every = 6000;
  c.episode.maxSteps = engine::episodeCap(map).maxSteps;
  auto session = lab::startRun(map, c, error);
  ASSERT_TRUE(session) << error;
  const lab::TrainResult r = lab::train(*session);
  ASSERT_EQ(r.evals.size(), 3u);
  EXPECT_LT(r.evals.front().successRate, 0.2) << "untrained agent should rarely succeed";
  EXPECT_GE(r.evals.back().successRate, 0.8);
  EXPECT_LE(r.evals.back().collisionRate, 0.15);
  for (const lab::EvalRecord& e : r.evals)
    std::printf("episode %d: success %.2f, collisions %.2f\n", e.episode, e.successRate,
                e.collisionRate);
}

}  // namespace
