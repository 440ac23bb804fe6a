// Sparse binary features: every value function in rl/ is linear over a few active features,
// Q(s, a) = bias + scale * sum_i theta[f_i(s)][a] (Sutton & Barto 1998, sec. 8.3); scale is 1
// except for the averager CMAC (A-CMAC), whose value is the mean of its active tiles.
#pragma once

#include <array>
#include <cstdint>

namespace rl {

/// Upper bound on active features per observation (tilings of a tile coder, 2 for TSTC).
inline constexpr int kMaxActiveFeatures = 32;
/// Upper bound on the number of actions (values live in stack arrays on the hot path).
inline constexpr int kMaxActions = 16;
/// Feature ids carry their weight block in the top bit: block 0 = F (exact / tiles), 1 = S.
inline constexpr uint32_t kBlockShift = 31;
/// Mask of the row part of a feature id.
inline constexpr uint32_t kRowMask = (1u << kBlockShift) - 1u;

/// Feature id of row `row` in weight block `block` (0 or 1).
inline constexpr uint32_t featureId(int block, uint32_t row) {
  return (static_cast<uint32_t>(block) << kBlockShift) | row;
}
/// Weight block of a feature id.
inline constexpr int featureBlock(uint32_t id) { return static_cast<int>(id >> kBlockShift); }
/// Row of a feature id inside its block.
inline constexpr uint32_t featureRow(uint32_t id) { return id & kRowMask; }

/// The active features of one observation: fixed size, never allocates.
struct FeatureVec {
  std::array<uint32_t, kMaxActiveFeatures> id{};  ///< feature ids (featureId)
  int count = 0;                                  ///< number of valid entries in id
  /// Added to every Q value: initial weights of features not (yet) in the table (lookups only).
  double bias = 0.0;
  /// Factor on the sum of the weights: 1, or 1 / count for the averager CMAC (mean of tiles).
  double scale = 1.0;

  /// Appends a feature id (count must stay below kMaxActiveFeatures).
  void push(uint32_t f) { id[static_cast<size_t>(count++)] = f; }
};

}  // namespace rl
