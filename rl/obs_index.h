// Dense ids for exact observations: an open-addressing hash map from the discrete part of an
// Observation to 0, 1, 2, ... in order of first appearance. It keeps the observation vectors
// themselves, so tables can be listed, exported and reinterpreted (APSST, SITSA).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "rl/observation.h"

namespace rl {

/// True iff a and b have the same discrete part (n and v[0..n)); the continuous part is ignored.
bool sameDiscrete(const Observation& a, const Observation& b);

/// The aspectualization of o to the index set dims: n = dims.size(), v[i] = o.v[dims[i]].
Observation projectDims(const Observation& o, const std::vector<int>& dims);

/// Exact observation -> dense id. Only the discrete part identifies an observation.
class ObsIndex {
 public:
  /// Id of o, or -1 if o was never inserted.
  int32_t find(const Observation& o) const;
  /// Id of o, inserting it (with the next dense id) if new; sets *isNew if given.
  int32_t insert(const Observation& o, bool* isNew = nullptr);
  /// Number of distinct observations inserted.
  size_t size() const { return obs_.size(); }
  /// The observation with dense id `id` (continuous part cleared).
  const Observation& at(size_t id) const { return obs_[id]; }
  /// Forgets every observation (keeps capacity).
  void clear();

 private:
  // The key of an observation: its discrete part itself, packed into 128 bits, when it fits
  // (n <= kPackedDims values in -1..30), so that equal keys mean equal observations and a
  // look-up never reads the stored vector; else its 64-bit hash, confirmed on the stored vector.
  struct Key {
    uint64_t lo = 0;
    uint64_t hi = 0;  ///< top bit set: packed
    bool operator==(const Key& k) const { return lo == k.lo && hi == k.hi; }
    bool packed() const { return (hi >> 63) != 0; }
  };
  struct Slot {
    Key key;
    int32_t id = -1;  ///< -1: empty
  };
  static Key keyOf(const Observation& o);
  static size_t home(const Key& k, size_t mask);
  void grow();

  std::vector<Observation> obs_;  // by dense id
  std::vector<Slot> slots_;       // power-of-two capacity, load factor <= 1/2, linear probing
};

}  // namespace rl
