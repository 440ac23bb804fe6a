#include "engine/map/building_import.h"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/map/free_space.h"
#include "engine/map/map_check.h"
#include "engine/map/ros_map.h"
#include "tests/engine/map/slam_grid.h"
#include "tests/engine/map/temp_dir.h"

namespace engine {
namespace {

// Every point of every true wall is this close to an imported wall and vice versa, metres: the
// robot radius. A wall is 1-3 cells thick in the image and the import follows its free side
// (up to 0.1 m); the simplification adds up to its tolerance (0.05 m); wall noise in a room
// corner and holes in outer walls leave dents of a few cells.
constexpr double kWallBound = 0.2;

double distanceToWalls(const std::vector<Wall>& walls, const Vec2& p) {
  double best = 1e300;
  for (const Wall& w : walls) best = std::min(best, distancePointSegment(p, w.a, w.b));
  return best;
}

// Largest distance from points every `step` m along `from` to the walls of `to`; `where` gets
// the worst point.
double worstDeviation(const std::vector<Wall>& from, const std::vector<Wall>& to, double step,
                      Vec2* where = nullptr) {
  double worst = 0.0;
  for (const Wall& w : from) {
    const double len = (w.b - w.a).norm();
    const int n = std::max(1, static_cast<int>(std::ceil(len / step)));
    for (int k = 0; k <= n; ++k) {
      const Vec2 p = w.a + (w.b - w.a) * (k / double(n));
      const double d = distanceToWalls(to, p);
      if (d > worst) {
        worst = d;
        if (where) *where = p;
      }
    }
  }
  return worst;
}

// A grid from text rows ('.' free, '#' occupied, ' ' unknown), 10 cm cells, origin (0, 0).
OccupancyGrid gridOf(const std::vector<std::string>& rows, double res = 0.1) {
  OccupancyGrid g;
  g.width = static_cast<int>(rows[0].size());
  g.height = static_cast<int>(rows.size());
  g.resolution = res;
  for (const std::string& r : rows) {
    for (char ch : r) {
      g.cells.push_back(ch == '.'   ? Occupancy::kFree
                        : ch == '#' ? Occupancy::kOccupied
                                    : Occupancy::kUnknown);
    }
  }
  return g;
}

// An empty w x h cell room of free cells inside a one-cell occupied frame.
std::vector<std::string> roomRows(int w, int h) {
  std::vector<std::string> rows(static_cast<size_t>(h), std::string(static_cast<size_t>(w), '.'));
  for (int x = 0; x < w; ++x) rows.front()[x] = rows.back()[x] = '#';
  for (std::string& r : rows) r.front() = r.back() = '#';
  return rows;
}

Map importOrFail(const OccupancyGrid& g, const BuildingImportOptions& o,
                 BuildingImportReport& report) {
  std::string error;
  std::optional<Map> m = cleanOccupancyToMap(g, "t", o, report, error);
  EXPECT_TRUE(m) << error;
  return m ? *m : Map{};
}

bool enclosedWithGoal(Map m, const Vec2& goal) {
  Region r;
  r.kind = Region::Kind::kDisc;
  r.center = goal;
  r.radius = 0.3;
  m.goals.push_back(r);
  const std::vector<MapProblem> problems = checkMap(m);
  for (const MapProblem& p : problems) ADD_FAILURE() << formatProblem(p);
  return noErrors(problems) && FreeSpace(m, 0.05, m.robot.radius).enclosed();
}

TEST(BuildingImport, CleanRoomGivesItsFourWalls) {
  BuildingImportReport report;
  const OccupancyGrid g = gridOf(roomRows(40, 30));
  const Map m = importOrFail(g, {}, report);
  // The free cells span x 0.1..3.9, y 0.1..2.9: four walls on that rectangle.
  ASSERT_EQ(m.walls.size(), 4u);
  for (const Wall& w : m.walls) {
    for (const Vec2& p : {w.a, w.b}) {
      EXPECT_TRUE(std::abs(p.x() - 0.1) < 1e-9 || std::abs(p.x() - 3.9) < 1e-9) << p.transpose();
      EXPECT_TRUE(std::abs(p.y() - 0.1) < 1e-9 || std::abs(p.y() - 2.9) < 1e-9) << p.transpose();
    }
  }
  EXPECT_EQ(report.gapsClosed, 0);
  EXPECT_EQ(report.spikesDropped, 0);
  EXPECT_EQ(report.clutterDropped, 0);
  EXPECT_EQ(report.keptCells, 38 * 28);
  EXPECT_EQ(report.wallsAfter, 4);
  EXPECT_TRUE(enclosedWithGoal(m, Vec2(2, 1.5)));
}

TEST(BuildingImport, NarrowHoleIsClosedAndADoorIsKept) {
  // Two rooms side by side sharing the wall at column 20: a 3-cell hole (0.3 m < 0.4 m) and a
  // 9-cell door (0.9 m).
  std::vector<std::string> rows = roomRows(41, 30);
  for (int y = 0; y < 30; ++y) rows[y][20] = '#';
  for (int y = 5; y < 8; ++y) rows[y][20] = '.';
  BuildingImportReport report;
  importOrFail(gridOf(rows), {}, report);
  // Without a door the other room is behind the hole: cut off with it.
  EXPECT_EQ(report.gapsClosed, 1);
  EXPECT_LE(report.keptCells, 19 * 28 + 3);
  EXPECT_GE(report.gapCells, 19 * 28);
  for (int y = 15; y < 24; ++y) rows[y][20] = '.';
  const Map m = importOrFail(gridOf(rows), {}, report);
  EXPECT_EQ(report.gapsClosed, 1);
  // Both rooms and the doorway; the hole's cells (and at most a cell in front of each side of
  // it) are cut.
  EXPECT_LE(report.keptCells, 2 * 19 * 28 + 9);
  EXPECT_GE(report.keptCells, 2 * 19 * 28 + 9 - 6);
  EXPECT_TRUE(enclosedWithGoal(m, Vec2(1, 1.5)));
}

TEST(BuildingImport, RaysIntoUnknownAreDropped) {
  // A room whose east wall has a 1-cell window with a ray of free cells into unknown space, and
  // a free stripe running to the image border.
  std::vector<std::string> rows = roomRows(30, 30);
  for (std::string& r : rows) r += std::string(20, ' ');
  for (int x = 29; x < 45; ++x) rows[10][x] = '.';
  for (int x = 29; x < 50; ++x) rows[20][x] = rows[21][x] = '.';
  BuildingImportReport report;
  const Map m = importOrFail(gridOf(rows), {}, report);
  EXPECT_EQ(report.spikesDropped, 2);
  EXPECT_EQ(report.spikeCells, 16 + 2 * 21);
  EXPECT_EQ(m.walls.size(), 4u);
  EXPECT_TRUE(enclosedWithGoal(m, Vec2(1.5, 1.5)));
}

TEST(BuildingImport, SmallClutterIsDroppedAndLargeObstaclesKept) {
  std::vector<std::string> rows = roomRows(60, 40);
  rows[10][10] = '#';            // a chair leg
  rows[12][30] = ' ';            // an unknown speck
  for (int y = 20; y < 30; ++y)  // a 1 x 1 m cabinet
    for (int x = 30; x < 40; ++x) rows[y][x] = '#';
  BuildingImportReport report;
  BuildingImportOptions half;
  half.maxClutterSize = 0.5;
  const Map m = importOrFail(gridOf(rows), half, report);
  EXPECT_EQ(report.clutterDropped, 2);
  EXPECT_EQ(report.clutterCells, 2);
  EXPECT_EQ(report.obstaclesKept, 1);
  EXPECT_EQ(m.walls.size(), 8u);
  importOrFail(gridOf(rows), {}, report);  // 1 m: the cabinet is clutter too
  EXPECT_EQ(report.clutterDropped, 3);
  EXPECT_EQ(report.obstaclesKept, 0);
}

TEST(BuildingImport, OpenBorderIsClosedByTheImageEdge) {
  // A corridor running off the east and west edges of the image.
  std::vector<std::string> rows(12, std::string(50, ' '));
  for (int x = 0; x < 50; ++x) {
    rows[1][x] = rows[10][x] = '#';
    for (int y = 2; y < 10; ++y) rows[y][x] = '.';
  }
  BuildingImportReport report;
  const Map m = importOrFail(gridOf(rows), {}, report);
  EXPECT_EQ(m.walls.size(), 4u);
  EXPECT_TRUE(enclosedWithGoal(m, Vec2(2.5, 0.6)));
}

TEST(BuildingImport, InsidePicksTheComponent) {
  // Two rooms not connected: the seed decides which one is imported.
  std::vector<std::string> rows = roomRows(41, 20);
  for (int y = 0; y < 20; ++y) rows[y][15] = '#';
  BuildingImportOptions o;
  BuildingImportReport report;
  importOrFail(gridOf(rows), o, report);
  EXPECT_EQ(report.keptCells, 24 * 18);  // the larger room
  o.inside = Vec2(0.7, 1.0);
  importOrFail(gridOf(rows), o, report);
  EXPECT_EQ(report.keptCells, 14 * 18);
  EXPECT_EQ(report.unreachableCells, 24 * 18);
}

TEST(BuildingImport, ErrorsNameTheField) {
  const OccupancyGrid g = gridOf(roomRows(20, 20));
  BuildingImportReport report;
  std::string error;
  BuildingImportOptions o;
  o.inside = Vec2(-5, 1);
  EXPECT_FALSE(cleanOccupancyToMap(g, "t", o, report, error));
  EXPECT_NE(error.find("inside: (-5, 1) has no place for the robot"), std::string::npos) << error;
  o = {};
  o.robotRadius = 0;
  EXPECT_FALSE(cleanOccupancyToMap(g, "t", o, report, error));
  EXPECT_EQ(error.rfind("robot-radius:", 0), 0u) << error;
  o = {};
  o.tolerance = -1;
  EXPECT_FALSE(cleanOccupancyToMap(g, "t", o, report, error));
  EXPECT_EQ(error.rfind("tolerance:", 0), 0u) << error;
  o = {};
  o.maxClutterSize = std::nan("");
  EXPECT_FALSE(cleanOccupancyToMap(g, "t", o, report, error));
  EXPECT_EQ(error.rfind("clutter:", 0), 0u) << error;
  OccupancyGrid huge;
  huge.width = 5000;
  huge.height = 4000;
  huge.cells.assign(static_cast<size_t>(huge.width) * huge.height, Occupancy::kUnknown);
  EXPECT_FALSE(cleanOccupancyToMap(huge, "t", {}, report, error));
  EXPECT_EQ(error.rfind("image: 5000 x 4000 cells is more than the cleaning import takes", 0), 0u)
      << error;
  o = {};
  o.robotRadius = 2.0;  // nothing fits a 4 m robot in a 2 m room
  EXPECT_FALSE(cleanOccupancyToMap(g, "t", o, report, error));
  EXPECT_NE(error.find("no free space wide enough"), std::string::npos) << error;
}

// The synthetic SLAM grid of a generated office: valid, enclosed, every true wall near an
// imported one and vice versa, and the report counts what was drawn.
void expectOfficeBack(const test::SlamGridConfig& c) {
  const test::SlamGrid s = test::makeSlamGrid(c);
  const Map& truth = s.truth.map;
  BuildingImportOptions o;
  o.inside = truth.goals[0].center;
  o.insideRadius = truth.goals[0].radius;
  BuildingImportReport report;
  Map m = importOrFail(s.grid, o, report);
  m.goals = truth.goals;
  const std::vector<MapProblem> problems = checkMap(m);
  EXPECT_TRUE(noErrors(problems)) << formatProblem(problems.front());
  EXPECT_TRUE(FreeSpace(m, 0.05, m.robot.radius).enclosed());
  Vec2 at = Vec2::Zero();
  EXPECT_LE(worstDeviation(truth.walls, m.walls, 0.02, &at), kWallBound)
      << "true wall far from the import at " << at.transpose();
  EXPECT_LE(worstDeviation(m.walls, truth.walls, 0.02, &at), kWallBound)
      << "imported wall far from the truth at " << at.transpose();
  EXPECT_GE(report.gapsClosed, s.innerHoles);
  EXPECT_GE(report.spikesDropped, 1);
  EXPECT_GE(report.clutterDropped, 1);
  EXPECT_LT(report.wallsAfter, report.wallsBefore / 4);
  // Every room of the office is in the imported free space.
  FreeSpace fs(m, 0.05, m.robot.radius);
  for (const GeneratedRoom& r : s.truth.rooms) EXPECT_TRUE(fs.isFree(0.5 * (r.lo + r.hi)));
}

TEST(BuildingImport, SlamOfficeComesBack) {
  for (uint64_t seed : {1, 2, 3, 4, 5, 6}) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    test::SlamGridConfig c;
    c.seed = seed;
    expectOfficeBack(c);
  }
}

TEST(BuildingImport, LargeSlamOfficeComesBack) {
  test::SlamGridConfig c;
  c.seed = 5;
  c.width = 40;
  c.height = 20;
  c.rayFans = 8;
  c.holes = 12;
  expectOfficeBack(c);
}

// Each defect drawn alone is counted as what it is: holes in inner walls as gaps, rays as
// spikes, nothing at all on a grid without defects (clutter makes gaps of its own: the space
// between chair legs).
TEST(BuildingImport, SlamOfficeCountsWhatWasDrawn) {
  for (uint64_t seed : {1, 2, 3}) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    test::SlamGridConfig c;
    c.seed = seed;
    c.clutterPerRoom = 0;
    c.rayFans = 0;
    c.holes = 0;
    auto importOf = [&](const test::SlamGrid& s) {
      BuildingImportOptions o;
      o.inside = s.truth.map.goals[0].center;
      BuildingImportReport report;
      importOrFail(s.grid, o, report);
      return report;
    };
    BuildingImportReport r = importOf(test::makeSlamGrid(c));
    EXPECT_EQ(r.gapsClosed, 0);
    EXPECT_EQ(r.spikesDropped, 0);
    EXPECT_EQ(r.clutterDropped, 0);
    c.holes = 6;
    const test::SlamGrid holes = test::makeSlamGrid(c);
    r = importOf(holes);
    EXPECT_EQ(r.gapsClosed, holes.innerHoles);
    EXPECT_EQ(r.clutterDropped, 0);
    c.holes = 0;
    c.rayFans = 4;
    r = importOf(test::makeSlamGrid(c));
    EXPECT_EQ(r.gapsClosed, 0);
    EXPECT_GE(r.spikesDropped, 1);
    EXPECT_LE(r.spikesDropped, 12);
  }
}

