#include "engine/map/map_check.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "engine/map/map_info.h"
#include "tests/engine/map/map_builders.h"

namespace engine {
namespace {

using test::discAt;
using test::rectAt;

// All problems as "E|W path: message" lines.
std::vector<std::string> describe(const std::vector<MapProblem>& ps) {
  std::vector<std::string> out;
  for (const MapProblem& p : ps)
    out.push_back(std::string(p.severity == Severity::kError ? "E " : "W ") + formatProblem(p));
  return out;
}

using Lines = std::vector<std::string>;

TEST(MapCheck, ValidRoomHasNoProblems) {
  EXPECT_EQ(describe(checkMap(test::room())), Lines{});
  EXPECT_TRUE(noErrors(checkMap(test::room())));
}

// The cell budget reaches the free-space grid: at 4 cells the room's grid is too coarse for
// the goal to have a free cell, so the budget is what bounds a check of a huge map.
TEST(MapCheck, CellBudgetBoundsTheFreeSpaceGrid) {
  MapCheckConfig coarse;
  coarse.maxCells = 4;
  EXPECT_TRUE(noErrors(checkMap(test::room())));
  EXPECT_FALSE(noErrors(checkMap(test::room(), coarse)));
}

TEST(MapCheck, NoGoal) {
  Map m = test::room();
  m.goals.clear();
  EXPECT_EQ(describe(checkMap(m)), Lines{"E goals: at least one goal is required"});
  EXPECT_EQ(describe(checkMapStructure(m, false)), Lines{});
}

TEST(MapCheck, GoalInsideWall) {
  Map m = test::room();
  m.goals = {discAt(4.0, 1.5, 0.1)};
  const std::vector<MapProblem> ps = checkMap(m);
  EXPECT_EQ(
      describe(ps),
      (Lines{"E goals[0]: no collision-free position for the robot in this goal region "
             "(inside or too close to walls)",
             "W warning: a free area of 9.4 m² near (0.22, 0.22) is cut off from every goal"}));
  ASSERT_EQ(ps.size(), 2u);
  EXPECT_TRUE(ps[0].hasLocation);
  EXPECT_EQ(ps[0].location, Vec2(4.0, 1.5));
}

TEST(MapCheck, UnreachableGoalAndCutOffStart) {
  Map m = test::twoRooms(0.0);
  m.starts = {rectAt(5, 1, 7, 2)};
  EXPECT_EQ(
      describe(checkMap(m)),
      (Lines{"E goals[0]: not reachable from any start region",
             "E starts[0]: cut off from every goal",
             "W warning: a free area of 9.4 m² near (4.23, 0.22) is cut off from every goal"}));
}

TEST(MapCheck, StartInsideWallAndOverlappingWalls) {
  Map m = test::twoRooms(1.0);
  m.starts = {rectAt(3.9, 2.0, 4.1, 2.2), rectAt(3, 1, 5, 2)};
  EXPECT_EQ(describe(checkMap(m)),
            (Lines{"E starts[0]: no collision-free position for the robot in this start region",
                   "W warning: starts[0]: overlaps walls[5]",
                   "W warning: starts[1]: overlaps walls[4]"}));
}

TEST(MapCheck, NotEnclosed) {
  Map m = test::room();
  m.walls.erase(m.walls.begin() + 1);
  const std::vector<MapProblem> ps = checkMap(m);
  EXPECT_EQ(describe(ps),
            Lines{"E walls: map is not enclosed: the free space around goals[0] reaches beyond "
                  "the walls"});
}

TEST(MapCheck, IsolatedAreaIsAWarning) {
  const Map m = test::twoRooms(0.0);
  EXPECT_EQ(describe(checkMap(m)),
            Lines{"W warning: a free area of 9.4 m² near (4.23, 0.22) is cut off from every goal"});
  EXPECT_TRUE(noErrors(checkMap(m)));
}

TEST(MapCheck, StructuralProblemsInOrder) {
  Map m = test::room();
  m.palette.resize(16, Rgb{1, 2, 3});
  m.walls.push_back({Vec2(1, 1), Vec2(1, 1), 0});
  m.walls.push_back({Vec2(std::nan(""), 1), Vec2(2, 2), 17});
  m.landmarks = {{3, Vec2(1, 1), 1}, {3, Vec2(2, 2), 0}};
  m.goals.push_back(discAt(1, 1, -1));
  m.robot.radius = std::numeric_limits<double>::infinity();
  EXPECT_EQ(describe(checkMapStructure(m)),
            (Lines{"E palette: at most 15 colours, got 16", "E walls[4]: zero-length wall",
                   "E walls[5].a: not a finite point",
                   "E walls[5].color: 17 is not a colour (0 = plain, 1..16 = palette)",
                   "E landmarks[1].id: duplicate id 3 (also landmarks[0])",
                   "E landmarks[1].color: 0 is not a landmark colour (1..16)",
                   "E goals[1].disc.radius: must be a finite number > 0, got -1",
                   "E robot.radius: must be a finite number > 0, got inf"}));
}

TEST(MapCheck, NeverCrashesOnGarbage) {
  Map m;
  m.walls.push_back({Vec2(1e308, -1e308), Vec2(-1e308, 1e308), -5});
  m.walls.push_back({Vec2(std::nan(""), std::nan("")), Vec2(0, 0), 0});
  m.goals.push_back(discAt(std::nan(""), 0, std::nan("")));
  Region empty;
  m.goals.push_back(empty);
  m.starts.push_back(empty);
  m.robot.radius = -3;
  const std::vector<MapProblem> ps = checkMap(m);
  EXPECT_FALSE(noErrors(ps));
  const MapInfo info = mapInfo(m);
  EXPECT_EQ(info.walls, 2);
  EXPECT_FALSE(mapInfoToText(info).empty());
  EXPECT_FALSE(mapInfoToJson(info).empty());
}

TEST(MapInfo, SummaryOfAColouredRoom) {
  Map m;
  m.name = "info";
  test::addBox(m, 0, 0, 4, 3, 0);
  m.walls[0].color = 2;
  m.walls[2].color = 2;
  m.walls[3].color = 7;
  m.landmarks = {{1, Vec2(1, 1), 3}, {2, Vec2(2, 2), 3}};
  m.goals.push_back(discAt(3, 2, 0.5));
  const MapInfo info = mapInfo(m);
  EXPECT_EQ(info.walls, 4);
  EXPECT_DOUBLE_EQ(info.wallLength, 14.0);
  EXPECT_EQ(info.landmarks, 2);
  EXPECT_EQ(info.wallColorCounts, (std::vector<int>{1, 0, 2, 0, 0, 0, 0, 1}));
  EXPECT_EQ(info.landmarkColorCounts, (std::vector<int>{0, 0, 0, 2, 0, 0, 0, 0}));
  EXPECT_EQ(info.boundsMin, Vec2(0, 0));
  EXPECT_EQ(info.boundsMax, Vec2(4, 3));
  EXPECT_NEAR(info.freeArea, 3.6 * 2.6, 0.03 * 3.6 * 2.6);
  EXPECT_TRUE(info.enclosed);
  EXPECT_EQ(info.goalReachable, std::vector<bool>{true});
  const std::string text = mapInfoToText(info);
  EXPECT_NE(text.find("walls: 4, total length 14.00 m\n"), std::string::npos) << text;
  EXPECT_NE(text.find("  2 rgb(60, 180, 75): 2 walls, 0 landmarks\n"), std::string::npos);
  EXPECT_NE(text.find("  goals[0]: reachable\n"), std::string::npos);
  const std::string json = mapInfoToJson(info);
  EXPECT_NE(json.find("\"wall_length_m\": 14.0"), std::string::npos) << json;
  EXPECT_NE(json.find("\"goal_reachable\": [\n    true\n  ]"), std::string::npos) << json;
}

}  // namespace
}  // namespace engine
