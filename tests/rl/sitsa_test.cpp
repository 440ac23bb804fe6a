// SITSA: cert with n_min, the non-decision set O_NDesc, Theta and learning on Theta(O).
#include "rl/sitsa.h"

#include <gtest/gtest.h>
#include "tests/rl/rl_test_util.h"

namespace rl {
namespace {

using test::obs;

// c (task, 0..9), structure w, u; plus a dimension outside both index sets, e.g. a count.
Schema schema() { return test::makeSchema({"c", "w", "u", "extra"}, {9, 1, 1, 3}, {0}, {1, 2}); }

// Structure A = (1,0): 5 samples all preferring 1 (cert 1); B = (0,0): 5 samples, 4 prefer 0
// (conf 0.8); C = (1,1): 4 samples all preferring 1 (too few: cert 0).
ApsstResult previousTask() {
  AgentConfig c;
  c.method = Method::kPlain;
  Agent agent(schema(), 2, c);
  const double right[2] = {-1.0, 1.0};
  const double left[2] = {1.0, -1.0};
  for (int i = 0; i < 5; ++i) agent.setQValues(obs({i, 1, 0, 0}), right, 1);
  for (int i = 0; i < 5; ++i) agent.setQValues(obs({i, 0, 0, 0}), i == 4 ? right : left, 1);
  for (int i = 0; i < 4; ++i) agent.setQValues(obs({i, 1, 1, 0}), right, 1);
  return computeApsst(agent);
}

TEST(Sitsa, CertaintyNeedsEnoughSamples) {
  const ApsstResult r = previousTask();
  const SitsaConfig cfg;
  EXPECT_DOUBLE_EQ(certainty(*r.find(obs({1, 0})), cfg), 1.0);
  EXPECT_DOUBLE_EQ(certainty(*r.find(obs({0, 0})), cfg), 0.8);
  EXPECT_DOUBLE_EQ(certainty(*r.find(obs({1, 1})), cfg), 0.0);
  SitsaConfig four;
  four.minSamples = 4;
  EXPECT_DOUBLE_EQ(certainty(*r.find(obs({1, 1})), four), 1.0);
}

TEST(Sitsa, NonDecisionSetAndTheta) {
  const SitsaTransform theta(schema(), previousTask());
  ASSERT_EQ(theta.nonDecision().size(), 1u);
  EXPECT_TRUE(sameDiscrete(theta.nonDecision().at(0), obs({1, 0})));
  // Non-decision: everything outside ssd becomes bottom.
  const Observation t = theta.apply(obs({7, 1, 0, 2}));
  EXPECT_TRUE(sameDiscrete(t, obs({kBottom, 1, 0, kBottom})));
  EXPECT_FALSE(theta.isDecisionState(obs({7, 1, 0, 2})));
  // Decision states keep their task part.
  EXPECT_TRUE(sameDiscrete(theta.apply(obs({7, 0, 0, 2})), obs({7, 0, 0, 2})));
  EXPECT_TRUE(sameDiscrete(theta.apply(obs({7, 1, 1, 2})), obs({7, 1, 1, 2})));
  EXPECT_TRUE(theta.isDecisionState(obs({7, 1, 1, 2})));
  EXPECT_TRUE(theta.isDecisionState(obs({7, 0, 1, 2})));  // never seen
  SitsaConfig loose;
  loose.certThreshold = 0.8;
  EXPECT_EQ(SitsaTransform(schema(), previousTask(), loose).nonDecision().size(), 2u);
}

TEST(Sitsa, StructureActionIsTheEarlierPolicyInNonDecisionStructures) {
  const SitsaTransform theta(schema(), previousTask());
  EXPECT_EQ(theta.structureAction(obs({7, 1, 0, 2})), 1);   // A: pi_S = 1, non-decision
  EXPECT_EQ(theta.structureAction(obs({7, 0, 0, 2})), -1);  // B: a decision structure
  EXPECT_EQ(theta.structureAction(obs({7, 0, 1, 2})), -1);  // never seen
  EXPECT_EQ(theta.structureAction(theta.apply(obs({3, 1, 0, 0}))), 1);  // also on Theta(o)
}

TEST(Sitsa, LearningOnThetaNeedsFewerStates) {
  const SitsaTransform theta(schema(), previousTask());
  Agent raw(schema(), 2, {});
  Agent abstracted(schema(), 2, {});
  std::mt19937_64 rng(4);
  for (int c = 0; c < 10; ++c) {
    for (const Observation& o : {obs({c, 1, 0, 0}), obs({c, 0, 0, 0})}) {
      raw.beginEpisode(o, rng);
      abstracted.beginEpisode(theta.apply(o), rng);
    }
  }
  EXPECT_EQ(raw.distinctObservations(), 20u);
  EXPECT_EQ(abstracted.distinctObservations(), 11u);  // 10 decision + 1 non-decision
}

TEST(Sitsa, OtherStructureSpaceGivesNoNonDecisionStates) {
  Schema other = schema();
  other.structureDims = {1};
  const SitsaTransform theta(other, previousTask());
  EXPECT_EQ(theta.nonDecision().size(), 0u);
  EXPECT_TRUE(theta.isDecisionState(obs({7, 1, 0, 2})));
}

}  // namespace
}  // namespace rl
