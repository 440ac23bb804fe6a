// Grid world mode: reading maps as grids (walls on cell edges, goal cells, the errors for maps
// that are no grid), stepping runs, and Q-learning / Q(lambda) on maps/grid6x6.json finding
// the value-iteration policy.
#include "app/lab/grid_world.h"

#include <gtest/gtest.h>

#include <cmath>

#include "app/lab/training.h"

namespace lab {
namespace {

engine::Map gridMap() {
  engine::Map map;
  std::string error;
  EXPECT_TRUE(loadConfigMap("maps/grid6x6.json", map, error)) << error;
  return map;
}

GridWorld gridWorld(const GridWorldConfig& config = {}) {
  GridWorld world;
  std::string error;
  EXPECT_TRUE(buildGridWorld(gridMap(), "maps/grid6x6.json", config, world, error)) << error;
  return world;
}

// A 3 x 2 m box with the goal in the cell [0, 1] x [0, 1].
engine::Map box() {
  engine::Map m;
  m.walls = {{engine::Vec2(0, 0), engine::Vec2(3, 0), 1},
             {engine::Vec2(3, 0), engine::Vec2(3, 2), 0},
             {engine::Vec2(3, 2), engine::Vec2(0, 2), 0},
             {engine::Vec2(0, 2), engine::Vec2(0, 0), 0}};
  engine::Region goal;
  goal.polygon = {engine::Vec2(0, 0), engine::Vec2(1, 0), engine::Vec2(1, 1), engine::Vec2(0, 1)};
  m.goals = {goal};
  return m;
}

TEST(GridWorld, Grid6x6WallsAndGoal) {
  GridWorld w = gridWorld();
  const rl::GridMdp& m = w.mdp;
  ASSERT_EQ(m.cols(), 6);
  ASSERT_EQ(m.rows(), 6);
  EXPECT_EQ(w.geometry.origin, engine::Vec2(0, 0));
  // The goal is the bottom-left cell [0, 1] x [0, 1]: column 0 of the bottom row (row 5).
  EXPECT_EQ(m.goalCount(), 1);
  EXPECT_TRUE(m.isGoal(m.cell(0, 5)));
  EXPECT_EQ(w.geometry.cellCenter(m.cell(0, 5)), engine::Vec2(0.5, 0.5));
  // Wall (1, 2)-(3, 2): between rows 3 and 4 (y 2..3 above y 1..2) in columns 1 and 2.
  EXPECT_TRUE(m.blocked(m.cell(1, 3), rl::kGridDown));
  EXPECT_TRUE(m.blocked(m.cell(2, 4), rl::kGridUp));
  EXPECT_FALSE(m.blocked(m.cell(0, 3), rl::kGridDown));
  EXPECT_FALSE(m.blocked(m.cell(3, 3), rl::kGridDown));
  // Wall (4, 1)-(4, 4): between columns 3 and 4 in rows 2, 3 and 4 (y 1..4).
  for (int r : {2, 3, 4}) EXPECT_TRUE(m.blocked(m.cell(3, r), rl::kGridRight)) << "row " << r;
  EXPECT_FALSE(m.blocked(m.cell(3, 5), rl::kGridRight));
  EXPECT_FALSE(m.blocked(m.cell(3, 1), rl::kGridRight));
  // Wall (2, 4)-(2, 5): between columns 1 and 2 in row 1; wall (3, 5)-(5, 5): between rows 0
  // and 1 in columns 3 and 4.
  EXPECT_TRUE(m.blocked(m.cell(1, 1), rl::kGridRight));
  EXPECT_TRUE(m.blocked(m.cell(3, 0), rl::kGridDown));
  EXPECT_TRUE(m.blocked(m.cell(4, 1), rl::kGridUp));
  EXPECT_FALSE(m.blocked(m.cell(5, 0), rl::kGridDown));
}

TEST(GridWorld, HalfMetreCellsDoubleTheGrid) {
  GridWorldConfig c;
  c.cell = 0.5;
  GridWorld w = gridWorld(c);
  EXPECT_EQ(w.mdp.cols(), 12);
  EXPECT_EQ(w.mdp.rows(), 12);
  EXPECT_EQ(w.mdp.goalCount(), 4);
}

TEST(GridWorld, MapsThatAreNoGridFailNamingTheField) {
  GridWorld w;
  std::string error;
  engine::Map m = box();
  m.walls.push_back({engine::Vec2(1, 0), engine::Vec2(2, 1), 0});
  EXPECT_FALSE(buildGridWorld(m, "box.json", {}, w, error));
  EXPECT_NE(error.find("box.json: walls[4]"), std::string::npos) << error;
  EXPECT_NE(error.find("not axis-aligned"), std::string::npos) << error;

  m = box();
  m.walls.push_back({engine::Vec2(1.5, 0), engine::Vec2(1.5, 1), 0});
  EXPECT_FALSE(buildGridWorld(m, "box.json", {}, w, error));
  EXPECT_NE(error.find("walls[4] (1.5, 0) to (1.5, 1): an end is not a corner of the 1 m grid"),
            std::string::npos)
      << error;

  m = box();
  m.walls[1] = {engine::Vec2(3, 0), engine::Vec2(3.5, 2), 0};
  EXPECT_FALSE(buildGridWorld(m, "box.json", {}, w, error));
  EXPECT_NE(error.find("not a whole number of 1 m cells"), std::string::npos) << error;

  m = box();
  m.goals[0].kind = engine::Region::Kind::kDisc;
  m.goals[0].center = engine::Vec2(1.0, 1.0);
  m.goals[0].radius = 0.2;
  EXPECT_FALSE(buildGridWorld(m, "box.json", {}, w, error));
  EXPECT_NE(error.find("box.json: goals: no centre of a 1 m grid cell"), std::string::npos)
      << error;

  // A wall that shuts the goal cell in.
  m = box();
  m.walls.push_back({engine::Vec2(1, 0), engine::Vec2(1, 1), 0});
  m.walls.push_back({engine::Vec2(0, 1), engine::Vec2(1, 1), 0});
  EXPECT_FALSE(buildGridWorld(m, "box.json", {}, w, error));
  EXPECT_NE(error.find("no cell outside the goal can reach it"), std::string::npos) << error;

  m = box();
  EXPECT_FALSE(buildGridWorld(m, "box.json", GridWorldConfig{0.0, {}}, w, error));
  EXPECT_NE(error.find("grid cell must be a positive length"), std::string::npos) << error;
  EXPECT_TRUE(buildGridWorld(box(), "box.json", {}, w, error)) << error;
}

TEST(GridRun, ValueIterationStepsOneSweepPerUpdate) {
  GridWorld w = gridWorld();
  GridRun run(w, GridRunConfig{});
  GridSnapshot s;
  run.snapshot(s);
  EXPECT_EQ(s.updates, 0);
  EXPECT_EQ(s.values[static_cast<size_t>(w.mdp.cell(1, 5))], 0.0);
  ASSERT_TRUE(run.stepUpdate());
  run.snapshot(s);
  EXPECT_EQ(s.updates, 1);
  // After one sweep only the goal's neighbours have a value: 100 for entering the goal.
  EXPECT_DOUBLE_EQ(s.values[static_cast<size_t>(w.mdp.cell(1, 5))], 100.0);
  EXPECT_DOUBLE_EQ(s.values[static_cast<size_t>(w.mdp.cell(0, 4))], 100.0);
  EXPECT_DOUBLE_EQ(s.values[static_cast<size_t>(w.mdp.cell(2, 5))], 0.0);
  EXPECT_FALSE(s.learner);
  EXPECT_EQ(s.agent, -1);
  run.finish();
  EXPECT_TRUE(run.finished());
  EXPECT_FALSE(run.stepUpdate());
  run.snapshot(s);
  // The far corner (5, 0): 10 moves round the walls, 100 * 0.9^9.
  EXPECT_NEAR(s.values[static_cast<size_t>(w.mdp.cell(5, 0))], 100.0 * std::pow(0.9, 9), 1e-9);
  EXPECT_EQ(s.greedy[static_cast<size_t>(w.mdp.cell(0, 5))], 0);  // the goal has no move
}

TEST(GridRun, LearnerEpisodesEndAtTheGoalAndShowTheAgent) {
  GridWorld w = gridWorld();
  GridRunConfig c;
  c.algo = GridAlgo::kQLambda;
  c.episodes = 3;
  GridRun run(w, c);
  ASSERT_TRUE(run.stepUpdate());
  GridSnapshot s;
  run.snapshot(s);
  EXPECT_TRUE(s.learner);
  EXPECT_EQ(s.updates, 1);
  EXPECT_GE(s.agent, 0);
  EXPECT_GE(s.lastCell, 0);
  // The move just taken has trace 1.
  EXPECT_EQ(s.traces[static_cast<size_t>(s.lastCell * rl::kGridActions + s.lastAction)], 1.0);
  for (int e = 1; e <= 3; ++e) {
    ASSERT_TRUE(run.stepEpisode());
    run.snapshot(s);
    EXPECT_EQ(s.episodes, e);
  }
  EXPECT_FALSE(run.stepEpisode());
  EXPECT_TRUE(run.finished());
}

TEST(GridRun, SameSeedSameRun) {
  GridWorld w = gridWorld();
  GridRunConfig c;
  c.algo = GridAlgo::kQ;
  c.episodes = 50;
  c.seed = 5;
  GridRun a(w, c), b(w, c);
  a.finish();
  b.finish();
  GridSnapshot sa, sb;
  a.snapshot(sa);
  b.snapshot(sb);
  EXPECT_EQ(sa.q, sb.q);
  EXPECT_EQ(sa.updates, sb.updates);
}

// Q-learning and Q(lambda) with the default parameters (alpha 0.5, epsilon 0.3) and 3000 episodes
// (seed 1) learn a greedy policy that takes value iteration's move in every cell where that move
// is unique, and one of value iteration's moves where there are several.
TEST(GridRun, LearnersFindTheValueIterationPolicyOnGrid6x6) {
  GridWorld w = gridWorld();
  GridRun vi(w, GridRunConfig{});
  vi.finish();
  GridSnapshot ref;
  vi.snapshot(ref);
  int unique = 0;
  for (GridAlgo algo : {GridAlgo::kQ, GridAlgo::kQLambda}) {
    GridRunConfig c;
    c.algo = algo;
    c.seed = 1;
    // 1000 episodes leave 1-3 rarely visited cells off value iteration's move for most seeds
    // (32-35 of 35 for seeds 1-8); 3000 agree everywhere for seeds 1-6.
    c.episodes = 3000;
    GridRun run(w, c);
    run.finish();
    GridSnapshot s;
    run.snapshot(s);
    unique = 0;
    for (size_t k = 0; k < ref.greedy.size(); ++k) {
      if (ref.goal[k]) continue;
      const uint8_t m = ref.greedy[k];
      if ((m & (m - 1)) == 0) {
        ++unique;
        EXPECT_EQ(s.greedy[k], m) << gridAlgoName(algo) << " cell " << k;
      } else {
        EXPECT_NE(s.greedy[k] & m, 0) << gridAlgoName(algo) << " cell " << k;
      }
    }
  }
  // The walls leave a single best move in 18 of the 35 cells.
  EXPECT_EQ(unique, 18);
}

}  // namespace
}  // namespace lab
