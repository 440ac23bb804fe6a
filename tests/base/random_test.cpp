// The project's random draws (base/random.h): the mapping from generator output to numbers is
// pinned, so a run gives the same numbers with libstdc++ and libc++, and each draw has the
// distribution it promises.
#include "base/random.h"
#include "base/rng_state.h"

#include <gtest/gtest.h>

#include <climits>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace {

// The generator itself is fixed by the C++ standard ([rand.predef]: the 10 000th output of a
// default-constructed mt19937_64).
TEST(Random, GeneratorIsTheStandardOne) {
  base::Rng rng;
  rng.discard(9999);
  EXPECT_EQ(rng(), 9981545732273789042ull);
}

// The values of seed 1: the same with every compiler and standard library.
TEST(Random, DrawsOfSeedOneArePinned) {
  base::Rng a(1);
  EXPECT_EQ(base::uniform01(a), 0x1.122deafddb434p-3);
  EXPECT_EQ(base::uniform01(a), 0x1.175c928118c7cp-3);
  EXPECT_EQ(base::uniform01(a), 0x1.ce0b479deb99p-2);
  base::Rng b(1);
  std::vector<uint64_t> idx;
  for (int i = 0; i < 8; ++i) idx.push_back(base::uniformIndex(b, 10));
  EXPECT_EQ(idx, (std::vector<uint64_t>{1, 1, 4, 0, 3, 9, 4, 0}));
  base::Rng c(1);
  EXPECT_EQ(base::normal(c, 0.0, 1.0), 0x1.676a93ccea5p-2);
  EXPECT_EQ(base::normal(c, 0.0, 1.0), 0x1.16007c53e018dp+0);
  EXPECT_EQ(base::normal(c, 0.0, 1.0), 0x1.94108d1f8799fp-1);
}

TEST(Random, Uniform01IsTheTop53BitsOfOneDraw) {
  base::Rng a(7), b(7);
  for (int i = 0; i < 1000; ++i) {
    const double u = base::uniform01(a);
    const uint64_t raw = b();
    EXPECT_EQ(u, static_cast<double>(raw >> 11) / 9007199254740992.0);
    EXPECT_GE(u, 0.0);
    EXPECT_LT(u, 1.0);
  }
}

TEST(Random, UniformRealStaysInItsRangeWithTheRightMean) {
  base::Rng rng(3);
  const int n = 100000;
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    const double x = base::uniformReal(rng, -2.0, 6.0);
    ASSERT_GE(x, -2.0);
    ASSERT_LT(x, 6.0);
    sum += x;
  }
  // Mean 2, standard error 8 / sqrt(12 n) ≈ 0.0073.
  EXPECT_NEAR(sum / n, 2.0, 0.04);
}

TEST(Random, UniformIndexCoversItsRangeEvenly) {
  base::Rng rng(5);
  base::Rng one(5);
  EXPECT_EQ(base::uniformIndex(one, 1), 0u);
  std::vector<int> counts(7, 0);
  const int n = 70000;
  for (int i = 0; i < n; ++i) {
    const uint64_t k = base::uniformIndex(rng, 7);
    ASSERT_LT(k, 7u);
    ++counts[k];
  }
  // 10 000 expected each, standard deviation about 93.
  for (int c : counts) EXPECT_NEAR(c, 10000, 450);
}

// With n ≈ 2/3 · 2^64, `draw % n` would give the values below 2^64 - n ≈ n / 2 twice the weight
// of the rest: two thirds of all results would fall in the lower half of the range, not half.
TEST(Random, UniformIndexHasNoModuloBias) {
  base::Rng rng(9);
  const uint64_t n = 0xAAAAAAAAAAAAAAAAull;
  const int draws = 20000;
  int below = 0;
  for (int i = 0; i < draws; ++i) {
    const uint64_t k = base::uniformIndex(rng, n);
    ASSERT_LT(k, n);
    if (k < n / 2) ++below;
  }
  // Standard deviation of the share ≈ 0.0035.
  EXPECT_NEAR(static_cast<double>(below) / draws, 0.5, 0.02);
}

TEST(Random, UniformIntIncludesBothEnds) {
  base::Rng rng(11);
  std::vector<int> counts(5, 0);
  for (int i = 0; i < 5000; ++i) {
    const int v = base::uniformInt(rng, -2, 2);
    ASSERT_GE(v, -2);
    ASSERT_LE(v, 2);
    ++counts[static_cast<size_t>(v + 2)];
  }
  for (int c : counts) EXPECT_GT(c, 800);
  // The whole int range: no overflow of hi - lo + 1.
  bool negative = false, positive = false;
  for (int i = 0; i < 64; ++i) {
    const int v = base::uniformInt(rng, INT_MIN, INT_MAX);
    negative |= v < 0;
    positive |= v > 0;
  }
  EXPECT_TRUE(negative && positive);
  EXPECT_EQ(base::uniformInt(rng, 4, 4), 4);
}

TEST(Random, NormalHasItsMeanSpreadAndShape) {
  base::Rng rng(13);
  const int n = 100000;
  double sum = 0.0, sq = 0.0;
  int withinOneSd = 0;
  for (int i = 0; i < n; ++i) {
    const double x = base::normal(rng, 1.5, 0.5);
    ASSERT_TRUE(std::isfinite(x));
    sum += x;
    sq += (x - 1.5) * (x - 1.5);
    if (std::abs(x - 1.5) < 0.5) ++withinOneSd;
  }
  EXPECT_NEAR(sum / n, 1.5, 0.01);
  EXPECT_NEAR(std::sqrt(sq / n), 0.5, 0.01);
  EXPECT_NEAR(static_cast<double>(withinOneSd) / n, 0.6827, 0.01);
  // Standard deviation 0: the mean itself.
  EXPECT_EQ(base::normal(rng, 2.0, 0.0), 2.0);
}


// A saved state continues the same sequence (checkpoints of training runs rely on it); text
// that is not a state leaves the generator as it was.
TEST(Random, SavedStateContinuesTheSequence) {
  base::Rng a(7);
  for (int i = 0; i < 1000; ++i) a();
  const std::string state = base::saveState(a);
  std::vector<uint64_t> expected;
  for (int i = 0; i < 500; ++i) expected.push_back(a());
  base::Rng b(99);
  ASSERT_TRUE(base::restoreState(b, state));
  for (int i = 0; i < 500; ++i) ASSERT_EQ(b(), expected[static_cast<size_t>(i)]) << i;

  base::Rng c(3);
  const base::Rng before = c;
  EXPECT_FALSE(base::restoreState(c, ""));
  EXPECT_FALSE(base::restoreState(c, "1 2 3"));
  EXPECT_FALSE(base::restoreState(c, state + " 5"));
  EXPECT_FALSE(base::restoreState(c, "x" + state));
  EXPECT_TRUE(c == before);
}

}  // namespace