TEST(BuildingImport, TheCentreLineImportIsNotEnclosedOnASlamGrid) {
  // Why the cleaning exists: vectorising the occupied cells keeps the holes and the open border.
  const test::SlamGrid s = test::makeSlamGrid({});
  Map m = occupancyToMap(s.grid, "raw");
  m.goals = s.truth.map.goals;
  EXPECT_FALSE(FreeSpace(m, 0.05, m.robot.radius).enclosed());
}

TEST(BuildingImport, LargerToleranceFewerWalls) {
  const test::SlamGrid s = test::makeSlamGrid({});
  BuildingImportOptions o;
  o.inside = s.truth.map.goals[0].center;
  int previous = 1 << 30;
  for (double tol : {0.0, 0.05, 0.1, 0.2}) {
    o.tolerance = tol;
    BuildingImportReport report;
    importOrFail(s.grid, o, report);
    EXPECT_LT(report.wallsAfter, previous) << tol;
    previous = report.wallsAfter;
  }
}

TEST(BuildingImport, SlamGridFilesImport) {
  test::TempDir dir;
  const test::SlamGrid s = test::makeSlamGrid({});
  std::string error;
  ASSERT_TRUE(test::writeSlamGrid(s.grid, dir.file("slam.yaml"), error)) << error;
  std::optional<OccupancyGrid> back = loadRosMap(dir.file("slam.yaml"), error);
  ASSERT_TRUE(back) << error;
  EXPECT_EQ(back->cells, s.grid.cells);
  EXPECT_NEAR((back->origin - s.grid.origin).norm(), 0.0, 1e-9);
}

}  // namespace
}  // namespace engine
