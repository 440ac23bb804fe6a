// The pins of the project's pinned runs: a scripted noisy robot run on a small office (the world
// hash, made here; WorldTest.DeterministicAndPinned) and a 1 000-episode training run on
// maps/office.json (the hashes of its eval.csv and of its episodes, made by
// tests/determinism/determinism_check.cpp). The check program checks all three without
// GoogleTest, so that the clang + libc++ build (preset libcxx) is held to the same pins as gcc +
// libstdc++ (docs/learning.md, "Determinism"; docs/reliability.md). A change of a pin means
// every run changed: update it only on purpose and say so in the commit.
#pragma once

#include <cstdint>
#include <string>

#include "base/random.h"
#include "engine/map/map.h"
#include "engine/sim/world.h"
#include "tests/engine/sim/test_maps.h"

namespace determinism {

/// Pin of scriptedRunHash(simtest::smallOffice(), 42, 3000): the motion model and stepping.
inline constexpr uint64_t kWorldHash = 0x2ae75169d5123fc0u;
/// Pin of the FNV-1a hash of the pinned training run's eval.csv (1 000 episodes, 5 evaluations).
inline constexpr uint64_t kEvalCsvHash = 0x9aa35888ff1df37au;
/// Pin of the FNV-1a hash of the pinned training run's episodes: one line "steps,return" each.
inline constexpr uint64_t kEpisodesHash = 0x5c21b750d832fa9au;

/// FNV-1a, 64 bit, over the bytes of `s`.
inline uint64_t fnv1a(const std::string& s) {
  uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char c : s) {
    h ^= c;
    h *= 0x100000001b3ull;
  }
  return h;
}

/// World::stateHash after `steps` scripted steps with motion noise from a generator seeded with
/// `seed`, starting at (1, 1.5, 0.3); a step that collides is undone so the robot keeps moving.
inline uint64_t scriptedRunHash(const engine::Map& map, uint64_t seed, int steps) {
  engine::World world(map, engine::MotionConfig{});
  base::Rng rng(seed);
  world.setPose({1.0, 1.5, 0.3});
  for (int i = 0; i < steps; ++i) {
    auto r = world.step(static_cast<int>((i * 7 + i / 5) % engine::kNumActions), rng);
    if (r.collision) world.setPose(r.before);
  }
  return world.stateHash();
}

}  // namespace determinism
