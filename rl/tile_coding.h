// Hashed tile coding of continuous inputs (Sutton & Barto 1998 sec. 8.3.2; Sutton's tiles3):
// numTilings grids offset asymmetrically, each tile hashed into a fixed-size table.
#pragma once

#include <array>
#include <cstdint>
#include <numbers>

#include "rl/observation.h"

namespace rl {

/// Range of TileConfig::log2Size: at least 256 rows, at most 2^24 rows per action.
inline constexpr int kMinLog2Size = 8;
/// Upper end of the range of TileConfig::log2Size.
inline constexpr int kMaxLog2Size = 24;

/// Tile coding of Observation::c (the metric (x, y, theta) baseline, docs/method.md).
struct TileConfig {
  int numTilings = 10;  ///< tilings (1..kMaxActiveFeatures)
  /// Tile width per continuous dimension, in that dimension's units (metres, radians).
  std::array<double, kMaxContinuous> widths{0.5, 0.5, std::numbers::pi / 6.0, 1.0};
  /// Wrap-around period per dimension (0 = none); theta wraps at 2 pi. Must be a multiple of
  /// the width so that tiles close up.
  std::array<double, kMaxContinuous> periods{0.0, 0.0, 2.0 * std::numbers::pi, 0.0};
  int log2Size = 20;  ///< hashed table size 2^log2Size rows (weights per action)
};

/// Writes the numTilings hashed tile indices (each in [0, 2^log2Size)) of the point x[0..n)
/// into out, one per tiling, and returns numTilings. Same input, same tiles; tiling t is offset
/// by t * d_i / numTilings of a tile width in dimension i, d_i the (i+1)-th odd number coprime
/// with numTilings (tiles3's asymmetric offsets 1, 3, 5, ..., so that each dimension sees
/// numTilings distinct offsets: 1, 3, 7 for 10 tilings).
int tileIndices(const TileConfig& config, const double* x, int n, uint32_t* out);

}  // namespace rl
