// APSST on a small hand-built table: Q_S, pi_S, conf, Conf and counts computed by hand; the
// structure policy, seeding a new agent, and the hierarchical combination.
#include "rl/apsst.h"

#include <gtest/gtest.h>

#include <array>
#include "tests/rl/rl_test_util.h"

namespace rl {
namespace {

using test::obs;

// c (task, 0..2), structure w, u (0..1).
Schema schema() { return test::makeSchema({"c", "w", "u"}, {2, 1, 1}, {0}, {1, 2}); }

// The hand-built table (2 actions); normalised rows in the comments.
void fill(Agent& agent) {
  const double q1[2] = {-50.0, 10.0};  // (0,1,0): [-1, 0.2], greedy 1, 4 visits
  const double q2[2] = {20.0, 40.0};   // (1,1,0): [0.5, 1], greedy 1, 1 visit
  const double q3[2] = {-5.0, -10.0};  // (2,1,0): [-0.5, -1], greedy 0, 5 visits
  const double q4[2] = {8.0, 2.0};     // (0,0,0): [1, 0.25], greedy 0, 2 visits
  const double q5[2] = {0.0, 0.0};     // (1,0,0): all zero, skipped, 3 visits
  agent.setQValues(obs({0, 1, 0}), q1, 4);
  agent.setQValues(obs({1, 1, 0}), q2, 1);
  agent.setQValues(obs({2, 1, 0}), q3, 5);
  agent.setQValues(obs({0, 0, 0}), q4, 2);
  agent.setQValues(obs({1, 0, 0}), q5, 3);
}

AgentConfig plain() {
  AgentConfig c;
  c.method = Method::kPlain;
  return c;
}

TEST(Apsst, HandComputedStatistics) {
  Agent agent(schema(), 2, plain());
  fill(agent);
  const ApsstResult r = computeApsst(agent);
  EXPECT_EQ(r.structures.size(), 2u);
  EXPECT_EQ(r.skipped, 1u);
  const StructureStats* w1 = r.find(obs({1, 0}));
  ASSERT_NE(w1, nullptr);
  // Q_S(w1) = mean of [-1, 0.2], [0.5, 1], [-0.5, -1] = [-1/3, 1/15]; pi_S = 1.
  EXPECT_DOUBLE_EQ(w1->qs[0], -1.0 / 3.0);
  EXPECT_NEAR(w1->qs[1], 1.0 / 15.0, 1e-15);
  EXPECT_EQ(w1->action, 1);
  EXPECT_DOUBLE_EQ(w1->conf, 2.0 / 3.0);  // (2,1,0) prefers action 0
  EXPECT_EQ(w1->samples, 3u);
  EXPECT_EQ(w1->visits, 10u);
  const StructureStats* w0 = r.lookup(obs({2, 0, 0}));  // by a full observation
  ASSERT_NE(w0, nullptr);
  EXPECT_DOUBLE_EQ(w0->qs[0], 1.0);
  EXPECT_DOUBLE_EQ(w0->qs[1], 0.25);
  EXPECT_EQ(w0->action, 0);
  EXPECT_DOUBLE_EQ(w0->conf, 1.0);
  EXPECT_EQ(w0->samples, 1u);
  EXPECT_EQ(w0->visits, 2u);  // the skipped all-zero observation does not count
  // Conf = (2/3 * 10 + 1 * 2) / 12 = 13/18.
  EXPECT_DOUBLE_EQ(r.conf, 13.0 / 18.0);
  EXPECT_EQ(r.find(obs({1, 1})), nullptr);
}

TEST(Apsst, RarelyVisitedObservationsAreNoSamples) {
  Agent agent(schema(), 2, plain());
  fill(agent);
  // minVisits 4: (1,1,0) with 1 visit and (0,0,0) with 2 are left out, (1,0,0) is still all zero.
  const ApsstResult r = computeApsst(agent, 4);
  EXPECT_EQ(r.rare, 3u);  // (1,1,0), (0,0,0) and the all-zero (1,0,0) with 3 visits
  EXPECT_EQ(r.skipped, 0u);
  ASSERT_EQ(r.structures.size(), 1u);
  const StructureStats* w1 = r.find(obs({1, 0}));
  ASSERT_NE(w1, nullptr);
  // Q_S(w1) = mean of [-1, 0.2] and [-0.5, -1] = [-0.75, -0.4]: pi_S = 1, which only (0,1,0)
  // prefers.
  EXPECT_DOUBLE_EQ(w1->qs[0], -0.75);
  EXPECT_DOUBLE_EQ(w1->qs[1], -0.4);
  EXPECT_EQ(w1->action, 1);
  EXPECT_DOUBLE_EQ(w1->conf, 0.5);
  EXPECT_EQ(w1->samples, 2u);
  EXPECT_EQ(w1->visits, 9u);
  EXPECT_EQ(r.find(obs({0, 0})), nullptr);
  EXPECT_DOUBLE_EQ(r.conf, 0.5);
  // minVisits 1 is every visited observation, as computeApsst(agent).
  EXPECT_EQ(computeApsst(agent, 1).structures.size(), 2u);
}

TEST(Apsst, TstcAgentUsesFullQ) {
  // TSTC: Q(omega) = theta_F + theta_S is what gets normalised, whatever the split.
  Agent agent(schema(), 2, {});
  const double seed[2] = {100.0, -100.0};
  agent.seedStructure(obs({1, 0}), seed);
  fill(agent);
  const ApsstResult r = computeApsst(agent);
  EXPECT_DOUBLE_EQ(r.conf, 13.0 / 18.0);
  EXPECT_DOUBLE_EQ(r.find(obs({1, 0}))->qs[0], -1.0 / 3.0);
}

TEST(Apsst, NormalizeByMaxAbs) {
  double q[3] = {-4.0, 2.0, 1.0};
  EXPECT_TRUE(normalizeByMaxAbs(q, 3));
  EXPECT_DOUBLE_EQ(q[0], -1.0);
  EXPECT_DOUBLE_EQ(q[1], 0.5);
  double z[2] = {0.0, 0.0};
  EXPECT_FALSE(normalizeByMaxAbs(z, 2));
}

TEST(StructurePolicy, ActsOnStructureOnly) {
  Agent agent(schema(), 2, plain());
  fill(agent);
  StructurePolicy policy(computeApsst(agent));
  std::mt19937_64 rng(5);
  // Any colour, even one never seen, with structure w1 -> 1, w0 -> 0.
  for (int c : {0, 2, 7}) {
    EXPECT_EQ(policy.act(obs({c, 1, 0}), rng), 1);
    EXPECT_EQ(policy.act(obs({c, 0, 0}), rng), 0);
  }
  EXPECT_FALSE(policy.knows(obs({0, 1, 1})));
  // Unseen structure, fallback random: both actions occur.
  std::array<int, 2> counts{};
  for (int i = 0; i < 200; ++i) ++counts[static_cast<size_t>(policy.act(obs({0, 1, 1}), rng))];
  EXPECT_GT(counts[0], 50);
  EXPECT_GT(counts[1], 50);
  // Fallback nearest: (1,1) is one bit from w1 = (1,0), two from (0,0).
  ApsstConfig nearest;
  nearest.fallback = "nearest";
  StructurePolicy near(computeApsst(agent), nearest);
  for (int i = 0; i < 20; ++i) EXPECT_EQ(near.act(obs({0, 1, 1}), rng), 1);
}

TEST(InitFromStructure, SeedsThetaSOrNewRows) {
  Agent source(schema(), 2, plain());
  fill(source);
  const ApsstResult r = computeApsst(source);
  ApsstConfig cfg;
  cfg.seedScale = 3.0;
  // TSTC: theta_S = 3 Q_S, visible in any unseen context.
  Agent tstc(schema(), 2, {});
  ASSERT_TRUE(initFromStructure(tstc, r, cfg));
  double q[2];
  tstc.qValues(obs({2, 0, 0}), q);
  EXPECT_DOUBLE_EQ(q[0], 3.0);
  EXPECT_DOUBLE_EQ(q[1], 0.75);
  EXPECT_EQ(tstc.distinctObservations(), 0u);
  // plain: new rows start at q0 + 3 Q_S(ssd).
  AgentConfig c = plain();
  c.q0 = 0.5;
  Agent p(schema(), 2, c);
  ASSERT_TRUE(initFromStructure(p, r, cfg));
  std::mt19937_64 rng(2);
  p.beginEpisode(obs({1, 1, 0}), rng);
  p.qValues(obs({1, 1, 0}), q);
  EXPECT_DOUBLE_EQ(q[0], 0.5 - 1.0);
  EXPECT_DOUBLE_EQ(q[1], 0.5 + 0.2);
  // Tiles cannot take structure values; a different ssd is refused.
  Schema metric = schema();
  metric.continuousNames = {"x"};
  AgentConfig tiles;
  tiles.method = Method::kTiles;
  tiles.tiles.log2Size = 8;
  Agent t(metric, 2, tiles);
  EXPECT_FALSE(initFromStructure(t, r, cfg));
  Schema other = schema();
  other.structureDims = {1};
  Agent o(other, 2, {});
  EXPECT_FALSE(initFromStructure(o, r, cfg));
}

TEST(HierarchicalQ, MixesNormalisedTaskAndStructureValues) {
  Agent agent(schema(), 2, plain());
  fill(agent);
  const ApsstResult r = computeApsst(agent);
  HierarchicalQ h(agent, r, 0.25);
  double q[2];
  // (0,1,0): 0.25 * [-1, 0.2] + 0.75 * [-1/3, 1/15] = [-0.5, 0.1].
  h.qValues(obs({0, 1, 0}), q);
  EXPECT_DOUBLE_EQ(q[0], -0.5);
  EXPECT_NEAR(q[1], 0.1, 1e-15);
  // Unseen observation: only the structure part, 0.75 * [1, 0.25].
  h.qValues(obs({2, 0, 0}), q);
  EXPECT_DOUBLE_EQ(q[0], 0.75);
  EXPECT_DOUBLE_EQ(q[1], 0.1875);
  std::mt19937_64 rng(1);
  EXPECT_EQ(h.greedyAction(obs({2, 0, 0}), rng), 0);
  // (2,1,0) prefers 0 on its own ([-0.5, -1]); with mu = 0.25 the structure wins: 1.
  EXPECT_EQ(h.greedyAction(obs({2, 1, 0}), rng), 1);
  HierarchicalQ taskOnly(agent, r, 1.0);
  EXPECT_EQ(taskOnly.greedyAction(obs({2, 1, 0}), rng), 0);
}

}  // namespace
}  // namespace rl
