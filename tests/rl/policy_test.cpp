// epsilon-greedy rates, random tie-breaking and its determinism by seed, epsilon schedules.
#include "rl/policy.h"

#include <gtest/gtest.h>

#include <array>
#include <vector>

namespace rl {
namespace {

TEST(Policy, EpsilonGreedyRate) {
  // P(greedy action) = 1 - eps + eps / n = 0.7 + 0.1 = 0.8 for eps 0.3, n 3.
  std::mt19937_64 rng(42);
  const double q[3] = {1.0, 0.0, -1.0};
  std::array<int, 3> counts{};
  const int draws = 200000;
  for (int i = 0; i < draws; ++i) ++counts[static_cast<size_t>(epsilonGreedy(q, 3, 0.3, rng))];
  EXPECT_NEAR(counts[0] / double(draws), 0.8, 0.005);
  EXPECT_NEAR(counts[1] / double(draws), 0.1, 0.005);
  EXPECT_NEAR(counts[2] / double(draws), 0.1, 0.005);
}

TEST(Policy, ZeroEpsilonIsGreedy) {
  std::mt19937_64 rng(1);
  const double q[3] = {0.0, 2.0, 1.0};
  for (int i = 0; i < 1000; ++i) EXPECT_EQ(epsilonGreedy(q, 3, 0.0, rng), 1);
}

TEST(Policy, TiesAreBrokenUniformlyAmongMaxima) {
  std::mt19937_64 rng(7);
  const double q[4] = {1.0, 3.0, 3.0, 3.0};
  std::array<int, 4> counts{};
  const int draws = 90000;
  for (int i = 0; i < draws; ++i) ++counts[static_cast<size_t>(greedyAction(q, 4, rng))];
  EXPECT_EQ(counts[0], 0);
  for (int a = 1; a < 4; ++a)
    EXPECT_NEAR(counts[static_cast<size_t>(a)] / double(draws), 1.0 / 3, 0.01);
}

TEST(Policy, TieBreakingIsDeterministicBySeed) {
  const double q[3] = {0.0, 0.0, 0.0};
  auto sequence = [&](uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::vector<int> s;
    for (int i = 0; i < 64; ++i) s.push_back(greedyAction(q, 3, rng));
    return s;
  };
  EXPECT_EQ(sequence(5), sequence(5));
  EXPECT_NE(sequence(5), sequence(6));
}

TEST(Policy, UniqueMaximumDrawsNothing) {
  std::mt19937_64 rng(3);
  std::mt19937_64 copy = rng;
  const double q[3] = {0.0, 1.0, 0.5};
  EXPECT_EQ(greedyAction(q, 3, rng), 1);
  EXPECT_EQ(rng, copy);
}

TEST(Policy, IsGreedy) {
  const double q[3] = {1.0, 2.0, 2.0};
  EXPECT_FALSE(isGreedy(q, 3, 0));
  EXPECT_TRUE(isGreedy(q, 3, 1));
  EXPECT_TRUE(isGreedy(q, 3, 2));
}

TEST(EpsilonSchedule, Kinds) {
  EpsilonSchedule constant;
  EXPECT_DOUBLE_EQ(scheduledEpsilon(constant, 0.15, 0), 0.15);
  EXPECT_DOUBLE_EQ(scheduledEpsilon(constant, 0.15, 100000), 0.15);
  EpsilonSchedule linear{EpsilonKind::kLinear, 0.05, 100, 1.0};
  EXPECT_DOUBLE_EQ(scheduledEpsilon(linear, 0.25, 0), 0.25);
  EXPECT_DOUBLE_EQ(scheduledEpsilon(linear, 0.25, 50), 0.15);
  EXPECT_DOUBLE_EQ(scheduledEpsilon(linear, 0.25, 100), 0.05);
  EXPECT_DOUBLE_EQ(scheduledEpsilon(linear, 0.25, 1000), 0.05);
  EpsilonSchedule exponential{EpsilonKind::kExponential, 0.01, 1, 0.5};
  EXPECT_DOUBLE_EQ(scheduledEpsilon(exponential, 0.2, 1), 0.1);
  EXPECT_DOUBLE_EQ(scheduledEpsilon(exponential, 0.2, 2), 0.05);
  EXPECT_DOUBLE_EQ(scheduledEpsilon(exponential, 0.2, 10), 0.01);
}

TEST(EpsilonSchedule, KindsHaveOneNameEach) {
  EXPECT_EQ(namesOf(epsilonKindNames()), (std::vector<std::string>{"constant", "linear", "exponential"}));
  EpsilonKind k = EpsilonKind::kConstant;
  EXPECT_TRUE(parseNamed(epsilonKindNames(), "exponential", k));
  EXPECT_EQ(k, EpsilonKind::kExponential);
  EXPECT_FALSE(parseNamed(epsilonKindNames(), "cosine", k));
  EXPECT_STREQ(nameOf(epsilonKindNames(), EpsilonKind::kLinear), "linear");
}

TEST(EpsilonSchedule, ValidationNamesTheField) {
  EXPECT_EQ(validateSchedule({}), "");
  EXPECT_EQ(validateSchedule({EpsilonKind::kLinear, 0.01, 0, 1.0}),
            "epsilon_schedule.episodes: must be at least 1");
  EXPECT_EQ(validateSchedule({EpsilonKind::kExponential, 0.01, 1, 1.5}),
            "epsilon_schedule.rate: must lie in (0, 1]");
  EXPECT_EQ(validateSchedule({EpsilonKind::kConstant, -0.1, 1, 1.0}),
            "epsilon_schedule.floor: must lie in [0, 1]");
}

}  // namespace
}  // namespace rl
