// Observations: small fixed-size integer feature vectors with named dimensions (book ch. 4),
// optionally with a few continuous values (the metric baseline).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace rl {

inline constexpr int kMaxDims = 32;
inline constexpr int kMaxContinuous = 4;
/// The empty symbol ⊥ (SITSA): a task-space feature that was abstracted away.
inline constexpr int16_t kBottom = -1;

/// One observation ω. Only the first n discrete (and nc continuous) entries are meaningful.
struct Observation {
  std::array<int16_t, kMaxDims> v{};
  int n = 0;
  std::array<double, kMaxContinuous> c{};
  int nc = 0;

  /// 64-bit hash of the discrete part (used as table key); equal observations hash equal.
  uint64_t key() const {
    uint64_t h = 0x9E3779B97F4A7C15ull ^ static_cast<uint64_t>(n);
    for (int i = 0; i < n; ++i) {
      h ^= static_cast<uint64_t>(static_cast<uint16_t>(v[i])) + 0x9E3779B97F4A7C15ull + (h << 6) +
           (h >> 2);
    }
    h ^= h >> 33;
    h *= 0xff51afd7ed558ccdull;
    h ^= h >> 33;
    return h;
  }
  bool operator==(const Observation& o) const {
    if (n != o.n || nc != o.nc) return false;
    for (int i = 0; i < n; ++i)
      if (v[i] != o.v[i]) return false;
    for (int i = 0; i < nc; ++i)
      if (c[i] != o.c[i]) return false;
    return true;
  }
};

/// Names and ranges of an observation's dimensions, and which are task / structure space.
struct Schema {
  std::vector<std::string> names;  ///< one per discrete dimension
  std::vector<int> maxValues;      ///< p^max: values lie in 0..maxValues[i]
  std::vector<int> taskDims;       ///< tsd: index set of task-space dimensions
  std::vector<int> structureDims;  ///< ssd: index set of structure-space dimensions
  std::vector<std::string> continuousNames;  ///< for the metric baseline
};

}  // namespace rl
