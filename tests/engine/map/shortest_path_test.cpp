// Shortest collision-free paths of the disc centre (solution quality, book §7.2.3), checked against
// lengths computed by hand: straight lines, one tangent-arc-tangent detour around a wall end,
// gaps too narrow for the disc, enclosed goals and the shipped office.
#include "engine/map/shortest_path.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <queue>

#include "engine/map/map_io.h"
#include "engine/map/free_space.h"
#include "map_builders.h"
#include "rlpr_paths.h"

namespace engine {
namespace {

using test::addBox;
using test::discAt;
using test::rectAt;

constexpr double kR = 0.2;

// Exact length of the shortest path from p to q wrapping once around the far side of the disc
// (c, r), the side away from the smaller angle pcq: two tangents and the arc between their
// touching points (p and q outside the disc).
double aroundDisc(const Vec2& p, const Vec2& q, const Vec2& c, double r) {
  const double dp = (p - c).norm(), dq = (q - c).norm();
  const double between = std::acos(std::clamp((p - c).dot(q - c) / (dp * dq), -1.0, 1.0));
  const double arc = 2.0 * kPi - between - std::acos(r / dp) - std::acos(r / dq);
  return std::sqrt(dp * dp - r * r) + std::sqrt(dq * dq - r * r) + r * arc;
}

// The computed length is an upper bound within the polygon bound (2 % on arcs) and the goal
// boundary sampling (half a spacing).
void expectNear(double got, double exact) {
  EXPECT_GE(got, exact - 0.06) << "exact " << exact;
  EXPECT_LE(got, exact * 1.02 + 0.06) << "exact " << exact;
}

TEST(ShortestPaths, StraightLineInAnEmptyRoomEndsAtTheGoalDisc) {
  Map m;
  addBox(m, 0, 0, 10, 10);
  m.goals.push_back(discAt(8, 5, 0.5));
  ShortestPaths paths(m, kR);
  expectNear(paths.toGoal(Vec2(2, 5)), 5.5);
  expectNear(paths.toGoal(Vec2(8, 2)), 2.5);
  EXPECT_EQ(paths.toGoal(Vec2(8.1, 5.1)), 0.0);  // already in the goal
}

TEST(ShortestPaths, DetoursAroundAWallEndWithTheRadiusAsClearance) {
  Map m;
  addBox(m, 0, 0, 10, 10);
  m.walls.push_back({Vec2(5, 0), Vec2(5, 6), 0});  // a wall from the floor, open above y = 6
  m.goals.push_back(discAt(8, 2, 0.1));
  ShortestPaths paths(m, kR);
  const double exact = aroundDisc(Vec2(2, 2), Vec2(8, 2), Vec2(5, 6), kR) - 0.1;
  expectNear(paths.toGoal(Vec2(2, 2)), exact);
  // The straight line through the wall would be 5.9: the detour is far longer.
  EXPECT_GT(paths.toGoal(Vec2(2, 2)), 10.0);
  EXPECT_GT(paths.vertexCount(), 0u);
}

TEST(ShortestPaths, AGapNarrowerThanTheDiscIsClosed) {
  Map m;
  addBox(m, 0, 0, 10, 4);
  // A wall across the room with a 0.35 m gap (the disc needs 0.4 m) near the bottom and a wide
  // 1 m door at the top.
  m.walls.push_back({Vec2(5, 0.35), Vec2(5, 3), 0});
  m.goals.push_back(discAt(8, 0.5, 0.2));
  ShortestPaths narrowOnly(m, kR);
  // Not through the gap (5.8 m) but through the door, around the wall end at (5, 3).
  expectNear(narrowOnly.toGoal(Vec2(2, 0.5)),
             aroundDisc(Vec2(2, 0.5), Vec2(8, 0.5), Vec2(5, 3), kR) - 0.2);
  // Closing the door leaves only the narrow gap: no path at all.
  m.walls.push_back({Vec2(5, 3), Vec2(5, 4), 0});
  ShortestPaths closed(m, kR);
  EXPECT_TRUE(std::isinf(closed.toGoal(Vec2(2, 0.5))));
}

TEST(ShortestPaths, CollidingStartsAndEnclosedGoalsHaveNoPath) {
  Map m;
  addBox(m, 0, 0, 10, 10);
  addBox(m, 6, 6, 9, 9);  // a closed room around the goal
  m.goals.push_back(discAt(7.5, 7.5, 0.5));
  ShortestPaths paths(m, kR);
  EXPECT_TRUE(std::isinf(paths.toGoal(Vec2(2, 2))));
  EXPECT_TRUE(std::isinf(paths.toGoal(Vec2(0.1, 5))));  // within the radius of a wall
}

TEST(ShortestPaths, PolygonGoalsAreEnteredThroughTheirFreeBoundary) {
  Map m;
  addBox(m, 0, 0, 10, 10);
  m.goals.push_back(rectAt(7, 0, 10, 10));  // the right strip of the room
  ShortestPaths paths(m, kR);
  expectNear(paths.toGoal(Vec2(2, 5)), 5.0);
}

// On the shipped office every free place connected to the goal has a path, never shorter than
// the straight line to the goal disc, and the straight line is rarely possible (rooms and doors
// in between).
TEST(ShortestPaths, EveryFreeOfficePlaceHasAPathNoShorterThanTheStraightLine) {
  std::string error;
  std::optional<Map> m = loadMap(RLPR_SOURCE_DIR "/maps/office.json", error);
  ASSERT_TRUE(m) << error;
  ShortestPaths paths(*m, m->robot.radius);
  FreeSpace free(*m, 0.05, m->robot.radius);
  const std::vector<int>& cells = free.freeCells();
  ASSERT_GT(cells.size(), 1000u);
  const Region& goal = m->goals.at(0);
  // An independent yardstick: Dijkstra on the free-space grid, 8-connected (its lengths exceed
  // the true ones by up to 8.2 %, and it cuts no corners as it moves between free cells only).
  const int cols = free.cols(), rows = free.rows();
  std::vector<double> grid(static_cast<size_t>(cols) * static_cast<size_t>(rows),
                           std::numeric_limits<double>::infinity());
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  for (int c : cells)
    if (goal.contains(free.cellCenter(c))) queue.push({grid[static_cast<size_t>(c)] = 0.0, c});
  auto isFree = [&](int i, int j) {
    return i >= 0 && j >= 0 && i < cols && j < rows && free.isFree(free.cellCenter(i + j * cols));
  };
  while (!queue.empty()) {
    auto [d, c] = queue.top();
    queue.pop();
    if (d > grid[static_cast<size_t>(c)]) continue;
    const int i = c % cols, j = c / cols;
    for (int di = -1; di <= 1; ++di)
      for (int dj = -1; dj <= 1; ++dj) {
        if ((di == 0 && dj == 0) || !isFree(i + di, j + dj)) continue;
        if (di != 0 && dj != 0 && (!isFree(i + di, j) || !isFree(i, j + dj))) continue;
        const double next = d + free.cellSize() * std::hypot(di, dj);
        const size_t n = static_cast<size_t>(i + di + (j + dj) * cols);
        if (next < grid[n]) queue.push({grid[n] = next, static_cast<int>(n)});
      }
  }
  int detours = 0, places = 0;
  for (size_t i = 0; i < cells.size(); i += cells.size() / 100) {
    const Vec2 p = free.cellCenter(cells[i]);
    const double d = paths.toGoal(p);
    ++places;
    ASSERT_TRUE(std::isfinite(d)) << p.transpose();
    const double straight = std::max(0.0, (p - goal.center).norm() - goal.radius);
    EXPECT_GE(d, straight - 0.06) << p.transpose();
    const double g = grid[static_cast<size_t>(cells[i])];
    EXPECT_LE(d, g + 0.1) << p.transpose();
    EXPECT_GE(d, g / 1.083 - 0.1) << p.transpose();
    if (d > straight + 0.5) ++detours;
  }
  EXPECT_GT(detours, places / 2);
}

}  // namespace
}  // namespace engine
