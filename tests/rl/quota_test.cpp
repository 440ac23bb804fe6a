// q_pi*: share of samples agreeing with their abstraction class's majority reference action.
#include "rl/quota.h"

#include <gtest/gtest.h>
#include "tests/rl/rl_test_util.h"

namespace rl {
namespace {

using test::obs;

TEST(Quota, HandComputed) {
  // Class (0): actions 0, 0, 1 -> 2 agree; class (1): 1, 1 -> 2; class (2): 2 -> 1. 5 / 6.
  const std::vector<QuotaSample> s = {{obs({0}), 0}, {obs({1}), 1}, {obs({0}), 0},
                                      {obs({2}), 2}, {obs({0}), 1}, {obs({1}), 1}};
  const QuotaResult r = piStarQuota(s);
  EXPECT_DOUBLE_EQ(r.quota, 5.0 / 6.0);
  EXPECT_EQ(r.samples, 6u);
  EXPECT_EQ(r.classes, 3u);
  EXPECT_EQ(r.consistent, 2u);
}

TEST(Quota, TiesCountOneMajority) {
  const QuotaResult r = piStarQuota({{obs({3, 3}), 0}, {obs({3, 3}), 1}});
  EXPECT_DOUBLE_EQ(r.quota, 0.5);
  EXPECT_EQ(r.consistent, 0u);
}

TEST(Quota, IdentityAbstractionPreservesAPolicy) {
  std::vector<QuotaSample> s;
  for (int i = 0; i < 20; ++i) s.push_back({obs({i}), i % 3});
  for (int i = 0; i < 20; ++i) s.push_back({obs({i}), i % 3});
  EXPECT_DOUBLE_EQ(piStarQuota(s).quota, 1.0);
  EXPECT_DOUBLE_EQ(piStarQuota({}).quota, 0.0);
}

}  // namespace
}  // namespace rl
