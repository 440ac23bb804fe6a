// Experiment statistics (app/lab/stats.h) against hand-computed values: the interquartile mean
// for small N (fractional weights at the cuts), censored and missing values, the probability of
// improvement with ties and censoring, percentiles, and the stratified bootstrap.
#include "app/lab/stats.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "base/random.h"

namespace lab::stats {
namespace {

Stratum numbers(const std::vector<double>& xs) {
  Stratum s;
  for (double x : xs) s.push_back(Value::number(x));
  return s;
}

TEST(Iqm, MultipleOfFourIsTheMeanOfTheMiddleHalf) {
  // Sorted 1 2 3 4: the middle half is 2, 3 (scipy's trim_mean(x, 0.25) agrees here).
  EXPECT_DOUBLE_EQ(interquartileMean({4, 1, 3, 2}), 2.5);
  // N = 8: the middle four of 0 1 2 3 4 5 6 100.
  EXPECT_DOUBLE_EQ(interquartileMean({100, 0, 1, 2, 3, 4, 5, 6}), 3.5);
}

TEST(Iqm, CutValuesAreWeightedByTheirPartInsideTheMiddleHalf) {
  // N = 5: the middle half [1.25, 3.75) takes 3/4 of the 2nd and 4th values:
  // (0.75 * 1 + 2 + 0.75 * 10) / 2.5 = 4.1 (trim_mean would drop them whole: 13 / 3).
  EXPECT_DOUBLE_EQ(interquartileMean({0, 1, 2, 10, 20}), 4.1);
  // N = 7: [1.75, 5.25): (0.25 * 1 + 2 + 3 + 4 + 0.25 * 8) / 3.5 = 45 / 14.
  EXPECT_DOUBLE_EQ(interquartileMean({100, 8, 4, 3, 2, 1, 0}), 45.0 / 14.0);
  // N = 10: [2.5, 7.5): (0.5 * 1 + 2 + 3 + 4 + 5 + 0.5 * 9) / 5 = 3.8 (trim_mean: 4).
  EXPECT_DOUBLE_EQ(interquartileMean({0, 0, 1, 2, 3, 4, 5, 9, 50, 100}), 3.8);
  // N = 1, 2, 3: the one value; the mean; (0.25 * 1 + 2 + 0.25 * 9) / 1.5.
  EXPECT_DOUBLE_EQ(interquartileMean({7}), 7.0);
  EXPECT_DOUBLE_EQ(interquartileMean({1, 3}), 2.0);
  EXPECT_DOUBLE_EQ(interquartileMean({9, 1, 2}), 3.0);
  EXPECT_TRUE(std::isnan(interquartileMean({})));
}

TEST(Iqm, TiesAndPooledStrata) {
  EXPECT_DOUBLE_EQ(interquartileMean({2, 2, 2, 2, 5}), 2.0);
  // Strata are pooled: IQM of 0 0 0 10 10 10 = (0.5 * 0 + 0 + 10 + 0.5 * 10) / 3 = 5.
  IqmValue v = iqm({numbers({0, 0, 0}), numbers({10, 10, 10})});
  EXPECT_DOUBLE_EQ(v.value, 5.0);
  EXPECT_EQ(v.n, 6);
  EXPECT_EQ(v.bound, Bound::kExact);
}

TEST(Iqm, CensoredValueInTheMiddleHalfMakesALowerBound) {
  Stratum s = {Value::number(1000), Value::number(2000), Value::censored(5000),
               Value::censored(5000)};
  IqmValue v = iqm({s});
  EXPECT_DOUBLE_EQ(v.value, 3500.0);  // (2000 + 5000) / 2, the budget counted
  EXPECT_EQ(v.bound, Bound::kLower);
}

TEST(Iqm, CensoredValueOutsideTheMiddleHalfKeepsItExact) {
  Stratum s = {Value::number(1000), Value::number(2000), Value::number(3000),
               Value::censored(5000)};
  IqmValue v = iqm({s});
  EXPECT_DOUBLE_EQ(v.value, 2500.0);
  EXPECT_EQ(v.bound, Bound::kExact);
  // A value reached exactly at the budget sorts before a censored one.
  s = {Value::number(5000), Value::censored(5000), Value::number(100), Value::number(200)};
  v = iqm({s});
  EXPECT_DOUBLE_EQ(v.value, 2600.0);
  EXPECT_EQ(v.bound, Bound::kExact);
}

TEST(Iqm, AllCensoredIsTheBudgetAsALowerBound) {
  IqmValue v = iqm({{Value::censored(800), Value::censored(800), Value::censored(800)}});
  EXPECT_DOUBLE_EQ(v.value, 800.0);
  EXPECT_EQ(v.bound, Bound::kLower);
  EXPECT_EQ(v.n, 3);
}

TEST(Iqm, MissingValuesAreLeftOutAndCounted) {
  Sample s = {
      {Value::number(1), Value::missing(), Value::number(3), Value::number(5), Value::number(7)}};
  IqmValue v = iqm(s);
  EXPECT_DOUBLE_EQ(v.value, 4.0);  // IQM of 1 3 5 7
  EXPECT_EQ(v.n, 4);
  Counts c = countValues(s);
  EXPECT_EQ(c.used, 4);
  EXPECT_EQ(c.missing, 1);
  EXPECT_EQ(c.censored, 0);
  v = iqm({{Value::missing(), Value::missing()}});
  EXPECT_EQ(v.n, 0);
  EXPECT_TRUE(std::isnan(v.value));
}

TEST(Improvement, SharesOfSeedPairsWithTiesCountingHalf) {
  // Pairs (1,2) (1,3) (2,2) (2,3): a better in three, one tie -> 3.5 / 4.
  PoiValue p = probabilityOfImprovement({numbers({1, 2})}, {numbers({2, 3})}, true);
  EXPECT_DOUBLE_EQ(p.value, 0.875);
  EXPECT_EQ(p.pairs, 4);
  EXPECT_EQ(p.undecided, 0);
  p = probabilityOfImprovement({numbers({1, 2})}, {numbers({2, 3})}, false);
  EXPECT_DOUBLE_EQ(p.value, 0.125);
}

TEST(Improvement, CensoredIsWorseThanReachedAndTiesWithCensored) {
  Stratum a = {Value::number(100), Value::censored(1000)};
  Stratum b = {Value::censored(1000), Value::censored(1000)};
  // (100, C) (100, C) a better; (C, C) twice a tie -> (1 + 1 + 0.5 + 0.5) / 4.
  PoiValue p = probabilityOfImprovement({a}, {b}, true);
  EXPECT_DOUBLE_EQ(p.value, 0.75);
  EXPECT_EQ(p.undecided, 0);
  // A reached value equal to the budget is still better than never reaching it.
  p = probabilityOfImprovement({{Value::number(1000)}}, {{Value::censored(1000)}}, true);
  EXPECT_DOUBLE_EQ(p.value, 1.0);
}

TEST(Improvement, CensoringBelowAReachedValueIsUndecided) {
  bool decided = true;
  EXPECT_DOUBLE_EQ(improvement(Value::censored(500), Value::number(800), true, decided), 0.5);
  EXPECT_FALSE(decided);
  EXPECT_DOUBLE_EQ(improvement(Value::censored(500), Value::censored(900), true, decided), 0.5);
  EXPECT_FALSE(decided);
  EXPECT_DOUBLE_EQ(improvement(Value::censored(500), Value::number(300), true, decided), 0.0);
  EXPECT_TRUE(decided);
  EXPECT_DOUBLE_EQ(improvement(Value::censored(500), Value::number(300), false, decided), 1.0);
  PoiValue p = probabilityOfImprovement({{Value::censored(500)}}, {numbers({800, 400})}, true);
  EXPECT_DOUBLE_EQ(p.value, 0.25);  // (0.5 undecided + 0) / 2
  EXPECT_EQ(p.undecided, 1);
}

TEST(Improvement, AveragedOverStrataNotPooled) {
  // Per map: 1 < 2 and 10 < 20, so a is better on both: 1. Pooled pairs would give 3 / 4.
  PoiValue p =
      probabilityOfImprovement({numbers({1}), numbers({10})}, {numbers({2}), numbers({20})}, true);
  EXPECT_DOUBLE_EQ(p.value, 1.0);
  // A stratum without values on one side is left out of the average.
  p = probabilityOfImprovement({numbers({1}), {Value::missing()}}, {numbers({2}), numbers({0})},
                               true);
  EXPECT_DOUBLE_EQ(p.value, 1.0);
  EXPECT_EQ(p.pairs, 1);
}

TEST(Percentile, LinearInterpolationBetweenOrderStatistics) {
  std::vector<double> v = {1, 2, 3, 4};
  EXPECT_DOUBLE_EQ(percentile(v, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(percentile(v, 1.0), 4.0);
  EXPECT_DOUBLE_EQ(percentile(v, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(percentile(v, 0.025), 1.075);  // h = 0.075
  EXPECT_DOUBLE_EQ(percentile(v, 0.975), 3.925);  // h = 2.925
  EXPECT_DOUBLE_EQ(percentile({5}, 0.3), 5.0);
}

TEST(Bootstrap, ResampleDrawsIndicesWithTheProjectsMappingPerStratum) {
  Sample s = {numbers({10, 11, 12}), {Value::missing(), Value::number(20), Value::number(21)}};
  std::mt19937_64 rng(7), ref(7);
  Sample r = resample(s, rng);
  ASSERT_EQ(r.size(), 2u);
  ASSERT_EQ(r[0].size(), 3u);
  ASSERT_EQ(r[1].size(), 2u);  // the missing value is dropped before drawing
  for (int i = 0; i < 3; ++i)
    EXPECT_EQ(r[0][static_cast<size_t>(i)].x, 10.0 + double(base::uniformIndex(ref, 3)));
  for (int i = 0; i < 2; ++i)
    EXPECT_EQ(r[1][static_cast<size_t>(i)].x, 20.0 + double(base::uniformIndex(ref, 2)));
}

TEST(Bootstrap, ResamplingIsWithinEachStratum) {
  // Each stratum is constant, so every stratified resample pools to 0 0 0 10 10 10: IQM 5.
  // Resampling the pooled values would move the IQM between 0 and 10.
  Estimate e = estimateIqm({numbers({0, 0, 0}), numbers({10, 10, 10})});
  ASSERT_TRUE(e.defined) << e.why;
  EXPECT_DOUBLE_EQ(e.value, 5.0);
  EXPECT_DOUBLE_EQ(e.lo, 5.0);
  EXPECT_DOUBLE_EQ(e.hi, 5.0);
}

TEST(Bootstrap, IntervalIsDeterministicAndBracketsThePoint) {
  Sample s = {numbers({3, 9, 1, 7, 4, 8, 2, 6, 5, 10})};
  Estimate e = estimateIqm(s);
  Estimate again = estimateIqm(s);
  ASSERT_TRUE(e.defined);
  EXPECT_DOUBLE_EQ(e.value, 5.5);
  EXPECT_LT(e.lo, e.value);
  EXPECT_GT(e.hi, e.value);
  EXPECT_GE(e.lo, 1.0);
  EXPECT_LE(e.hi, 10.0);
  EXPECT_EQ(e.lo, again.lo);
  EXPECT_EQ(e.hi, again.hi);
  BootstrapOptions other;
  other.seed = 99;
  Estimate e2 = estimateIqm(s, other);
  EXPECT_TRUE(e2.lo != e.lo || e2.hi != e.hi);
  EXPECT_EQ(e.a.used, 10);
}

TEST(Bootstrap, DifferenceAndRatioOfIqms) {
  Sample a = {numbers({10, 10, 10, 10})}, b = {numbers({4, 4, 4, 4})};
  Estimate d = estimateIqmDifference(a, b);
  EXPECT_DOUBLE_EQ(d.value, 6.0);
  EXPECT_DOUBLE_EQ(d.lo, 6.0);
  EXPECT_DOUBLE_EQ(d.hi, 6.0);
  Estimate r = estimateIqmRatio(a, b);
  EXPECT_DOUBLE_EQ(r.value, 2.5);
  EXPECT_EQ(r.bound, Bound::kExact);
  // IQM(b) = 0: no ratio.
  r = estimateIqmRatio(a, {numbers({0, 0})});
  EXPECT_FALSE(r.defined);
  EXPECT_EQ(r.why, "IQM of b is 0");
  // No value on one side.
  d = estimateIqmDifference(a, {{Value::missing()}});
  EXPECT_FALSE(d.defined);
  EXPECT_EQ(d.why, "no value for b");
}

TEST(Bootstrap, CensoringBoundsTheDifferenceInTheRightDirection) {
  Sample c = {{Value::censored(100), Value::censored(100)}};
  Sample n = {numbers({10, 20})};
  // a censored: IQM(a) is a lower bound, so a - b is one; b censored: an upper bound.
  EXPECT_EQ(estimateIqmDifference(c, n).bound, Bound::kLower);
  EXPECT_EQ(estimateIqmDifference(n, c).bound, Bound::kUpper);
  EXPECT_EQ(estimateIqmRatio(n, c).bound, Bound::kUpper);
  EXPECT_EQ(estimateIqmDifference(c, c).bound, Bound::kUnknown);
  // A censored value that only resamples bring into the middle half bounds the interval.
  Sample rare = {{Value::number(1), Value::number(2), Value::number(3), Value::censored(100)}};
  EXPECT_EQ(iqm(rare).bound, Bound::kExact);
  EXPECT_EQ(estimateIqm(rare).bound, Bound::kLower);
}

TEST(Bootstrap, ProbabilityOfImprovementInterval) {
  Estimate e = estimateImprovement({numbers({1, 2, 3})}, {numbers({4, 5, 6})}, true);
  ASSERT_TRUE(e.defined);
  EXPECT_DOUBLE_EQ(e.value, 1.0);
  EXPECT_DOUBLE_EQ(e.lo, 1.0);
  EXPECT_DOUBLE_EQ(e.hi, 1.0);
  EXPECT_EQ(e.pairs, 9);
  // Overlapping samples: the interval spans the point, inside [0, 1].
  e = estimateImprovement({numbers({1, 3, 5, 7, 9})}, {numbers({2, 4, 6, 8, 10})}, true);
  EXPECT_DOUBLE_EQ(e.value, 15.0 / 25.0);
  EXPECT_LT(e.lo, e.value);
  EXPECT_GT(e.hi, e.value);
  EXPECT_GE(e.lo, 0.0);
  EXPECT_LE(e.hi, 1.0);
  EXPECT_EQ(e.bound, Bound::kExact);
  // Same budget on both sides: censoring is exact.
  e = estimateImprovement({{Value::number(5), Value::censored(9)}},
                          {{Value::censored(9), Value::censored(9)}}, true);
  EXPECT_EQ(e.bound, Bound::kExact);
  EXPECT_DOUBLE_EQ(e.value, 0.75);
  // Undecided pairs leave the direction open.
  e = estimateImprovement({{Value::censored(5)}}, {numbers({8})}, true);
  EXPECT_EQ(e.bound, Bound::kUnknown);
  EXPECT_EQ(e.undecided, 1);
}

TEST(MeanBand, MeanAndBootstrapBandPerPoint) {
  Band b = meanBand({{0, 1, 5}, {0, 3}});
  ASSERT_EQ(b.mean.size(), 2u);  // the shortest run decides
  EXPECT_DOUBLE_EQ(b.mean[0], 0.0);
  EXPECT_DOUBLE_EQ(b.lo[0], 0.0);
  EXPECT_DOUBLE_EQ(b.hi[0], 0.0);
  EXPECT_DOUBLE_EQ(b.mean[1], 2.0);
  // Resampled means are 1, 2 or 3 (both seeds 0, mixed, both seeds 1), each end has > 2.5 %.
  EXPECT_DOUBLE_EQ(b.lo[1], 1.0);
  EXPECT_DOUBLE_EQ(b.hi[1], 3.0);
  EXPECT_EQ(b.n[1], 2);
}

TEST(MeanBand, NonFiniteValuesAreLeftOut) {
  double nan = std::nan("");
  Band b = meanBand({{0, nan}, {2, 4}});
  EXPECT_DOUBLE_EQ(b.mean[0], 1.0);
  EXPECT_DOUBLE_EQ(b.mean[1], 4.0);
  EXPECT_EQ(b.n[1], 1);
  EXPECT_DOUBLE_EQ(b.lo[1], 4.0);
  EXPECT_DOUBLE_EQ(b.hi[1], 4.0);
  b = meanBand({{nan}, {nan}});
  EXPECT_TRUE(std::isnan(b.mean[0]));
  EXPECT_TRUE(std::isnan(b.lo[0]));
  EXPECT_TRUE(meanBand({}).mean.empty());
}

}  // namespace
}  // namespace lab::stats
