#include "rl/tile_coding.h"

#include <cassert>
#include <cmath>
#include <numeric>

namespace rl {
namespace {

// splitmix64 finaliser: mixes one coordinate into the running hash.
uint64_t mix(uint64_t h, uint64_t v) {
  uint64_t z = h ^ (v + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2));
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// Displacement of dimension i: the (i+1)-th odd number coprime with numTilings (1, 3, 5, ...
// as in tiles3, skipping e.g. 5 for 10 tilings, which would give only 2 distinct offsets).
int64_t displacement(int i, int tilings) {
  int found = -1;
  for (int64_t odd = 1;; odd += 2)
    if (std::gcd(odd, static_cast<int64_t>(tilings)) == 1 && ++found == i) return odd;
}

}  // namespace

int tileIndices(const TileConfig& config, const double* x, int n, uint32_t* out) {
  const int tilings = config.numTilings;
  assert(tilings >= 1 && n >= 0 && n <= kMaxContinuous);
  // Each input in units of 1/numTilings of a tile: q = floor(x / width * tilings); wrapped
  // inputs are first reduced to [0, period).
  std::array<int64_t, kMaxContinuous> q{};
  std::array<int64_t, kMaxContinuous> wrapTiles{};
  std::array<int64_t, kMaxContinuous> step{};
  for (int i = 0; i < n; ++i) {
    const auto d = static_cast<size_t>(i);
    step[d] = displacement(i, tilings);
    double v = x[i];
    const double period = config.periods[d];
    if (period > 0.0) {
      v = std::fmod(v, period);
      if (v < 0.0) v += period;
      wrapTiles[d] = std::llround(period / config.widths[d]);
    }
    q[d] = static_cast<int64_t>(std::floor(v / config.widths[d] * tilings));
  }
  const uint64_t mask = (uint64_t{1} << config.log2Size) - 1;
  for (int t = 0; t < tilings; ++t) {
    uint64_t h = mix(0x51ED27A3C0FFEE11ull, static_cast<uint64_t>(t));
    for (int i = 0; i < n; ++i) {
      const auto d = static_cast<size_t>(i);
      // Offset of tiling t in dimension i: t * displacement(i) sub-tiles (asymmetric).
      const int64_t offset = (t * step[d]) % tilings;
      int64_t coord = q[d] + offset;
      coord = (coord >= 0 ? coord : coord - tilings + 1) / tilings;  // floor division
      if (wrapTiles[d] > 0) coord = ((coord % wrapTiles[d]) + wrapTiles[d]) % wrapTiles[d];
      h = mix(h, static_cast<uint64_t>(coord));
    }
    out[t] = static_cast<uint32_t>(h & mask);
  }
  return tilings;
}

}  // namespace rl
