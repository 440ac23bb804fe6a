// The pins of the project's pinned runs: a scripted noisy robot run on a small office (the world
// hash, made here; WorldTest.DeterministicAndPinned), noisy sensing along a walk there (made
// here; SensorsTest.NoisySensingIsPinned) and a 1 000-episode training run on
// maps/office.json (the hashes of its eval.csv and of its episodes, made by
// tests/determinism/determinism_check.cpp). The check program checks all three without
// GoogleTest, so that the clang + libc++ build (preset libcxx) is held to the same pins as gcc +
// libstdc++ (docs/learning.md, "Determinism"; docs/reliability.md). A change of a pin means
// every run changed: update it only on purpose and say so in the commit.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "base/random.h"
#include "engine/map/map.h"
#include "engine/sim/sensors.h"
#include "engine/sim/world.h"
#include "tests/engine/sim/test_maps.h"

namespace determinism {

/// Pin of scriptedRunHash(simtest::smallOffice(), 42, 3000): the motion model and stepping.
inline constexpr uint64_t kWorldHash = 0x2ae75169d5123fc0u;
/// Pin of noisySensingHash(21): colour, landmark, segment and laser noise.
inline constexpr uint64_t kSensingHash = 0xf19454d282ad1aa6u;
/// Pin of the FNV-1a hash of the default training run's eval.csv (1 000 episodes, 5 evaluations).
inline constexpr uint64_t kEvalCsvHash = 0x9aa35888ff1df37au;
/// Pin of the FNV-1a hash of the default training run's episodes: one line "steps,return" each.
inline constexpr uint64_t kEpisodesHash = 0x5c21b750d832fa9au;
/// Pin of the FNV-1a hash of the metric baseline run's eval.csv (300 episodes, 3 evaluations).
inline constexpr uint64_t kMetricEvalCsvHash = 0x0309191f6f467758u;
/// Pin of the FNV-1a hash of the metric baseline run's episodes.
inline constexpr uint64_t kMetricEpisodesHash = 0xa1b9ba7355c83563u;

/// FNV-1a, 64 bit, over the bytes of `s`.
inline uint64_t fnv1a(const std::string& s) {
  uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char c : s) {
    h ^= c;
    h *= 0x100000001b3ull;
  }
  return h;
}

/// Adds FNV-1a, 64 bit, over `n` raw bytes at `data` to `h`.
inline void hashBytes(uint64_t& h, const void* data, size_t n) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (size_t i = 0; i < n; ++i) {
    h ^= p[i];
    h *= 0x100000001b3ull;
  }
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

/// FNV-1a hash of everything the noisy sensors report along a fixed 40-pose walk on
/// simtest::smallOffice() (colour views, landmark colours, segments, laser ranges), with σ 0.2,
/// ρ 0.05 and laser range noise 0.01 on, ground truth and laser, from a generator seeded `seed`.
inline uint64_t noisySensingHash(uint64_t seed) {
  const engine::World world(simtest::smallOffice(), engine::MotionConfig{});
  engine::SensorConfig c;
  c.sigma = 0.2;
  c.rho = 0.05;
  c.laserRangeNoise = 0.01;
  base::Rng rng(seed);
  engine::Percept p;
  uint64_t h = 0xcbf29ce484222325ull;
  for (engine::SensorSource src :
       {engine::SensorSource::kGroundTruth, engine::SensorSource::kLaser}) {
    c.source = src;
    for (int i = 0; i < 40; ++i) {
      engine::senseAt(world, {1.0 + 0.25 * i, 1.5, 0.15 * i}, c, rng, p);
      hashBytes(h, p.colors.data(), p.colors.size() * sizeof(int));
      for (const engine::LandmarkSighting& l : p.landmarks) hashBytes(h, &l.color, sizeof l.color);
      for (const engine::SeenSegment& s : p.segments) {
        const double xy[4] = {s.a.x(), s.a.y(), s.b.x(), s.b.y()};
        hashBytes(h, xy, sizeof xy);
      }
      hashBytes(h, p.laser.data(), p.laser.size() * sizeof(float));
    }
  }
  return h;
}

}  // namespace determinism
