// Random draws from a std::mt19937_64, mapped to numbers by our own formulas. The generator's
// output sequence is fixed by the C++ standard, but std::uniform_real_distribution,
// std::normal_distribution and std::uniform_int_distribution are not: libstdc++ and libc++ turn
// the same generator output into different numbers. Every random number of the project goes
// through these functions instead, so the same seed gives the same run with any compiler and
// standard library (docs/learning.md, "Determinism").
#pragma once

#include <cassert>
#include <cmath>
#include <cstdint>
#include <random>

namespace base {

/// The project's generator: one per run, seeded explicitly and passed by reference.
using Rng = std::mt19937_64;

/// Uniform double in [0, 1): the top 53 bits of one draw, so every value is a multiple of 2^-53.
inline double uniform01(Rng& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

/// Uniform double in [lo, hi) (hi itself only through rounding of lo + (hi - lo) u); one draw.
inline double uniformReal(Rng& rng, double lo, double hi) {
  return lo + (hi - lo) * uniform01(rng);
}

/// Uniform integer in [0, n), n >= 1, without modulo bias (Lemire 2019, "Fast random integer
/// generation in an interval": multiply by n, keep the high word, redraw the rare low words
/// below 2^64 mod n). One draw, more with probability below n / 2^64.
inline uint64_t uniformIndex(Rng& rng, uint64_t n) {
  assert(n >= 1);
  __extension__ using U128 = unsigned __int128;
  U128 m = static_cast<U128>(rng()) * n;
  auto low = static_cast<uint64_t>(m);
  if (low < n) {
    const uint64_t threshold = (0 - n) % n;  // 2^64 mod n
    while (low < threshold) {
      m = static_cast<U128>(rng()) * n;
      low = static_cast<uint64_t>(m);
    }
  }
  return static_cast<uint64_t>(m >> 64);
}

/// Uniform integer in [lo, hi], lo <= hi.
inline int uniformInt(Rng& rng, int lo, int hi) {
  assert(lo <= hi);
  const auto span = static_cast<uint64_t>(static_cast<int64_t>(hi) - lo) + 1;
  return static_cast<int>(lo + static_cast<int64_t>(uniformIndex(rng, span)));
}

/// Normal with mean `mean` and standard deviation `sd` >= 0 by the Box–Muller transform: two
/// draws per value (the second value of the pair is not kept, so a value never depends on
/// earlier calls).
inline double normal(Rng& rng, double mean, double sd) {
  const double u1 = 1.0 - uniform01(rng);  // (0, 1]: log(u1) is finite
  const double u2 = uniform01(rng);
  return mean + sd * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * 3.14159265358979323846 * u2);
}

}  // namespace base
