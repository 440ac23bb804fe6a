// ObsIndex against a reference map: dense ids in order of first appearance, exact identity of
// the discrete part (packed keys for short vectors of small values, hashed keys otherwise),
// the continuous part ignored, ids kept across growth and clear.
#include "rl/obs_index.h"

#include <gtest/gtest.h>

#include <map>
#include <random>
#include <vector>

namespace rl {
namespace {

std::vector<int16_t> discrete(const Observation& o) {
  return std::vector<int16_t>(o.v.begin(), o.v.begin() + o.n);
}

Observation make(std::vector<int16_t> values) {
  Observation o;
  o.n = static_cast<int>(values.size());
  for (size_t i = 0; i < values.size(); ++i) o.v[i] = values[i];
  return o;
}

TEST(ObsIndex, EveryPositionAndValueTellsApart) {
  // For each length (packed up to 24 values, hashed beyond) and each position, observations
  // that differ only there, with values inside and outside the packed range -1..30.
  ObsIndex index;
  std::map<std::vector<int16_t>, int32_t> ref;
  const int16_t values[] = {-32768, -2, -1, 0, 1, 15, 16, 29, 30, 31, 32, 1000, 32767};
  for (int n = 0; n <= kMaxDims; ++n) {
    for (int pos = 0; pos < std::max(n, 1); ++pos) {
      for (int16_t value : values) {
        Observation o = make(std::vector<int16_t>(static_cast<size_t>(n), 3));
        if (n > 0) o.v[static_cast<size_t>(pos)] = value;
        bool isNew = false;
        const int32_t id = index.insert(o, &isNew);
        const auto [it, inserted] = ref.emplace(discrete(o), static_cast<int32_t>(ref.size()));
        EXPECT_EQ(isNew, inserted) << "n " << n << " pos " << pos << " value " << value;
        EXPECT_EQ(id, it->second) << "n " << n << " pos " << pos << " value " << value;
      }
    }
  }
  ASSERT_EQ(index.size(), ref.size());
  for (const auto& [v, id] : ref) {
    const Observation o = make(v);
    EXPECT_EQ(index.find(o), id);
    EXPECT_EQ(discrete(index.at(static_cast<size_t>(id))), v);
  }
}

TEST(ObsIndex, RandomStreamMatchesReferenceAcrossGrowthAndClear) {
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<int> len(0, kMaxDims), small(-1, 3), wide(-40, 40), coin(0, 9);
  ObsIndex index;
  for (int round = 0; round < 2; ++round) {
    std::map<std::vector<int16_t>, int32_t> ref;
    for (int k = 0; k < 20000; ++k) {
      // Short vectors of few values repeat often; some carry values outside the packed range.
      const int n = coin(rng) < 7 ? len(rng) % 14 : len(rng);
      const bool outside = coin(rng) == 0;
      Observation o;
      o.n = n;
      for (int i = 0; i < n; ++i)
        o.v[static_cast<size_t>(i)] = static_cast<int16_t>(outside ? wide(rng) : small(rng));
      o.nc = 2;
      o.c = {0.1 * k, -0.5 * k, 0.0, 0.0};  // never part of the identity
      if (coin(rng) < 3) {
        const auto it = ref.find(discrete(o));
        EXPECT_EQ(index.find(o), it == ref.end() ? -1 : it->second);
        continue;
      }
      bool isNew = false;
      const int32_t id = index.insert(o, &isNew);
      const auto [it, inserted] = ref.emplace(discrete(o), static_cast<int32_t>(ref.size()));
      ASSERT_EQ(isNew, inserted);
      ASSERT_EQ(id, it->second);
    }
    ASSERT_EQ(index.size(), ref.size());
    for (const auto& [v, id] : ref) ASSERT_EQ(index.find(make(v)), id);
    index.clear();
    EXPECT_EQ(index.size(), 0u);
    EXPECT_EQ(index.find(make({0, 1, 2})), -1);
  }
}

}  // namespace
}  // namespace rl
