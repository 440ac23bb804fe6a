// Exact comparison of maps for the tests (every double bit for bit).
#pragma once

#include <gtest/gtest.h>

#include "engine/map/map.h"

namespace engine::test {

inline ::testing::AssertionResult sameRegions(const std::vector<Region>& a,
                                              const std::vector<Region>& b, const char* what) {
  if (a.size() != b.size()) return ::testing::AssertionFailure() << what << " count differs";
  for (size_t i = 0; i < a.size(); ++i) {
    if (a[i].kind != b[i].kind || a[i].polygon != b[i].polygon ||
        (a[i].kind == Region::Kind::kDisc &&
         (a[i].center != b[i].center || a[i].radius != b[i].radius)))
      return ::testing::AssertionFailure() << what << "[" << i << "] differs";
  }
  return ::testing::AssertionSuccess();
}

/// Success iff both maps hold exactly the same content.
inline ::testing::AssertionResult sameMap(const Map& a, const Map& b) {
  if (a.name != b.name) return ::testing::AssertionFailure() << "name differs";
  if (a.palette != b.palette) return ::testing::AssertionFailure() << "palette differs";
  if (a.walls.size() != b.walls.size()) return ::testing::AssertionFailure() << "wall count";
  for (size_t i = 0; i < a.walls.size(); ++i) {
    if (a.walls[i].a != b.walls[i].a || a.walls[i].b != b.walls[i].b ||
        a.walls[i].color != b.walls[i].color)
      return ::testing::AssertionFailure() << "walls[" << i << "] differs";
  }
  if (a.landmarks.size() != b.landmarks.size())
    return ::testing::AssertionFailure() << "landmark count";
  for (size_t i = 0; i < a.landmarks.size(); ++i) {
    if (a.landmarks[i].id != b.landmarks[i].id || a.landmarks[i].pos != b.landmarks[i].pos ||
        a.landmarks[i].color != b.landmarks[i].color)
      return ::testing::AssertionFailure() << "landmarks[" << i << "] differs";
  }
  auto r = sameRegions(a.starts, b.starts, "starts");
  if (!r) return r;
  r = sameRegions(a.goals, b.goals, "goals");
  if (!r) return r;
  if (a.robot.radius != b.robot.radius) return ::testing::AssertionFailure() << "robot radius";
  return ::testing::AssertionSuccess();
}

}  // namespace engine::test
