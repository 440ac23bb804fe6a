// A linear action-value function over sparse binary features, in up to two weight blocks
// (TSTC: block 0 = theta_F over exact observations, block 1 = theta_S over structures).
#pragma once

#include <array>
#include <cassert>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "rl/features.h"

namespace rl {

/// Q(s, a) = bias + scale * sum over active features f of theta[f][a]; rows grow on demand.
class LinearQ {
 public:
  /// numActions in 1..kMaxActions; init[b] is the initial weight of new rows in block b.
  explicit LinearQ(int numActions = 1, std::array<double, 2> init = {0.0, 0.0});

  /// Number of actions (columns).
  int numActions() const { return numActions_; }
  /// Number of rows of block b.
  size_t rows(int block) const { return w_[static_cast<size_t>(block)].size() / width(); }
  /// Initial weight of new rows in block b.
  double initialWeight(int block) const { return init_[static_cast<size_t>(block)]; }
  /// Appends a row (filled with the block's initial weight) and returns its feature id.
  uint32_t addRow(int block);
  /// Resizes block b to `rows` rows; every row is set to the initial weight.
  void resetBlock(int block, size_t rows);

  /// The numActions weights of feature f.
  double* row(uint32_t f) {
    return &w_[static_cast<size_t>(featureBlock(f))][featureRow(f) * width()];
  }
  /// The numActions weights of feature f.
  const double* row(uint32_t f) const {
    return &w_[static_cast<size_t>(featureBlock(f))][featureRow(f) * width()];
  }
  /// Q(s, a) for the features of s.
  double value(const FeatureVec& s, int a) const {
    double q = 0.0;
    for (int i = 0; i < s.count; ++i) q += row(s.id[static_cast<size_t>(i)])[a];
    return s.bias + s.scale * q;
  }
  /// Q(s, .) into out[0..numActions).
  void values(const FeatureVec& s, double* out) const;
  /// All weights of block b, row-major (rows x numActions).
  const std::vector<double>& block(int b) const { return w_[static_cast<size_t>(b)]; }
  /// All weights of block b, row-major (rows x numActions).
  std::vector<double>& block(int b) { return w_[static_cast<size_t>(b)]; }

 private:
  size_t width() const { return static_cast<size_t>(numActions_); }

  int numActions_ = 1;
  std::array<double, 2> init_{};
  std::array<std::vector<double>, 2> w_;
};

}  // namespace rl
