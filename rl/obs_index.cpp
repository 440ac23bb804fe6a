#include "rl/obs_index.h"

#include <cassert>

namespace rl {

namespace {

// Values per packed key: 6 bits of n and 5 bits per value fill 126 of the 127 bits below the
// packed flag.
constexpr int kPackedDims = 24;
constexpr int kPackedBits = 5;
constexpr int kPackedLow = -1;  // kBottom

// SplitMix64 finaliser.
uint64_t mix64(uint64_t x) {
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

}  // namespace

bool sameDiscrete(const Observation& a, const Observation& b) {
  if (a.n != b.n) return false;
  for (int i = 0; i < a.n; ++i)
    if (a.v[static_cast<size_t>(i)] != b.v[static_cast<size_t>(i)]) return false;
  return true;
}

Observation projectDims(const Observation& o, const std::vector<int>& dims) {
  assert(dims.size() <= static_cast<size_t>(kMaxDims));
  Observation p;
  p.n = static_cast<int>(dims.size());
  for (size_t i = 0; i < dims.size(); ++i) p.v[i] = o.v[static_cast<size_t>(dims[i])];
  return p;
}

ObsIndex::Key ObsIndex::keyOf(const Observation& o) {
  Key k;
  if (o.n <= kPackedDims) {
    // 128 bits as one bit string: n in bits 0..5, value i in bits 6 + 5i .. 10 + 5i, built from
    // the last value down by 5-bit shifts of the pair (hi, lo). A value outside the packed range
    // sets a bit above the low five of its offset, which `spill` collects.
    uint64_t lo = 0, hi = 0;
    uint32_t spill = 0;
    for (int i = o.n - 1; i >= 0; --i) {
      const auto u = static_cast<uint32_t>(o.v[static_cast<size_t>(i)] - kPackedLow);
      spill |= u;
      hi = (hi << kPackedBits) | (lo >> (64 - kPackedBits));
      lo = (lo << kPackedBits) | u;
    }
    if ((spill >> kPackedBits) == 0) {
      k.hi = (hi << 6) | (lo >> 58) | (uint64_t{1} << 63);
      k.lo = (lo << 6) | static_cast<uint64_t>(o.n);
      return k;
    }
  }
  k.lo = o.key();
  return k;
}

size_t ObsIndex::home(const Key& k, size_t mask) {
  return static_cast<size_t>(mix64(k.lo ^ mix64(k.hi))) & mask;
}

int32_t ObsIndex::find(const Observation& o) const {
  if (slots_.empty()) return -1;
  const Key key = keyOf(o);
  const size_t mask = slots_.size() - 1;
  // Linear probing; a hashed key is confirmed on the stored vector (hashes may collide).
  for (size_t s = home(key, mask);; s = (s + 1) & mask) {
    const Slot& slot = slots_[s];
    if (slot.id < 0) return -1;
    if (slot.key == key && (key.packed() || sameDiscrete(obs_[static_cast<size_t>(slot.id)], o)))
      return slot.id;
  }
}

int32_t ObsIndex::insert(const Observation& o, bool* isNew) {
  if (isNew) *isNew = false;
  if (2 * (obs_.size() + 1) > slots_.size()) grow();
  const Key key = keyOf(o);
  const size_t mask = slots_.size() - 1;
  size_t s = home(key, mask);
  for (;; s = (s + 1) & mask) {
    const Slot& slot = slots_[s];
    if (slot.id < 0) break;
    if (slot.key == key && (key.packed() || sameDiscrete(obs_[static_cast<size_t>(slot.id)], o)))
      return slot.id;
  }
  // New observation: store its discrete part only.
  Observation stored;
  stored.n = o.n;
  for (int i = 0; i < o.n; ++i) stored.v[static_cast<size_t>(i)] = o.v[static_cast<size_t>(i)];
  const auto id = static_cast<int32_t>(obs_.size());
  obs_.push_back(stored);
  slots_[s] = Slot{key, id};
  if (isNew) *isNew = true;
  return id;
}

void ObsIndex::clear() {
  obs_.clear();
  for (Slot& s : slots_) s = Slot{};
}

void ObsIndex::grow() {
  const size_t capacity = slots_.empty() ? 64 : 2 * slots_.size();
  slots_.assign(capacity, Slot{});
  const size_t mask = capacity - 1;
  for (size_t id = 0; id < obs_.size(); ++id) {
    const Key key = keyOf(obs_[id]);
    size_t s = home(key, mask);
    while (slots_[s].id >= 0) s = (s + 1) & mask;
    slots_[s] = Slot{key, static_cast<int32_t>(id)};
  }
}

}  // namespace rl
