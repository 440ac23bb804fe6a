// The colouring rules of the shipped offices (maps/README.md, "Landmark scheme"), shared by the
// floor generator (engine/map/generator.h) and the automatic landmarks of any map
// (engine/map/auto_landmarks.h): which colour a new coloured piece gets, and the colour pair of
// a door's jambs. Random numbers only through base/random.h, so a seed gives the same colours
// with every standard library.
#pragma once

#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

#include "base/random.h"

namespace engine {

/// Seeded draws mapped by base/random.h.
class Draw {
 public:
  /// A generator seeded with `seed`.
  explicit Draw(uint64_t seed) : rng_(seed) {}
  /// Uniform in [0, 1).
  double unit() { return base::uniform01(rng_); }
  /// Uniform integer in [lo, hi] (lo <= hi).
  int between(int lo, int hi) { return base::uniformInt(rng_, lo, hi); }
  /// True with probability p.
  bool chance(double p) { return unit() < p; }

 private:
  base::Rng rng_;
};

/// Picks landmark colours 1..colors: each new piece gets the least used colour not in `avoid`
/// (its neighbours), ties at random; if every colour is to be avoided, the least used of all.
class ColourPicker {
 public:
  /// `colors` in [1, 15]; `draw` breaks ties and must outlive the picker.
  ColourPicker(int colors, Draw& draw) : colors_(colors), draw_(draw), uses_(16, 0) {}
  /// A colour for a new piece (counted as used).
  int pick(const std::vector<int>& avoid);
  /// Takes back one use of `color` (a pick that was not kept).
  void unpick(int color) { --uses_[static_cast<size_t>(color)]; }

  /// The jambs of a door: two distinct colours (left, right), neither in `avoid` (the room's
  /// back wall), a pair not in `used` while one is left (up to 8 tries); the pair is added to
  /// `used`.
  std::pair<int, int> jambPair(const std::vector<int>& avoid,
                               std::vector<std::pair<int, int>>& used);

 private:
  int colors_;
  Draw& draw_;
  std::vector<int> uses_;  // pieces per colour
};

inline int ColourPicker::pick(const std::vector<int>& avoid) {
  std::vector<int> allowed;
  for (int c = 1; c <= colors_; ++c) {
    bool avoided = false;
    for (int a : avoid) avoided = avoided || a == c;
    if (!avoided) allowed.push_back(c);
  }
  if (allowed.empty())
    for (int c = 1; c <= colors_; ++c) allowed.push_back(c);
  int fewest = uses_[static_cast<size_t>(allowed[0])];
  for (int c : allowed) fewest = std::min(fewest, uses_[static_cast<size_t>(c)]);
  std::vector<int> least;
  for (int c : allowed)
    if (uses_[static_cast<size_t>(c)] == fewest) least.push_back(c);
  const int c = least[static_cast<size_t>(draw_.between(0, static_cast<int>(least.size()) - 1))];
  ++uses_[static_cast<size_t>(c)];
  return c;
}

inline std::pair<int, int> ColourPicker::jambPair(const std::vector<int>& avoid,
                                                  std::vector<std::pair<int, int>>& used) {
  auto seen = [&](int a, int b) {
    for (const auto& p : used)
      if (p == std::pair{a, b}) return true;
    return false;
  };
  const int a = pick(avoid);
  std::vector<int> avoidB = avoid;
  avoidB.insert(avoidB.begin(), a);
  int b = pick(avoidB);
  for (int tries = 0; tries < 8 && seen(a, b); ++tries) {
    unpick(b);
    std::vector<int> again = avoid;
    again.insert(again.begin(), {a, b});
    b = pick(again);
  }
  used.push_back({a, b});
  return {a, b};
}

}  // namespace engine
