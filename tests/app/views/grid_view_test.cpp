// The grid world views on maps/grid6x6.json: what each one records (triangles per cell, arrows
// per greedy move, a triangle per trace), the view names, and golden images of the Q-triangle,
// value + policy and trace views, rendered headless on llvmpipe at 960 x 600 (cells of about
// 90 px, large enough for the Q numbers), with the same tolerance as golden_test.cpp
// (regenerate with RLPR_UPDATE_GOLDEN=1 and look at the PNGs).
#include "app/lab/views/grid_view.h"

#include <gtest/gtest.h>

#include <bit>

#include "app/lab/grid_world.h"
#include "app/lab/training.h"
#include "app/lab/views/frame.h"
#include "tests/app/views/view_test_util.h"

namespace lab::views {
namespace {

constexpr int kWidth = 960;
constexpr int kHeight = 600;
// As golden_test.cpp: bit-exact on one Mesa build; another llvmpipe may differ by 1-2 levels
// everywhere and flip isolated edge samples (80); a mean of 0.6 catches a missing element.
constexpr int kMaxTolerance = 80;
constexpr double kMeanTolerance = 0.6;

struct GridFixture {
  engine::Map map;
  GridWorld world;
};

GridFixture loadGrid() {
  GridFixture f;
  std::string error;
  EXPECT_TRUE(loadConfigMap("maps/grid6x6.json", f.map, error)) << error;
  EXPECT_TRUE(buildGridWorld(f.map, "maps/grid6x6.json", {}, f.world, error)) << error;
  return f;
}

GridSnapshot valueIteration(const GridWorld& world) {
  GridRun run(world, GridRunConfig{});
  run.finish();
  GridSnapshot s;
  run.snapshot(s);
  return s;
}

// Q(lambda) after 20 episodes and 6 moves of the 21st: traces along the way, the agent on it.
GridSnapshot midEpisode(const GridWorld& world) {
  GridRunConfig c;
  c.algo = GridAlgo::kQLambda;
  c.seed = 7;  // five non-zero eligibility traces after the six updates below
  GridRun run(world, c);
  for (int e = 0; e < 20; ++e) run.stepEpisode();
  for (int k = 0; k < 6; ++k) run.stepUpdate();
  GridSnapshot s;
  run.snapshot(s);
  return s;
}

size_t countKind(const engine::DrawList& list, engine::DrawList::Kind kind) {
  size_t n = 0;
  for (const auto& c : list.commands()) n += c.kind == kind ? 1 : 0;
  return n;
}

// 100 px per metre: cells large enough for every number.
engine::Camera gridCamera(const engine::Map&) {
  return engine::Camera(Vec2(3.0, 3.0), 100.0, 700, 700);
}

TEST(GridViews, NamesParse) {
  ViewSet v;
  std::string error;
  ASSERT_TRUE(parseViewSet("map,grid-values,grid-q,grid-policy,grid-traces", v, error)) << error;
  EXPECT_TRUE(v.map && v.gridValues && v.gridQ && v.gridPolicy && v.gridTraces);
  EXPECT_FALSE(v.q || v.robot);
  EXPECT_EQ(viewSetToString(v), "map,grid-values,grid-q,grid-policy,grid-traces");
  EXPECT_FALSE(parseViewSet("grid-value", v, error));
  EXPECT_NE(error.find("grid-traces"), std::string::npos) << error;
}

TEST(GridViews, FourTrianglesPerRatedCell) {
  GridFixture f = loadGrid();
  GridSnapshot s = valueIteration(f.world);
  engine::Camera cam = gridCamera(f.map);
  engine::DrawList list;
  drawGridQ(s, cam, ViewStyle{}, GridViewConfig{}, list);
  // 35 cells reach the goal; the goal cell is one tile.
  EXPECT_EQ(countKind(list, engine::DrawList::Kind::kPolygon), 35u * 4u);
  EXPECT_EQ(countKind(list, engine::DrawList::Kind::kTile), 1u);
  list.clear();
  drawGridNumbers(s, cam, ViewStyle{}, GridViewConfig{}, GridNumbers::kQ, list);
  EXPECT_EQ(countKind(list, engine::DrawList::Kind::kText), 35u * 4u);
  // Too small cells show no numbers.
  GridViewConfig big;
  big.qTextMinPx = 1e6;
  list.clear();
  drawGridNumbers(s, cam, ViewStyle{}, big, GridNumbers::kQ, list);
  EXPECT_EQ(countKind(list, engine::DrawList::Kind::kText), 0u);
}

TEST(GridViews, AnArrowPerGreedyMove) {
  GridFixture f = loadGrid();
  GridSnapshot s = valueIteration(f.world);
  size_t moves = 0;
  for (uint8_t m : s.greedy) moves += static_cast<size_t>(std::popcount(m));
  EXPECT_EQ(moves, 18u + 2u * 17u);  // 18 cells with one best move, 17 with two
  engine::DrawList list;
  drawGridPolicy(s, gridCamera(f.map), ViewStyle{}, list);
  // Each arrow has a light halo under it.
  EXPECT_EQ(countKind(list, engine::DrawList::Kind::kArrow), 2u * moves);
}

TEST(GridViews, ATrianglePerTraceAndTheAgent) {
  GridFixture f = loadGrid();
  GridSnapshot s = midEpisode(f.world);
  size_t traces = 0;
  for (double e : s.traces) traces += e > 0.0 ? 1 : 0;
  ASSERT_GT(traces, 1u);
  engine::DrawList list;
  drawGridTraces(s, list);
  EXPECT_EQ(countKind(list, engine::DrawList::Kind::kPolygon), traces);
  list.clear();
  drawGridAgent(s, gridCamera(f.map), ViewStyle{}, list);
  EXPECT_EQ(countKind(list, engine::DrawList::Kind::kDisc), 1u);
  EXPECT_EQ(countKind(list, engine::DrawList::Kind::kArrow), 2u);
  // Value iteration has neither.
  GridSnapshot vi = valueIteration(f.world);
  list.clear();
  drawGridTraces(vi, list);
  drawGridAgent(vi, gridCamera(f.map), ViewStyle{}, list);
  EXPECT_TRUE(list.empty());
}

void expectGridFrame(const std::string& name, const engine::Map& map, const GridSnapshot& grid,
                     const std::string& views) {
  ViewSet set;
  std::string error;
  ASSERT_TRUE(parseViewSet(views, set, error)) << error;
  Offscreen* screen = test::sharedScreen(kWidth, kHeight, error);
  ASSERT_NE(screen, nullptr) << error;
  ViewStyle style;
  FrameContent c;
  c.map = &map;
  c.grid = &grid;
  c.title = gridTitle(grid);
  engine::Camera cam = frameCamera(c, set, kWidth, kHeight, style);
  engine::DrawList list;
  composeFrame(c, set, FrameConfig{}, style, cam, list);
  screen->render(list, cam, style.background);
  std::vector<uint8_t> rgba;
  screen->read(rgba);
  std::string failure =
      test::checkGolden(name, rgba, kWidth, kHeight, kMaxTolerance, kMeanTolerance);
  EXPECT_TRUE(failure.empty()) << failure;
}

TEST(GridViewGolden, QTriangles) {
  GridFixture f = loadGrid();
  expectGridFrame("grid_q", f.map, valueIteration(f.world), "map,grid-q");
}

TEST(GridViewGolden, ValuesAndPolicy) {
  GridFixture f = loadGrid();
  expectGridFrame("grid_values_policy", f.map, valueIteration(f.world),
                  "map,grid-values,grid-policy");
}

TEST(GridViewGolden, TracesOverQ) {
  GridFixture f = loadGrid();
  expectGridFrame("grid_traces", f.map, midEpisode(f.world), "map,grid-q,grid-traces");
}

}  // namespace
}  // namespace lab::views
