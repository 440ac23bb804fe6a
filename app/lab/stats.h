// Statistics of experiment reports (docs/experiments.md, Statistics): the interquartile mean,
// stratified percentile bootstrap intervals, IQM differences and ratios, the probability of
// improvement and mean curves with bands, after Agarwal et al., "Deep RL at the edge of the
// statistical precipice" (NeurIPS 2021). Values may be censored above a budget or missing.
// Pure computation: no I/O, one explicitly seeded generator per call.
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace lab::stats {

/// One measured value of one seed: a number, censored above a budget, or missing (undefined).
struct Value {
  enum class Kind { kNumber, kCensored, kMissing };
  Kind kind = Kind::kMissing;
  double x = 0.0;  ///< the number, or the budget B of a censored value (true value > B)

  /// A measured number.
  static Value number(double x) { return {Kind::kNumber, x}; }
  /// An event that did not happen within `budget` (the true value is above it).
  static Value censored(double budget) { return {Kind::kCensored, budget}; }
  /// An undefined value (e.g. no path ratio without a successful episode).
  static Value missing() { return {Kind::kMissing, 0.0}; }
  /// True unless missing.
  bool used() const { return kind != Kind::kMissing; }
  /// True if censored.
  bool censored() const { return kind == Kind::kCensored; }
};

/// The values of one condition over its seeds.
using Stratum = std::vector<Value>;
/// The values a selector names: one stratum per condition it spans.
using Sample = std::vector<Stratum>;

/// How a statistic computed with censored values (counted as their budget) relates to the
/// value it would have with the true values.
enum class Bound {
  kExact,   ///< no censored value changed it
  kLower,   ///< the true value is >= the one shown
  kUpper,   ///< the true value is <= the one shown
  kUnknown  ///< censoring moves it in an unknown direction
};

/// "" for exact, "≥ " for a lower bound, "≤ " for an upper bound, "~ " for unknown.
const char* boundPrefix(Bound b);

/// How many values of a sample are used, censored (and used) or missing (left out).
struct Counts {
  int used = 0;
  int censored = 0;
  int missing = 0;
};

/// Counts the values of all strata of `s`.
Counts countValues(const Sample& s);

/// Interquartile mean of plain numbers: 2 ∫ Q(u) du over u in [0.25, 0.75] of the empirical
/// quantile function, i.e. the mean of the middle 50 % with the values at the cuts weighted by
/// the part of them inside (equal to the 25 % trimmed mean when N is a multiple of 4).
/// NaN if empty.
double interquartileMean(std::vector<double> values);

/// The IQM of a sample and whether censoring bounds it.
struct IqmValue {
  double value = 0.0;  ///< NaN if no value is used
  Bound bound = Bound::kExact;
  int n = 0;  ///< values used
};

/// IQM over all strata pooled, missing values left out, a censored value counted as its budget
/// (sorted after reached values equal to it); a lower bound if a censored value has weight.
IqmValue iqm(const Sample& s);

/// P(a better than b) between two single values: 1, 0, or 0.5 for ties; `decided` is false
/// when censoring leaves the order open (a censored value against a number above its budget,
/// two censored values with different budgets), which also counts 0.5.
double improvement(const Value& a, const Value& b, bool lowerIsBetter, bool& decided);

/// The probability of improvement and how many seed pairs censoring left undecided.
struct PoiValue {
  double value = 0.0;  ///< NaN if no stratum has values on both sides
  int undecided = 0;   ///< seed pairs counted 0.5 because censoring hides their order
  int pairs = 0;       ///< seed pairs compared
};

/// P(a better than b): per stratum the share of seed pairs (i, j) with a_i better than b_j
/// (ties ½), averaged over the strata that have values on both sides. a[k] pairs with b[k].
PoiValue probabilityOfImprovement(const Sample& a, const Sample& b, bool lowerIsBetter);

/// Linear-interpolation percentile (q in [0, 1]) of sorted values: h = (n - 1) q, then
/// v[⌊h⌋] + (h - ⌊h⌋)(v[⌊h⌋ + 1] - v[⌊h⌋]) (numpy's default). NaN if empty.
double percentile(const std::vector<double>& sorted, double q);

/// Bootstrap settings (docs/experiments.md: 2 000 resamples, a fixed seed, 95 %).
struct BootstrapOptions {
  int resamples = 2000;      ///< >= 1
  uint64_t seed = 20211206;  ///< seed of the mt19937_64 of each interval
  double confidence = 0.95;  ///< interval covers [(1 - c) / 2, (1 + c) / 2] percentiles
};

/// A statistic with its percentile bootstrap interval.
struct Estimate {
  bool defined = false;  ///< false: `why` says what is missing
  std::string why;
  double value = 0.0;           ///< the statistic on the data
  double lo = 0.0, hi = 0.0;    ///< interval ends
  Bound bound = Bound::kExact;  ///< applies to value, lo and hi alike
  Counts a, b;                  ///< values of the two sides (b empty for iqm)
  int undecided = 0;            ///< probability of improvement: seed pairs censoring left open
  int pairs = 0;                ///< probability of improvement: seed pairs compared
};

/// One bootstrap resample: missing values dropped, then each stratum's used values drawn with
/// replacement, as many as it has, stratum by stratum; value index = rl::uniformIndex
/// (base/random.h), so the draw is the same with every standard library.
Sample resample(const Sample& s, std::mt19937_64& rng);

/// IQM of `a` with its stratified bootstrap interval.
Estimate estimateIqm(const Sample& a, const BootstrapOptions& options = {});
/// IQM(a) - IQM(b); each resample draws a's strata, then b's.
Estimate estimateIqmDifference(const Sample& a, const Sample& b,
                               const BootstrapOptions& options = {});
/// IQM(a) / IQM(b) (values assumed positive); undefined when IQM(b) is 0 in the data or in a
/// resample.
Estimate estimateIqmRatio(const Sample& a, const Sample& b, const BootstrapOptions& options = {});
/// P(a better than b) with the interval from resampling both sides independently; the bound
/// is kUnknown when censoring left seed pairs undecided.
Estimate estimateImprovement(const Sample& a, const Sample& b, bool lowerIsBetter,
                             const BootstrapOptions& options = {});

/// A mean curve with its band.
struct Band {
  std::vector<double> mean, lo, hi;  ///< per evaluation point (NaN where no seed has a value)
  std::vector<int> n;                ///< seeds with a finite value at each point
};

/// Mean over seeds at each evaluation point with the percentile bootstrap band of the mean
/// (seeds resampled with replacement, the same draw for every point). runs[s][i] is seed s at
/// point i; rows beyond the shortest run are dropped; non-finite values are left out.
Band meanBand(const std::vector<std::vector<double>>& runs, const BootstrapOptions& options = {});

}  // namespace lab::stats
