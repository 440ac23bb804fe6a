#include "engine/map/free_space.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/engine/map/map_builders.h"

namespace engine {
namespace {

using test::addBox;
using test::discAt;
using test::rectAt;

TEST(FreeSpace, RectangularRoomAreaMatchesAnalytic) {
  const Map m = test::room(4.0, 3.0);
  const FreeSpace fs(m, 0.05, 0.2);
  // The centre keeps 0.2 m from each wall: (4 - 0.4) x (3 - 0.4) m.
  const double expected = 3.6 * 2.6;
  EXPECT_NEAR(fs.area(), expected, 0.03 * expected);
  EXPECT_TRUE(fs.enclosed());
  EXPECT_EQ(fs.cellSize(), 0.05);
}

TEST(FreeSpace, LShapedRoomAreaMatchesAnalytic) {
  // An L of a 6 x 2 and a 2 x 6 bar. Keeping r from the walls leaves two (6 - 2r) x (2 - 2r)
  // bars overlapping in a (2 - 2r)^2 square, plus, at the reflex corner (2, 2), the part of the
  // r x r square farther than r from the corner: (1 - pi / 4) r^2.
  Map m;
  const std::vector<Vec2> pts = {Vec2(0, 0), Vec2(6, 0), Vec2(6, 2),
                                 Vec2(2, 2), Vec2(2, 6), Vec2(0, 6)};
  for (size_t i = 0; i < pts.size(); ++i) m.walls.push_back({pts[i], pts[(i + 1) % pts.size()], 0});
  m.goals.push_back(discAt(1, 1, 0.5));
  const double r = 0.3;
  const FreeSpace fs(m, 0.02, r);
  const double bar = (6 - 2 * r) * (2 - 2 * r), overlap = (2 - 2 * r) * (2 - 2 * r);
  const double expected = 2 * bar - overlap + (1.0 - std::acos(-1.0) / 4.0) * r * r;
  EXPECT_NEAR(fs.area(), expected, 0.02 * expected);
}

TEST(FreeSpace, CellsAreCollisionFreeAndInside) {
  const Map m = test::room();
  const FreeSpace fs(m, 0.05, 0.2);
  ASSERT_FALSE(fs.freeCells().empty());
  for (int c : fs.freeCells()) {
    const Vec2 p = fs.cellCenter(c);
    for (const Wall& w : m.walls) ASSERT_GT(distancePointSegment(p, w.a, w.b), 0.2);
    ASSERT_TRUE(p.x() > 0 && p.x() < 4 && p.y() > 0 && p.y() < 3);
    ASSERT_EQ(fs.cellAt(p), c);
    ASSERT_TRUE(fs.isFree(p));
  }
  EXPECT_FALSE(fs.isFree(Vec2(0.1, 1.5)));   // too close to the wall
  EXPECT_FALSE(fs.isFree(Vec2(-0.3, 1.5)));  // outside
  EXPECT_FALSE(fs.isFree(Vec2(100, 100)));   // off the grid
  EXPECT_EQ(fs.cellAt(Vec2(100, 100)), -1);
  EXPECT_TRUE(fs.isFree(Vec2(2, 1.5)));
}

TEST(FreeSpace, DoorwaysConnectOnlyWhenWideEnough) {
  // A 1 m door passes a 0.2 m robot; a 0.35 m door does not (needs > 0.4 m).
  const FreeSpace wide(test::twoRooms(1.0), 0.05, 0.2);
  const FreeSpace narrow(test::twoRooms(0.35), 0.05, 0.2);
  EXPECT_TRUE(wide.isFree(Vec2(6, 1.5)));
  EXPECT_FALSE(narrow.isFree(Vec2(6, 1.5)));
  EXPECT_NEAR(wide.area(), 2 * narrow.area(), 0.05 * wide.area());
  // The right room of the narrow map is its own component, without a goal.
  const int right = narrow.componentOf(narrow.cellAt(Vec2(6, 1.5)));
  ASSERT_GE(right, 0);
  EXPECT_FALSE(narrow.components()[right].hasGoal);
  EXPECT_FALSE(narrow.components()[right].touchesBorder);
}

TEST(FreeSpace, CoarseGridDoesNotLeakThroughWalls) {
  // Cells of 0.5 m are larger than the 0.4 m inflated wall: the wall must still separate.
  const FreeSpace fs(test::twoRooms(0.0), 0.5, 0.2);
  EXPECT_TRUE(fs.isFree(Vec2(1.75, 1.25)));
  EXPECT_FALSE(fs.isFree(Vec2(6.25, 1.25)));
  for (int c : fs.freeCells()) ASSERT_LT(fs.cellCenter(c).x(), 4.0);
}

TEST(FreeSpace, OpenMapIsNotEnclosed) {
  Map m = test::room();
  m.walls.erase(m.walls.begin() + 1);  // remove the east wall
  const FreeSpace fs(m, 0.05, 0.2);
  EXPECT_FALSE(fs.enclosed());
  EXPECT_TRUE(fs.isFree(Vec2(4.15, 1.5)));  // outside the room, inside the grid margin
}

TEST(FreeSpace, StartCellsAndReachability) {
  Map m = test::twoRooms(0.0);
  m.starts.push_back(rectAt(1, 1, 2, 2));
  const FreeSpace fs(m, 0.05, 0.2);
  const std::vector<int> cells = fs.startCells(m.starts);
  ASSERT_FALSE(cells.empty());
  EXPECT_NEAR(static_cast<double>(cells.size()) * 0.05 * 0.05, 1.0, 0.05);
  for (int c : cells) EXPECT_TRUE(m.starts[0].contains(fs.cellCenter(c)));
  EXPECT_TRUE(fs.goalReachable(0, m.starts));
  // A start region in the closed right room cannot reach the goal.
  const std::vector<Region> right = {rectAt(5, 1, 7, 2)};
  EXPECT_TRUE(fs.startCells(right).empty());
  EXPECT_FALSE(fs.allFreeCellsIn(right[0]).empty());
  EXPECT_FALSE(fs.goalReachable(0, right));
  EXPECT_EQ(fs.startCells({}), fs.freeCells());
  EXPECT_FALSE(fs.goalReachable(1, m.starts));  // no such goal
}

TEST(FreeSpace, GoalInsideWallsHasNoComponent) {
  Map m = test::room();
  m.goals = {discAt(0.05, 1.5, 0.1)};  // hugging the west wall, closer than the radius
  const FreeSpace fs(m, 0.05, 0.2);
  EXPECT_TRUE(fs.goalComponents(0).empty());
  EXPECT_TRUE(fs.freeCells().empty());
  EXPECT_EQ(fs.area(), 0.0);
}

TEST(FreeSpace, TinyGoalStillOwnsItsCell) {
  Map m = test::room();
  m.goals = {discAt(2.0, 1.5, 0.001)};
  const FreeSpace fs(m, 0.05, 0.2);
  EXPECT_EQ(fs.goalComponents(0).size(), 1u);
  EXPECT_GT(fs.area(), 9.0);
}

TEST(FreeSpace, HugeMapsGetACoarserGrid) {
  Map m;
  addBox(m, 0, 0, 1000, 1000);
  m.goals.push_back(discAt(500, 500, 1));
  const FreeSpace fs(m, 0.05, 0.2, 1u << 16);
  EXPECT_GT(fs.cellSize(), 1000.0 / 256.0);
  EXPECT_LE(static_cast<size_t>(fs.cols()) * static_cast<size_t>(fs.rows()), 1u << 16);
  EXPECT_NEAR(fs.area(), 1e6, 0.05e6);
}

TEST(FreeSpace, DegenerateInputsDoNotCrash) {
  Map empty;
  const FreeSpace none(empty, 0.05, 0.2);
  EXPECT_EQ(none.area(), 0.0);
  EXPECT_FALSE(none.isFree(Vec2(0, 0)));
  Map weird = test::room();
  weird.walls.push_back({Vec2(std::nan(""), 0), Vec2(1, 1), 0});
  weird.walls.push_back({Vec2(1e300, 0), Vec2(1, 1), 0});
  weird.goals.push_back(discAt(std::nan(""), 1, 1));
  const FreeSpace fs(weird, 0.05, -1.0);
  EXPECT_EQ(fs.area(), 0.0);  // the 1e300 wall makes the extent absurd: nothing rasterised
  Map farAway = test::room();
  farAway.walls.push_back({Vec2(5e5, 0), Vec2(5e5, 1), 0});
  const FreeSpace coarse(farAway, 0.05, 0.2);
  EXPECT_GT(coarse.cellSize(), 0.05);
}

}  // namespace
}  // namespace engine
