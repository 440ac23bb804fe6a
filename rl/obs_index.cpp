#include "rl/obs_index.h"

#include <cassert>

namespace rl {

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

int32_t ObsIndex::find(const Observation& o) const {
  if (slots_.empty()) return -1;
  const uint64_t key = o.key();
  const size_t mask = slots_.size() - 1;
  // Linear probing; a hash match is confirmed on the stored vector (keys may collide).
  for (size_t s = key & mask;; s = (s + 1) & mask) {
    const Slot& slot = slots_[s];
    if (slot.id < 0) return -1;
    if (slot.key == key && sameDiscrete(obs_[static_cast<size_t>(slot.id)], o)) return slot.id;
  }
}

int32_t ObsIndex::insert(const Observation& o, bool* isNew) {
  if (isNew) *isNew = false;
  if (2 * (obs_.size() + 1) > slots_.size()) grow();
  const uint64_t key = o.key();
  const size_t mask = slots_.size() - 1;
  size_t s = key & mask;
  for (;; s = (s + 1) & mask) {
    const Slot& slot = slots_[s];
    if (slot.id < 0) break;
    if (slot.key == key && sameDiscrete(obs_[static_cast<size_t>(slot.id)], o)) return slot.id;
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
    const uint64_t key = obs_[id].key();
    size_t s = key & mask;
    while (slots_[s].id >= 0) s = (s + 1) & mask;
    slots_[s] = Slot{key, static_cast<int32_t>(id)};
  }
}

}  // namespace rl
