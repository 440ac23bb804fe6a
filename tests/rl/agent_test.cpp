// The Agent: config validation, bookkeeping of observations and visits, TSTC structure sharing
// and ad hoc transfer, determinism by seed, and learning the optimal policy of a corridor.
#include "rl/agent.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numbers>
#include <string>
#include <vector>

#include "tests/rl/rl_test_util.h"

namespace rl {
namespace {

using test::obs;

// Two dimensions: a task-space colour c (0..3) and a structure bit "wall".
Schema colourWallSchema() { return test::makeSchema({"c", "wall"}, {3, 1}, {0}, {1}); }

TEST(AgentConfig, ValidationNamesTheField) {
  const Schema s = colourWallSchema();
  EXPECT_EQ(validateAgentConfig({}, s, 3), "");
  AgentConfig c;
  c.alpha = 1.5;
  EXPECT_EQ(validateAgentConfig(c, s, 3), "agent.alpha: must lie in (0, 1]");
  // Messages name the JSON path a configuration file uses.
  c = {};
  c.traceCutoff = 0.0;
  EXPECT_EQ(validateAgentConfig(c, s, 3), "agent.trace_cutoff: must lie in [1e-09, 0.999]");
  c = {};
  c.epsilonSchedule.kind = EpsilonKind::kLinear;
  c.epsilonSchedule.episodes = 0;
  EXPECT_EQ(validateAgentConfig(c, s, 3), "agent.epsilon_schedule.episodes: must be at least 1");
  EXPECT_EQ(validateAgentConfig({}, s, 0), "agent.numActions: 0 not in 1..16");
  Schema noStructure = s;
  noStructure.structureDims.clear();
  EXPECT_EQ(validateAgentConfig({}, noStructure, 3),
            "agent.method: tstc needs a schema with structure dimensions");
  c = {};
  c.method = Method::kTiles;
  EXPECT_EQ(validateAgentConfig(c, s, 3),
            "agent.method: tiles needs 1..4 continuous dimensions in the schema");
  Schema metric;
  metric.continuousNames = {"x", "y", "theta"};
  EXPECT_EQ(validateAgentConfig(c, metric, 3), "");
  c.method = Method::kGrid;
  EXPECT_EQ(validateAgentConfig(c, s, 3),
            "agent.method: grid needs 1..4 continuous dimensions in the schema");
  c.method = Method::kAcmac;
  EXPECT_EQ(validateAgentConfig(c, metric, 3), "");
  c.tiles.log2Size = 25;
  EXPECT_EQ(validateAgentConfig(c, metric, 3), "agent.tiles.log2_size: not in 8..24");
  c.tiles.log2Size = 12;
  const double widthY = c.tiles.widths[1];
  c.tiles.widths[1] = 0.0;
  EXPECT_EQ(validateAgentConfig(c, metric, 3), "agent.tiles.width_y: must be > 0");
  c.tiles.widths[1] = widthY;
  c.tiles.widths[2] = 0.7;
  EXPECT_EQ(validateAgentConfig(c, metric, 3),
            "agent.tiles.periods[2]: must be 0 or a whole multiple of the width");
}

TEST(Agent, CountsDistinctObservationsAndVisits) {
  AgentConfig c;
  c.method = Method::kPlain;
  Agent agent(colourWallSchema(), 2, c);
  std::mt19937_64 rng(1);
  agent.beginEpisode(obs({0, 0}), rng);
  agent.step(0.0, obs({1, 0}), false, rng);
  agent.step(0.0, obs({0, 0}), false, rng);
  agent.step(5.0, obs({3, 1}), true, rng);  // terminal observations are not stored
  agent.endEpisode();
  EXPECT_EQ(agent.distinctObservations(), 2u);
  EXPECT_EQ(agent.learnedCount(), 2u);
  EXPECT_EQ(agent.visits(obs({0, 0})), 2u);
  EXPECT_EQ(agent.visits(obs({1, 0})), 1u);
  EXPECT_EQ(agent.visits(obs({3, 1})), 0u);
  EXPECT_TRUE(agent.known(obs({1, 0})));
  EXPECT_FALSE(agent.known(obs({3, 1})));
  EXPECT_TRUE(agent.learnedObservation(0) == obs({0, 0}));
  EXPECT_EQ(agent.learnedVisits(1), 1u);
  // Only the discrete part identifies an observation.
  Observation withC = obs({1, 0});
  withC.nc = 1;
  withC.c[0] = 4.2;
  EXPECT_TRUE(agent.known(withC));
}

TEST(Agent, EpsilonFollowsTheSchedule) {
  AgentConfig c;
  c.epsilon = 0.2;
  c.epsilonSchedule = {EpsilonKind::kLinear, 0.0, 4, 1.0};
  Agent agent(colourWallSchema(), 2, c);
  EXPECT_DOUBLE_EQ(agent.epsilon(), 0.2);
  agent.endEpisode();
  agent.endEpisode();
  EXPECT_DOUBLE_EQ(agent.epsilon(), 0.1);
  EXPECT_EQ(agent.episodes(), 2);
}

// One-step task: in (c, wall = 1) action 0 hits the wall (-100), action 1 is safe (0).
void wallEpisode(Agent& agent, int colour, std::mt19937_64& rng, int* action = nullptr) {
  const int a = agent.beginEpisode(obs({colour, 1}), rng);
  agent.step(a == 0 ? -100.0 : 0.0, obs({colour, 0}), true, rng);
  agent.endEpisode();
  if (action) *action = a;
}

TEST(Tstc, StructurePartCarriesToANewContextHandComputed) {
  AgentConfig c;
  c.alpha = 0.5;
  c.epsilon = 0.0;
  Agent agent(colourWallSchema(), 2, c);
  std::mt19937_64 rng(3);
  // Ties are random: repeat until the wall was hit once (safe episodes change nothing).
  int a = 1;
  for (int i = 0; i < 64 && a != 0; ++i) wallEpisode(agent, 1, rng, &a);
  ASSERT_EQ(a, 0);
  double q[2];
  // theta_F[(1,1), 0] = theta_S[1, 0] = 0.5 / 2 * -100 = -25.
  agent.qValues(obs({1, 1}), q);
  EXPECT_DOUBLE_EQ(q[0], -50.0);
  EXPECT_DOUBLE_EQ(q[1], 0.0);
  agent.qValues(obs({2, 1}), q);  // never seen: only theta_S
  EXPECT_DOUBLE_EQ(q[0], -25.0);
  EXPECT_DOUBLE_EQ(q[1], 0.0);
  EXPECT_FALSE(agent.known(obs({2, 1})));
  agent.qValues(obs({1, 0}), q);  // unseen structure: nothing known
  EXPECT_DOUBLE_EQ(q[0], 0.0);
}

TEST(Tstc, LearnedPreferenceHoldsInUnseenContextsPlainHasNone) {
  for (const std::string method : {"tstc", "plain"}) {
    AgentConfig c;
    ASSERT_TRUE(parseNamed(methodNames(), std::string(method), c.method));
    Agent agent(colourWallSchema(), 2, c);
    std::mt19937_64 rng(11);
    for (int i = 0; i < 200; ++i) wallEpisode(agent, 1, rng);
    for (int colour : {0, 2, 3}) {
      double q[2];
      agent.qValues(obs({colour, 1}), q);
      if (method == "tstc") {
        EXPECT_LT(q[0], q[1] - 10.0) << "colour " << colour;
        EXPECT_EQ(agent.greedyAction(obs({colour, 1}), rng), 1);
      } else {
        EXPECT_DOUBLE_EQ(q[0], q[1]);
      }
    }
  }
}

TEST(Tstc, ResetTaskPartKeepsThetaS) {
  AgentConfig c;
  c.alpha = 0.5;
  c.epsilon = 0.0;
  Agent agent(colourWallSchema(), 2, c);
  std::mt19937_64 rng(3);
  int a = 1;
  for (int i = 0; i < 64 && a != 0; ++i) wallEpisode(agent, 1, rng, &a);
  agent.resetTaskPart();
  EXPECT_EQ(agent.distinctObservations(), 0u);
  EXPECT_FALSE(agent.known(obs({1, 1})));
  double q[2];
  agent.qValues(obs({1, 1}), q);
  EXPECT_DOUBLE_EQ(q[0], -25.0);
  // Learning continues on the kept theta_S.
  wallEpisode(agent, 2, rng);
  EXPECT_EQ(agent.distinctObservations(), 1u);
}

TEST(Agent, SmdpStepsBootstrapWithGammaToTheK) {
  // One action, so no tie is drawn: 5, then 5 + 0.5 (10 + 0.9^2 * 5 - 5) = 9.525.
  for (const std::string learner : {"q-lambda", "q", "sarsa-lambda"}) {
    AgentConfig c;
    c.method = Method::kPlain;
    ASSERT_TRUE(parseNamed(learnerNames(), std::string(learner), c.learner));
    c.alpha = 0.5;
    c.gamma = 0.9;
    Agent agent(colourWallSchema(), 1, c);
    std::mt19937_64 rng(1);
    agent.beginEpisode(obs({0, 0}), rng);
    double q = 0.0;
    agent.step(10.0, obs({0, 0}), false, rng, 2);
    agent.qValues(obs({0, 0}), &q);
    EXPECT_DOUBLE_EQ(q, 5.0) << learner;
    agent.step(10.0, obs({0, 0}), false, rng, 2);
    agent.qValues(obs({0, 0}), &q);
    EXPECT_DOUBLE_EQ(q, 9.525) << learner;
  }
}

TEST(Agent, SetQValuesAndSeedStructure) {
  Agent agent(colourWallSchema(), 2, {});
  const double s[2] = {-4.0, 2.0};
  ASSERT_TRUE(agent.seedStructure(obs({1}), s));
  const double v[2] = {1.0, 7.0};
  ASSERT_TRUE(agent.setQValues(obs({3, 1}), v, 9));
  double q[2];
  agent.qValues(obs({3, 1}), q);
  EXPECT_DOUBLE_EQ(q[0], 1.0);
  EXPECT_DOUBLE_EQ(q[1], 7.0);
  EXPECT_EQ(agent.visits(obs({3, 1})), 9u);
  agent.qValues(obs({0, 1}), q);  // theta_S as seeded
  EXPECT_DOUBLE_EQ(q[0], -4.0);
  AgentConfig plain;
  plain.method = Method::kPlain;
  plain.q0 = 1.0;
  Agent p(colourWallSchema(), 2, plain);
  ASSERT_TRUE(p.seedStructure(obs({1}), s));
  p.qValues(obs({0, 1}), q);  // unseen: q0 + seed
  EXPECT_DOUBLE_EQ(q[0], -3.0);
  std::mt19937_64 rng(1);
  p.beginEpisode(obs({0, 1}), rng);  // new row starts at q0 + seed
  p.qValues(obs({0, 1}), q);
  EXPECT_DOUBLE_EQ(q[1], 3.0);
  EXPECT_TRUE(p.known(obs({0, 1})));
}

// A 10-cell corridor: start in cell 0, action 1 moves right, action 0 left; leaving at cell 0
// is a collision (-100), reaching cell 9 the goal (+100). Observations: the cell, and a
// structure bit "wall behind" (cell 0); the tiles variant sees the cell centre in metres.
struct Corridor {
  static constexpr int kCells = 10;
  static Schema schema() {
    Schema s;
    s.names = {"cell", "wallBehind"};
    s.maxValues = {kCells - 1, 1};
    s.taskDims = {0};
    s.structureDims = {1};
    s.continuousNames = {"x"};
    return s;
  }
  static Observation at(int cell) {
    Observation o = obs({cell, cell == 0 ? 1 : 0});
    o.nc = 1;
    o.c[0] = cell + 0.5;
    return o;
  }
  // One learning episode; returns true if it reached the goal.
  static bool episode(Agent& agent, std::mt19937_64& rng) {
    int cell = 0;
    int a = agent.beginEpisode(at(cell), rng);
    for (int t = 0; t < 200; ++t) {
      cell += a == 1 ? 1 : -1;
      const bool crash = cell < 0;
      const bool goal = cell == kCells - 1;
      a = agent.step(goal    ? 100.0
                     : crash ? -100.0
                             : 0.0,
                     at(std::max(cell, 0)), goal || crash, rng);
      if (goal || crash) {
        agent.endEpisode();
        return goal;
      }
    }
    agent.endEpisode();
    return false;
  }
};

TEST(Learning, QLambdaLearnsTheCorridorFromAFixedSeed) {
  for (const std::string method : {"plain", "tstc", "tiles", "acmac", "grid"}) {
    for (const std::string learner : {"q-lambda", "q", "sarsa-lambda"}) {
      AgentConfig c;
      ASSERT_TRUE(parseNamed(methodNames(), std::string(method), c.method));
      ASSERT_TRUE(parseNamed(learnerNames(), std::string(learner), c.learner));
      // Tilings: neighbouring cells share a third of them; grid: one grid cell per cell.
      c.tiles.widths[0] = method == "grid" ? 1.0 : 1.5;
      c.tiles.log2Size = 12;
      Agent agent(Corridor::schema(), 2, c);
      std::mt19937_64 rng(2024);
      for (int e = 0; e < 400; ++e) Corridor::episode(agent, rng);
      for (int cell = 0; cell < Corridor::kCells - 1; ++cell) {
        double q[2];
        agent.qValues(Corridor::at(cell), q);
        EXPECT_GT(q[1], q[0]) << method << " " << learner << " cell " << cell;
      }
      double q[2];
      agent.qValues(Corridor::at(8), q);  // one step from the goal: Q(8, right) -> 100
      EXPECT_NEAR(q[1], 100.0, 15.0) << method << " " << learner;
    }
  }
}

TEST(Learning, SameSeedSameAgent) {
  auto train = [](uint64_t seed) {
    Agent agent(Corridor::schema(), 2, {});
    std::mt19937_64 rng(seed);
    std::vector<double> values;
    for (int e = 0; e < 30; ++e) Corridor::episode(agent, rng);
    for (int cell = 0; cell < Corridor::kCells; ++cell) {
      double q[2];
      agent.qValues(Corridor::at(cell), q);
      values.insert(values.end(), q, q + 2);
    }
    return values;
  };
  EXPECT_EQ(train(9), train(9));
  EXPECT_NE(train(9), train(10));
}

TEST(Learning, TilesCountTouchedTiles) {
  AgentConfig c;
  c.method = Method::kTiles;
  c.tiles.log2Size = 12;
  Agent agent(Corridor::schema(), 2, c);
  std::mt19937_64 rng(1);
  agent.beginEpisode(Corridor::at(3), rng);
  EXPECT_EQ(agent.distinctObservations(), 10u);
  EXPECT_TRUE(agent.known(Corridor::at(3)));
  EXPECT_EQ(agent.visits(Corridor::at(3)), 1u);
  EXPECT_FALSE(agent.known(Corridor::at(7)));
  EXPECT_EQ(agent.learnedCount(), 0u);
  EXPECT_FALSE(agent.seedStructure(obs({1}), nullptr));
}

// A metric observation (x, y, theta) for the grid and A-CMAC tests.
Observation pose(double x, double y, double theta) {
  Observation o;
  o.nc = 3;
  o.c = {x, y, theta, 0.0};
  return o;
}

Schema metricSchema() {
  Schema s;
  s.continuousNames = {"x", "y", "theta"};
  return s;
}

TEST(Grid, CellsOfTheDefaultTileSize) {
  const TileConfig cells;  // 0.5 m x 0.5 m x 30 degrees, theta wraps at 2 pi
  const double deg = std::numbers::pi / 180.0;
  Observation c = gridCell(cells, pose(1.26, 0.49, 31.0 * deg));
  EXPECT_EQ(c.n, 3);
  EXPECT_EQ(c.nc, 0);
  EXPECT_EQ(c.v[0], 2);
  EXPECT_EQ(c.v[1], 0);
  EXPECT_EQ(c.v[2], 1);
  c = gridCell(cells, pose(-0.1, 3.0, -1.0 * deg));  // below zero: cell -1; theta wraps to 359
  EXPECT_EQ(c.v[0], -1);
  EXPECT_EQ(c.v[1], 6);
  EXPECT_EQ(c.v[2], 11);
  EXPECT_EQ(gridCell(cells, pose(0.0, 0.0, 2.0 * std::numbers::pi)).v[2], 0);
  EXPECT_EQ(gridCell(cells, pose(1e9, 0.0, 0.0)).v[0], 32767);  // clamped to int16
}

TEST(Grid, OneRowPerCellNoGeneralisation) {
  AgentConfig c;
  c.method = Method::kGrid;
  c.alpha = 0.5;
  c.gamma = 0.9;
  c.epsilon = 0.0;
  Agent agent(metricSchema(), 2, c);
  std::mt19937_64 rng(1);
  // Two poses in one cell, then a neighbouring cell; terminal reward 10 on the second step.
  agent.beginEpisode(pose(0.1, 0.1, 0.1), rng);
  agent.step(0.0, pose(0.4, 0.2, 0.3), false, rng);
  agent.step(10.0, pose(0.6, 0.1, 0.1), true, rng);
  agent.endEpisode();
  EXPECT_EQ(agent.distinctObservations(), 1u);
  EXPECT_EQ(agent.learnedCount(), 1u);
  EXPECT_EQ(agent.visits(pose(0.2, 0.2, 0.2)), 2u);
  EXPECT_FALSE(agent.known(pose(0.6, 0.1, 0.1)));
  // Both updates hit the one row: the first bootstraps on that row (all 0, delta 0), the second
  // moves the action taken towards 10 by alpha = 0.5: Q = 5 (the replacing trace dropped the
  // first action's); the neighbouring cell learned nothing.
  double q[2];
  agent.qValues(pose(0.3, 0.3, 0.3), q);
  EXPECT_DOUBLE_EQ(std::max(q[0], q[1]), 5.0);
  EXPECT_DOUBLE_EQ(std::min(q[0], q[1]), 0.0);
  agent.qValues(pose(0.6, 0.1, 0.1), q);
  EXPECT_DOUBLE_EQ(q[0], 0.0);
  EXPECT_DOUBLE_EQ(q[1], 0.0);
  // setQValues addresses the pose's cell.
  const double v[2] = {1.0, -2.0};
  EXPECT_TRUE(agent.setQValues(pose(0.9, 0.9, 0.0), v, 3));
  agent.qValues(pose(0.6, 0.6, 0.2), q);
  EXPECT_DOUBLE_EQ(q[1], -2.0);
  EXPECT_EQ(agent.visits(pose(0.6, 0.6, 0.2)), 3u);
  EXPECT_FALSE(agent.seedStructure(obs({1}), v));
}

TEST(Acmac, ValueIsTheMeanOfTheTilesAndStartsAtQ0) {
  AgentConfig c;
  c.method = Method::kAcmac;
  c.q0 = 4.0;
  c.alpha = 0.5;
  c.tiles.log2Size = 12;
  Agent agent(metricSchema(), 2, c);
  double q[2];
  agent.qValues(pose(3.0, 2.0, 1.0), q);
  EXPECT_DOUBLE_EQ(q[0], 4.0);  // every tile starts at q0, their mean is q0
  std::mt19937_64 rng(1);
  const int a = agent.beginEpisode(pose(3.0, 2.0, 1.0), rng);
  agent.step(10.0, pose(0.0, 0.0, 0.0), true, rng);
  agent.qValues(pose(3.0, 2.0, 1.0), q);
  EXPECT_DOUBLE_EQ(q[a], 7.0);  // each tile 4 + 0.5 (10 - 4)
  EXPECT_DOUBLE_EQ(q[1 - a], 4.0);
  EXPECT_EQ(agent.distinctObservations(), 10u);
  EXPECT_EQ(agent.learnedCount(), 0u);
  EXPECT_FALSE(agent.setQValues(pose(1.0, 1.0, 1.0), q, 1));
}

}  // namespace
}  // namespace rl
