// The shortest-path oracle and its imitation on observations (observe --aliasing).
#include "app/lab/aliasing.h"

#include <gtest/gtest.h>

#include <string>

#include "app/lab/training.h"
#include "engine/sim/world.h"

namespace {

// A 6 x 3 m room with a half wall at x = 3 between the start side and the goal at (5, 1).
struct Room {
  engine::Map map;
  std::unique_ptr<lab::Session> session;
  explicit Room(const std::string& repr = "le-rlpr") {
    lab::TrainConfig c;
    c.map = "tests/app/data/small_room.json";
    c.episodes = 0;
    c.eval.starts = 40;
    std::string error;
    EXPECT_TRUE(lab::setConfigValue(c, "repr", repr, error)) << error;
    EXPECT_TRUE(lab::loadConfigMap(c.map, map, error)) << error;
    session = lab::startRun(map, c, error);
    EXPECT_NE(session, nullptr) << error;
  }
};

TEST(PathOracle, GoesStraightAtTheGoalAndTurnsTowardsIt) {
  Room room;
  const lab::PathOracle oracle(room.session->evaluator(), 0.1);
  // (4.2, 1.0) sees the goal at (5, 1) straight ahead (heading 0): forward.
  EXPECT_EQ(oracle.action({4.2, 1.0, 0.0}), engine::kActionForward);
  // Facing north (+90°) with the goal to the east: turn right; facing south: turn left.
  EXPECT_EQ(oracle.action({4.2, 1.0, engine::kPi / 2}), engine::kActionRight);
  EXPECT_EQ(oracle.action({4.2, 1.0, -engine::kPi / 2}), engine::kActionLeft);
  // West of the half wall, facing the goal through it: the path goes round its north end
  // (x = 3, y = 1.8), so the oracle turns left, towards the gap.
  EXPECT_EQ(oracle.action({2.0, 0.6, 0.0}), engine::kActionLeft);
}

TEST(AliasingBound, OracleIsShortAndItsImitationLearnsFromIt) {
  Room room;
  lab::AliasingConfig config;
  config.rounds = 3;
  config.starts = 100;
  lab::AliasingBound b;
  std::string error;
  ASSERT_TRUE(lab::aliasingBound(room.session->evaluator(), config, b, error)) << error;
  // The oracle from the 40 test starts: nearly always there, close to the shortest path (on
  // paths of 1-4 m the turns on the spot, 0.1 m each, weigh more than on an office floor).
  EXPECT_GE(b.oracle.successRate, 0.9);
  ASSERT_TRUE(b.oracle.meanPathRatio.has_value());
  EXPECT_LE(*b.oracle.meanPathRatio, 1.5);
  // The imitation on le-RLPR observations: labels from every round, most of them consistent
  // within their observation, and it reaches the goal from most test starts.
  EXPECT_GT(b.labels, 1000u);
  EXPECT_GT(b.distinct, 10u);
  EXPECT_GT(b.agreement, 0.5);
  EXPECT_LE(b.agreement, 1.0);
  EXPECT_GE(b.imitation.successRate, 0.5);
  // Deterministic per seed.
  lab::AliasingBound again;
  ASSERT_TRUE(lab::aliasingBound(room.session->evaluator(), config, again, error)) << error;
  EXPECT_EQ(again.labels, b.labels);
  EXPECT_EQ(again.imitation.successRate, b.imitation.successRate);
}

TEST(AliasingBound, RefusesARepresentationWithoutObservationsAndBadSettings) {
  Room metric("metric");
  lab::AliasingBound b;
  std::string error;
  EXPECT_FALSE(lab::aliasingBound(metric.session->evaluator(), {}, b, error));
  EXPECT_NE(error.find("representation metric"), std::string::npos) << error;
  Room room;
  lab::AliasingConfig bad;
  bad.rounds = 0;
  EXPECT_FALSE(lab::aliasingBound(room.session->evaluator(), bad, b, error));
  EXPECT_NE(error.find("rounds"), std::string::npos) << error;
}

}  // namespace
