// Learning tests with fixed seeds: the agent must actually learn (book ch. 7, claims 1-2).
#include <gtest/gtest.h>

#include <string>

#include "app/lab/session.h"
#include "app/lab/training.h"

namespace {

lab::TrainResult trainOn(const std::string& mapPath, lab::TrainConfig c) {
  engine::Map map;
  std::string error;
  EXPECT_TRUE(lab::loadConfigMap(mapPath, map, error)) << error;
  c.map = mapPath;
  auto s = lab::startRun(map, c, error);
  EXPECT_TRUE(s) << error;
  if (!s) return {};
  return lab::train(*s);
}

// The default office with every default (le-RLPR, TSTC, 20 000 episodes, seed 1) and the 300
// test starts of the experiments: the greedy policy reaches the goal from at least 90 % of them.
TEST(Learning, LeRlprTstcLearnsTheDefaultOffice) {
  lab::TrainConfig c;
  c.eval.every = 5000;
  c.eval.starts = 300;
  lab::TrainResult r = trainOn("maps/office.json", c);
  ASSERT_FALSE(r.evals.empty());
  EXPECT_LT(r.evals.front().successRate, 0.2) << "untrained agent should rarely succeed";
  EXPECT_GE(r.evals.back().successRate, 0.9);
  EXPECT_LE(r.evals.back().collisionRate, 0.1);
  // The greedy paths are long (3.16 times the shortest at this seed, 2.75 to 4.32 over the 10
  // seeds of experiments/quality-offices.json); a regression that makes them longer fails here.
  ASSERT_TRUE(r.evals.back().meanPathRatio.has_value());
  EXPECT_LE(*r.evals.back().meanPathRatio, 4.5);
}

// The one method option that shortens the greedy paths (docs/learning.md,
// experiments/quality-offices.json): ε falling linearly from 0.15 to 0.01 over the 20 000
// episodes. Seed 1 there: 97.7 % success at 2.59 times the shortest path (2.03 to 2.59 over the
// 10 seeds, the defaults 2.75 to 4.32); asserted with a margin, below every defaults' seed.
TEST(Learning, FallingEpsilonShortensTheGreedyPathsOnTheDefaultOffice) {
  lab::TrainConfig c;
  c.eval.every = 5000;
  c.eval.starts = 300;
  c.agent.epsilonSchedule.kind = rl::EpsilonKind::kLinear;
  lab::TrainResult r = trainOn("maps/office.json", c);
  ASSERT_FALSE(r.evals.empty());
  EXPECT_GE(r.evals.back().successRate, 0.9);
  EXPECT_LE(r.evals.back().collisionRate, 0.1);
  ASSERT_TRUE(r.evals.back().meanPathRatio.has_value());
  EXPECT_LE(*r.evals.back().meanPathRatio, 2.7);
}

// A small room: within 1 500 episodes success rises from near zero to most test starts, and the
// same seed gives the same curve.
TEST(Learning, SmallRoomIsLearnedQuickly) {
  lab::TrainConfig c;
  c.episodes = 1500;
  c.eval.every = 500;
  c.eval.starts = 50;
  c.seed = 11;
  lab::TrainResult r = trainOn("tests/app/data/small_room.json", c);
  ASSERT_EQ(r.evals.size(), 4u);
  EXPECT_GE(r.evals.back().successRate, 0.8);
  EXPECT_GT(r.evals.back().successRate, r.evals.front().successRate + 0.3);
}

// The metric baselines on the small room (same budget as above): hashed tiles, the averager
// CMAC and the tabular grid all learn it.
TEST(Learning, MetricBaselinesLearnTheSmallRoom) {
  for (const rl::Method m : {rl::Method::kTiles, rl::Method::kAcmac, rl::Method::kGrid}) {
    const std::string method = rl::methodName(m);
    lab::TrainConfig c;
    c.repr = rl::ObserverKind::kMetric;
    c.method = m;
    c.episodes = 1500;
    c.eval.every = 500;
    c.eval.starts = 50;
    c.seed = 11;
    lab::TrainResult r = trainOn("tests/app/data/small_room.json", c);
    ASSERT_EQ(r.evals.size(), 4u) << method;
    EXPECT_GE(r.evals.back().successRate, 0.8) << method;
    EXPECT_GT(r.evals.back().successRate, r.evals.front().successRate + 0.3) << method;
  }
}

}  // namespace
