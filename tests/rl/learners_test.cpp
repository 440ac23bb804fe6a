// Hand-computed TD updates: one-step Q-learning, TD(0), Watkins Q(lambda) with
// replacing traces on a 3-state chain (incl. the cut after an exploratory action), SARSA(lambda),
// and the averager CMAC (A-CMAC) against the summing tile coding.
#include "rl/learners.h"

#include <gtest/gtest.h>

#include <cmath>

namespace rl {
namespace {

FeatureVec tabular(uint32_t row) {
  FeatureVec f;
  f.push(featureId(0, row));
  return f;
}

LinearQ table(int rows, int actions) {
  LinearQ q(actions);
  for (int i = 0; i < rows; ++i) q.addRow(0);
  return q;
}

TEST(QLearning, RepeatedTransitionHandComputed) {
  // alpha 0.5, gamma 0.9, r 10 on s -> s: 0 + 0.5 (10 + 0 - 0) = 5, 5 + 0.5 (10 + 4.5 - 5) = 9.75.
  LinearQ q = table(1, 2);
  const FeatureVec s = tabular(0);
  double next[2];
  q.values(s, next);
  EXPECT_DOUBLE_EQ(qLearningUpdate(q, s, 0, 10.0, next, 0.5, 0.9), 10.0);
  EXPECT_DOUBLE_EQ(q.value(s, 0), 5.0);
  q.values(s, next);
  qLearningUpdate(q, s, 0, 10.0, next, 0.5, 0.9);
  EXPECT_DOUBLE_EQ(q.value(s, 0), 9.75);
  EXPECT_DOUBLE_EQ(q.value(s, 1), 0.0);
}

TEST(QLearning, LearnerKindQMatchesFreeFunction) {
  LinearQ q = table(1, 2);
  Learner learner(LearnerKind::kQ, {0.5, 0.9, 0.9, 0.01});
  const FeatureVec s = tabular(0);
  double next[2];
  for (double expected : {5.0, 9.75}) {
    q.values(s, next);
    learner.update(q, s, 0, 10.0, next, 0);
    EXPECT_DOUBLE_EQ(q.value(s, 0), expected);
  }
  EXPECT_TRUE(learner.traces().entries().empty());
}

TEST(QLearning, SmdpStepBootstrapsWithGammaToTheK) {
  // Two primitive steps: 5, then 5 + 0.5 (10 + 0.81 * 5 - 5) = 9.525; traces decay by 0.81 lambda.
  LinearQ q = table(1, 2);
  Learner learner(LearnerKind::kQLambda, {0.5, 0.9, 0.5, 0.01});
  const FeatureVec s = tabular(0);
  double next[2];
  for (double expected : {5.0, 9.525}) {
    q.values(s, next);
    learner.update(q, s, 0, 10.0, next, 0, 2);
    EXPECT_DOUBLE_EQ(q.value(s, 0), expected);
  }
  EXPECT_DOUBLE_EQ(learner.traces().trace(featureId(0, 0), 0), 0.405);
  Learner oneStep(LearnerKind::kQ, {0.5, 0.9, 0.5, 0.01});
  LinearQ p = table(1, 2);
  for (double expected : {5.0, 9.525}) {
    p.values(s, next);
    oneStep.update(p, s, 0, 10.0, next, 0, 2);
    EXPECT_DOUBLE_EQ(p.value(s, 0), expected);
  }
}

TEST(QLearning, TerminalTargetIsReward) {
  LinearQ q = table(1, 2);
  qLearningUpdate(q, tabular(0), 1, -100.0, nullptr, 0.5, 0.9);
  EXPECT_DOUBLE_EQ(q.value(tabular(0), 1), -50.0);
}

TEST(QLearning, StepIsSharedAmongActiveFeatures) {
  // Two features (as TSTC): each moves by alpha/2 delta, so Q moves by alpha delta.
  LinearQ q(2);
  q.addRow(0);
  q.addRow(1);
  FeatureVec s;
  s.push(featureId(0, 0));
  s.push(featureId(1, 0));
  qLearningUpdate(q, s, 0, 10.0, nullptr, 0.5, 0.9);
  EXPECT_DOUBLE_EQ(q.row(featureId(0, 0))[0], 2.5);
  EXPECT_DOUBLE_EQ(q.row(featureId(1, 0))[0], 2.5);
  EXPECT_DOUBLE_EQ(q.value(s, 0), 5.0);
}

TEST(TdZero, RepeatedTransitionHandComputed) {
  LinearQ v = table(2, 1);
  const FeatureVec s = tabular(0);
  tdZeroUpdate(v, s, 10.0, &s, 0.5, 0.9);
  EXPECT_DOUBLE_EQ(v.value(s, 0), 5.0);
  tdZeroUpdate(v, s, 10.0, &s, 0.5, 0.9);
  EXPECT_DOUBLE_EQ(v.value(s, 0), 9.75);
  const FeatureVec t = tabular(1);
  tdZeroUpdate(v, t, 0.0, &s, 0.5, 0.9);  // 0 + 0.5 (0 + 0.9 * 9.75 - 0)
  EXPECT_DOUBLE_EQ(v.value(t, 0), 4.3875);
}

// 3-state chain s0 -> s1 -> s2 -> terminal (r = 10), alpha 0.5, gamma 0.9, lambda 0.8.
class ChainTest : public ::testing::Test {
 protected:
  static constexpr LearnerParams kParams{0.5, 0.9, 0.8, 0.01};
  double nextQ(const LinearQ& q, uint32_t row, double* out) {
    q.values(tabular(row), out);
    return out[0];
  }
  // First episode: always action 0, rewards 0, 0, 10.
  void firstEpisode(Learner& learner, LinearQ& q) {
    double n[2];
    learner.beginEpisode();
    nextQ(q, 1, n);
    learner.update(q, tabular(0), 0, 0.0, n, 0);
    nextQ(q, 2, n);
    learner.update(q, tabular(1), 0, 0.0, n, 0);
    learner.update(q, tabular(2), 0, 10.0, nullptr, 0);
  }
};

TEST_F(ChainTest, QLambdaFirstEpisodeCreditsTheWholeChain) {
  LinearQ q = table(3, 2);
  Learner learner(LearnerKind::kQLambda, kParams);
  firstEpisode(learner, q);
  // delta = 10 at the end; traces 1, 0.72, 0.5184: Q += 0.5 * 10 * e.
  EXPECT_DOUBLE_EQ(q.value(tabular(2), 0), 5.0);
  EXPECT_DOUBLE_EQ(q.value(tabular(1), 0), 3.6);
  EXPECT_DOUBLE_EQ(q.value(tabular(0), 0), 2.592);
  EXPECT_DOUBLE_EQ(q.value(tabular(0), 1), 0.0);
  EXPECT_TRUE(learner.traces().entries().empty());  // terminal clears
}

TEST_F(ChainTest, QLambdaCutsTracesAfterExploratoryAction) {
  LinearQ q = table(3, 2);
  Learner learner(LearnerKind::kQLambda, kParams);
  firstEpisode(learner, q);
  learner.beginEpisode();
  double n[2];
  // s0 --a0--> s1, where the exploratory a1 is chosen: delta = 0.9 * 3.6 - 2.592 = 0.648.
  nextQ(q, 1, n);
  EXPECT_NEAR(learner.update(q, tabular(0), 0, 0.0, n, 1), 0.648, 1e-12);
  EXPECT_NEAR(q.value(tabular(0), 0), 2.916, 1e-12);
  EXPECT_TRUE(learner.traces().entries().empty());  // cut: a1 is not greedy in s1
  // s1 --a1--> s2: delta = 0.9 * 5 - 0 = 4.5; s0 gets nothing because its trace was cut.
  nextQ(q, 2, n);
  EXPECT_NEAR(learner.update(q, tabular(1), 1, 0.0, n, 0), 4.5, 1e-12);
  EXPECT_NEAR(q.value(tabular(1), 1), 2.25, 1e-12);
  EXPECT_NEAR(q.value(tabular(0), 0), 2.916, 1e-12);
  EXPECT_NEAR(learner.traces().trace(featureId(0, 1), 1), 0.72, 1e-12);
  // Replacing: taking a0 in s1 now sets e(s1, a0) = 1 and drops e(s1, a1).
  // delta = 0.9 * 5 - 3.6 = 0.9: Q(s1, a0) += 0.45, Q(s1, a1) stays.
  nextQ(q, 2, n);
  learner.update(q, tabular(1), 0, 0.0, n, 0);
  EXPECT_NEAR(q.value(tabular(1), 0), 4.05, 1e-12);
  EXPECT_NEAR(q.value(tabular(1), 1), 2.25, 1e-12);
  EXPECT_DOUBLE_EQ(learner.traces().trace(featureId(0, 1), 1), 0.0);
  EXPECT_NEAR(learner.traces().trace(featureId(0, 1), 0), 0.72, 1e-12);
  EXPECT_EQ(learner.traces().entries().size(), 1u);
}

TEST_F(ChainTest, ExploratoryActionThatTiesForMaxKeepsTraces) {
  LinearQ q = table(3, 2);
  Learner learner(LearnerKind::kQLambda, kParams);
  double n[2] = {0.0, 0.0};
  learner.update(q, tabular(0), 0, 0.0, n, 1);  // a1 ties with a0: still greedy
  EXPECT_NEAR(learner.traces().trace(featureId(0, 0), 0), 0.72, 1e-12);
}

TEST_F(ChainTest, SarsaLambdaFollowsTheChosenAction) {
  LinearQ q = table(3, 2);
  Learner learner(LearnerKind::kSarsaLambda, kParams);
  firstEpisode(learner, q);
  EXPECT_DOUBLE_EQ(q.value(tabular(0), 0), 2.592);
  learner.beginEpisode();
  double n[2];
  // s0 --a0--> s1 choosing a1: delta = 0.9 * Q(s1, a1) - 2.592 = -2.592; traces kept.
  nextQ(q, 1, n);
  EXPECT_NEAR(learner.update(q, tabular(0), 0, 0.0, n, 1), -2.592, 1e-12);
  EXPECT_NEAR(q.value(tabular(0), 0), 1.296, 1e-12);
  EXPECT_NEAR(learner.traces().trace(featureId(0, 0), 0), 0.72, 1e-12);
  // s1 --a1--> s2 choosing a0: delta = 4.5; Q(s1,a1) += 2.25, Q(s0,a0) += 0.5*4.5*0.72 = 1.62.
  nextQ(q, 2, n);
  learner.update(q, tabular(1), 1, 0.0, n, 0);
  EXPECT_NEAR(q.value(tabular(1), 1), 2.25, 1e-12);
  EXPECT_NEAR(q.value(tabular(0), 0), 2.916, 1e-12);
}

// Two tiles per state, Q their mean (A-CMAC): s_a = {t0, t1}, s_b = {t1, t2} share tile t1.
FeatureVec mean(uint32_t first, uint32_t second) {
  FeatureVec f;
  f.push(featureId(0, first));
  f.push(featureId(0, second));
  f.scale = 0.5;
  return f;
}

TEST(Acmac, EachTileMovesTowardsTheTarget) {
  // alpha 0.5, terminal targets: s_b <- 16, then s_a <- 10.
  // s_b: w1 = w2 = 0 + 0.5 (16 - 0) = 8, Q(s_b) = 8.
  // s_a: Q = (0 + 8) / 2 = 4; w0 = 0 + 0.5 (10 - 0) = 5, w1 = 8 + 0.5 (10 - 8) = 9; Q(s_a) = 7,
  // and Q(s_b) = (9 + 8) / 2 = 8.5 stays between the two targets.
  for (LearnerKind kind : {LearnerKind::kQ, LearnerKind::kQLambda, LearnerKind::kSarsaLambda}) {
    LinearQ q = table(3, 2);
    Learner learner(kind, {0.5, 0.9, 0.8, 0.01, {.averager = true}});
    EXPECT_DOUBLE_EQ(learner.update(q, mean(1, 2), 0, 16.0, nullptr, 0), 16.0);
    EXPECT_DOUBLE_EQ(q.value(mean(1, 2), 0), 8.0);
    learner.beginEpisode();
    EXPECT_DOUBLE_EQ(learner.update(q, mean(0, 1), 0, 10.0, nullptr, 0), 6.0);
    EXPECT_DOUBLE_EQ(q.row(featureId(0, 0))[0], 5.0);
    EXPECT_DOUBLE_EQ(q.row(featureId(0, 1))[0], 9.0);
    EXPECT_DOUBLE_EQ(q.value(mean(0, 1), 0), 7.0);
    EXPECT_DOUBLE_EQ(q.value(mean(1, 2), 0), 8.5);
    EXPECT_DOUBLE_EQ(q.value(mean(1, 2), 1), 0.0);
  }
  // The summing tile coding (step alpha / 2 on each tile, Q = sum) reaches the same Q(s_a) = 7
  // but with w0 = 1.5, w1 = 5.5, w2 = 4, so Q(s_b) = 9.5: outside the targets seen at s_b.
  LinearQ q = table(3, 2);
  FeatureVec a = mean(0, 1), b = mean(1, 2);
  a.scale = b.scale = 1.0;
  qLearningUpdate(q, b, 0, 16.0, nullptr, 0.5, 0.9);
  qLearningUpdate(q, a, 0, 10.0, nullptr, 0.5, 0.9);
  EXPECT_DOUBLE_EQ(q.value(a, 0), 7.0);
  EXPECT_DOUBLE_EQ(q.value(b, 0), 9.5);
}

TEST(Acmac, RepeatedTransitionHandComputed) {
  // s -> s with r = 10: each tile 0 + 0.5 (10 - 0) = 5, then 5 + 0.5 (10 + 0.9 * 5 - 5) = 9.75.
  LinearQ q = table(2, 2);
  Learner learner(LearnerKind::kQLambda, {0.5, 0.9, 0.8, 0.01, {.averager = true}});
  double next[2];
  for (double expected : {5.0, 9.75}) {
    q.values(mean(0, 1), next);
    learner.update(q, mean(0, 1), 0, 10.0, next, 0);
    EXPECT_DOUBLE_EQ(q.row(featureId(0, 0))[0], expected);
    EXPECT_DOUBLE_EQ(q.row(featureId(0, 1))[0], expected);
    EXPECT_DOUBLE_EQ(q.value(mean(0, 1), 0), expected);
  }
}

TEST(Acmac, TracesCarryDeltaToEarlierTiles) {
  // s0 = {t0, t1} -> s1 = {t2, t3} -> terminal r = 10; alpha 0.5, gamma 0.9, lambda 0.8.
  // Step 1: delta = 0. Step 2: delta = 10; s1's tiles 0.5 (10 - 0) = 5, s0's tiles (trace
  // 0.72) 0.5 * 0.72 * 10 = 3.6 each, so Q(s0) = 3.6 (a pull towards their mean 0 adds nothing).
  LinearQ q = table(4, 2);
  Learner learner(LearnerKind::kQLambda, {0.5, 0.9, 0.8, 0.01, {.averager = true}});
  double next[2];
  q.values(mean(2, 3), next);
  EXPECT_DOUBLE_EQ(learner.update(q, mean(0, 1), 0, 0.0, next, 0), 0.0);
  learner.update(q, mean(2, 3), 0, 10.0, nullptr, 0);
  EXPECT_DOUBLE_EQ(q.value(mean(2, 3), 0), 5.0);
  EXPECT_DOUBLE_EQ(q.row(featureId(0, 0))[0], 3.6);
  EXPECT_DOUBLE_EQ(q.value(mean(0, 1), 0), 3.6);
}

TEST(AdvantageLearning, LowersOnlyTheNonGreedyActionsTarget) {
  // Q(s) = (4, 10), r 0, s' terminal-free with max 20, gamma 0.5, alpha 0.5, advantage 0.5:
  // greedy action 1: delta = 0 + 10 - 10 - 0.5 (10 - 10) = 0;
  // action 0: delta = 0 + 10 - 4 - 0.5 (10 - 4) = 3, so Q(s, 0) = 4 + 1.5 = 5.5.
  for (LearnerKind kind : {LearnerKind::kQ, LearnerKind::kQLambda}) {
    LinearQ q = table(1, 2);
    const FeatureVec s = tabular(0);
    q.row(featureId(0, 0))[0] = 4.0;
    q.row(featureId(0, 0))[1] = 10.0;
    Learner learner(kind, {0.5, 0.5, 0.9, 0.01, {.advantage = 0.5}});
    const double next[2] = {20.0, 0.0};
    EXPECT_DOUBLE_EQ(learner.update(q, s, 1, 0.0, next, 0), 0.0);
    EXPECT_DOUBLE_EQ(learner.update(q, s, 0, 0.0, next, 0), 3.0);
    EXPECT_DOUBLE_EQ(q.value(s, 0), 5.5);
    EXPECT_DOUBLE_EQ(q.value(s, 1), 10.0);
  }
  // Advantage 0 is the Bellman target: delta = 10 - 4 = 6.
  LinearQ q = table(1, 2);
  q.row(featureId(0, 0))[0] = 4.0;
  q.row(featureId(0, 0))[1] = 10.0;
  const double next[2] = {20.0, 0.0};
  EXPECT_DOUBLE_EQ(qLearningUpdate(q, tabular(0), 0, 0.0, next, 0.5, 0.5), 6.0);
}

TEST(AdvantageLearning, WidensTheActionGapByOneOverOneMinusAdvantage) {
  // Terminal rewards 10 and 9 for actions 0 and 1: Bellman converges to (10, 9), advantage 0.5
  // to (10, 8): the non-greedy fixed point is Q1 = 9 - 0.5 (10 - Q1) = 8, the gap 1 becomes 2.
  LinearQ q = table(1, 2);
  const FeatureVec s = tabular(0);
  Learner learner(LearnerKind::kQ, {0.5, 0.0, 0.0, 0.01, {.advantage = 0.5}});
  for (int i = 0; i < 200; ++i) {
    learner.update(q, s, 0, 10.0, nullptr, 0);
    learner.update(q, s, 1, 9.0, nullptr, 0);
  }
  EXPECT_NEAR(q.value(s, 0), 10.0, 1e-9);
  EXPECT_NEAR(q.value(s, 1), 8.0, 1e-9);
}

TEST(StructureStep, ScalesOnlyTheStructureBlocksStep) {
  // TSTC features: exact row in block 0, structure row in block 1; alpha 0.5 over 2 features,
  // delta 10 (terminal r 10): block 0 gets 0.25 * 10 = 2.5, block 1 with step 0.2 gets 0.5.
  for (LearnerKind kind : {LearnerKind::kQ, LearnerKind::kQLambda}) {
    LinearQ q(2);
    q.addRow(0);
    q.addRow(1);
    FeatureVec s;
    s.push(featureId(0, 0));
    s.push(featureId(1, 0));
    Learner learner(kind, {0.5, 0.9, 0.9, 0.01, {.structureStep = 0.2}});
    EXPECT_DOUBLE_EQ(learner.update(q, s, 1, 10.0, nullptr, 0), 10.0);
    EXPECT_DOUBLE_EQ(q.row(featureId(0, 0))[1], 2.5);
    EXPECT_DOUBLE_EQ(q.row(featureId(1, 0))[1], 0.5);
    EXPECT_DOUBLE_EQ(q.row(featureId(1, 0))[0], 0.0);
  }
}

TEST(TraceList, DecayDropsBelowCutoff) {
  TraceList t;
  t.replace(tabular(7), 2);
  // 0.72^14 = 0.01006 stays above 0.01, 0.72^15 = 0.0072 is dropped.
  for (int k = 0; k < 14; ++k) t.decay(0.72, 0.01);
  ASSERT_EQ(t.entries().size(), 1u);
  EXPECT_NEAR(t.trace(featureId(0, 7), 2), std::pow(0.72, 14), 1e-15);
  t.decay(0.72, 0.01);
  EXPECT_TRUE(t.entries().empty());
  EXPECT_DOUBLE_EQ(t.trace(featureId(0, 7), 2), 0.0);
}

TEST(TraceList, ReplacingNeverAccumulatesAndRemovalKeepsOthers) {
  TraceList t;
  t.replace(tabular(0), 0);
  t.decay(0.5, 0.01);
  t.replace(tabular(0), 0);  // accumulating would give 1.5
  EXPECT_DOUBLE_EQ(t.trace(featureId(0, 0), 0), 1.0);
  t.replace(tabular(1), 1);
  t.replace(tabular(2), 0);
  t.decay(0.5, 0.01);
  t.decay(0.5, 0.01);
  EXPECT_EQ(t.entries().size(), 3u);
  t.replace(tabular(1), 1);  // only row 1 refreshed
  t.decay(0.5, 0.2);         // rows 0 and 2 at 0.125 go, row 1 at 0.5 stays
  ASSERT_EQ(t.entries().size(), 1u);
  EXPECT_DOUBLE_EQ(t.trace(featureId(0, 1), 1), 0.5);
  t.clear();
  EXPECT_DOUBLE_EQ(t.trace(featureId(0, 1), 1), 0.0);
  t.replace(tabular(1), 0);
  EXPECT_EQ(t.entries().size(), 1u);
}

}  // namespace
}  // namespace rl
