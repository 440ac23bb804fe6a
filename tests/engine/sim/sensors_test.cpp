#include "engine/sim/sensors.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "base/random.h"
#include "tests/determinism/pins.h"
#include "tests/engine/sim/test_maps.h"

namespace {

using engine::degToRad;
using engine::Map;
using engine::Percept;
using engine::Pose;
using engine::SeenSegment;
using engine::SensorConfig;
using engine::Vec2;
using engine::Visibility;
using engine::World;
using simtest::addWall;

World makeWorld(const Map& map) { return World(map, engine::MotionConfig{}); }

Percept senseAt(const World& world, const Pose& pose, const SensorConfig& config,
                uint64_t seed = 1) {
  std::mt19937_64 rng(seed);
  Percept p;
  engine::senseAt(world, pose, config, rng, p);
  return p;
}

// True iff some segment of `segs` equals [a, b] (either direction) within tol.
bool hasSegment(const std::vector<SeenSegment>& segs, Vec2 a, Vec2 b, double tol = 1e-9) {
  for (const SeenSegment& s : segs) {
    if (((s.a - a).norm() < tol && (s.b - b).norm() < tol) ||
        ((s.a - b).norm() < tol && (s.b - a).norm() < tol))
      return true;
  }
  return false;
}

// A 4 × 4 room around (2, 2): south 4, east 1, north 2, west 3.
Map colourRoom() {
  Map map;
  simtest::addRoom(map, 0, 0, 4, 4, 4, 1, 2, 3);
  return map;
}

TEST(SensorsTest, ColourViewsSeeTheFirstWallOnEachRay) {
  World world = makeWorld(colourRoom());
  SensorConfig c;
  // Default fan: β = -90°, -60°, …, +90°; c_1 looks right, c_4 ahead, c_7 left.
  EXPECT_EQ(senseAt(world, {2, 2, 0}, c).colors, (std::vector<int>{4, 4, 1, 1, 1, 2, 2}));
  EXPECT_EQ(senseAt(world, {2, 2, degToRad(90)}, c).colors,
            (std::vector<int>{1, 1, 2, 2, 2, 3, 3}));
  // Beyond d_max nothing is seen: 0.
  c.range = 1.5;
  EXPECT_EQ(senseAt(world, {2, 2, 0}, c).colors, (std::vector<int>(7, 0)));
  // All-round sampling: 4 views at 0°, 90°, 180°, 270°.
  c = SensorConfig{};
  c.numColorRays = 4;
  c.firstColorDeg = 0;
  c.colorAllRound = true;
  EXPECT_EQ(senseAt(world, {2, 2, 0}, c).colors, (std::vector<int>{1, 2, 3, 4}));
  EXPECT_NEAR(engine::colorRayAngle(c, 3), degToRad(-90), 1e-12);
}

TEST(SensorsTest, PlainWallsAndNearerWallsWin) {
  Map map = colourRoom();
  addWall(map, {3, 1}, {3, 3}, 0);  // plain wall in front of the east wall
  addWall(map, {2.5, 2.6}, {2.5, 3.5}, 5);
  World world = makeWorld(map);
  SensorConfig c;
  EXPECT_EQ(senseAt(world, {2, 2, 0}, c).colors, (std::vector<int>{4, 4, 0, 0, 0, 5, 2}));
}

// A near short wall A in front of a long far wall B.
Map occlusionScene() {
  Map map;
  addWall(map, {2, -0.5}, {2, 0.5}, 1);  // A
  addWall(map, {4, -2}, {4, 2}, 2);      // B
  return map;
}

TEST(SensorsTest, VisibleModeHidesWhatIsBehindAnotherWall) {
  World world = makeWorld(occlusionScene());
  SensorConfig c;
  auto p = senseAt(world, {0, 0, 0}, c);
  ASSERT_EQ(p.segments.size(), 3u);
  EXPECT_TRUE(hasSegment(p.segments, {2, -0.5}, {2, 0.5}));
  // A's shadow on B spans y in [-1, 1].
  EXPECT_TRUE(hasSegment(p.segments, {4, -2}, {4, -1}));
  EXPECT_TRUE(hasSegment(p.segments, {4, 1}, {4, 2}));
  for (const SeenSegment& s : p.segments) EXPECT_EQ(s.color, s.wall + 1);

  c.visibility = Visibility::kAll;
  p = senseAt(world, {0, 0, 0}, c);
  ASSERT_EQ(p.segments.size(), 2u);
  EXPECT_TRUE(hasSegment(p.segments, {2, -0.5}, {2, 0.5}));
  EXPECT_TRUE(hasSegment(p.segments, {4, -2}, {4, 2}));
}

TEST(SensorsTest, SegmentsAreEgocentric) {
  World world = makeWorld(occlusionScene());
  SensorConfig c;
  c.visibility = Visibility::kAll;
  // Heading north: A (east of the robot) lies on the right, y < 0.
  auto p = senseAt(world, {0, 0, degToRad(90)}, c);
  EXPECT_TRUE(hasSegment(p.segments, {-0.5, -2}, {0.5, -2}, 1e-12));
  // Moved and turned: world (2, 0.5) seen from (1, 0.5) heading 180° is 1 m behind.
  p = senseAt(world, {1, 0.5, engine::kPi}, c);
  EXPECT_TRUE(hasSegment(p.segments, {-1, 0}, {-1, 1}, 1e-12));
}

TEST(SensorsTest, BackFacesOfABoxAreHidden) {
  Map map;
  simtest::addRoom(map, 2, -0.5, 3, 0.5);
  World world = makeWorld(map);
  auto p = senseAt(world, {0, 0, 0}, SensorConfig{});
  ASSERT_EQ(p.segments.size(), 1u);
  EXPECT_EQ(p.segments[0].wall, 3);  // west face
  EXPECT_TRUE(hasSegment(p.segments, {2, 0.5}, {2, -0.5}));
  // Inside a convex room every wall is fully visible.
  World room = makeWorld(colourRoom());
  p = senseAt(room, {1, 3, 0.4}, SensorConfig{});
  EXPECT_EQ(p.segments.size(), 4u);
}

TEST(SensorsTest, SegmentsAreClippedToTheRangeDisc) {
  Map map;
  addWall(map, {1, -5}, {1, 5}, 3);
  addWall(map, {3, -1}, {3, 1}, 0);  // entirely outside 2 m
  World world = makeWorld(map);
  SensorConfig c;
  c.segmentRange = 2.0;
  for (Visibility v : {Visibility::kAll, Visibility::kVisible}) {
    c.visibility = v;
    auto p = senseAt(world, {0, 0, 0}, c);
    ASSERT_EQ(p.segments.size(), 1u);
    EXPECT_TRUE(hasSegment(p.segments, {1, -std::sqrt(3.0)}, {1, std::sqrt(3.0)}, 1e-12));
    EXPECT_EQ(p.segments[0].color, 3);
  }
  // A wall ending inside the disc keeps its endpoint exactly.
  map.walls[0].b = {1, 0.5};
  World world2 = makeWorld(map);
  auto p = senseAt(world2, {0, 0, 0}, c);
  ASSERT_EQ(p.segments.size(), 1u);
  EXPECT_EQ(p.segments[0].b, Vec2(1, 0.5));
}

// Brute force: a point P on wall w is visible iff no other wall crosses the sight line to P.
bool visibleBruteForce(const Map& map, const Vec2& eye, int w, const Vec2& p) {
  for (size_t o = 0; o < map.walls.size(); ++o) {
    if (static_cast<int>(o) == w) continue;
    Vec2 q = eye + (p - eye) * (1.0 - 1e-9);
    if (engine::segmentsIntersect(eye, q, map.walls[o].a, map.walls[o].b)) return false;
  }
  return true;
}

TEST(SensorsTest, VisiblePiecesMatchBruteForceInAnOffice) {
  Map map = simtest::smallOffice();
  World world = makeWorld(map);
  SensorConfig c;
  c.segmentRange = 4.0;
  std::mt19937_64 rng(5);
  auto ux = [&rng] { return base::uniformReal(rng, 0.3, 11.7); };
  auto uy = [&rng] { return base::uniformReal(rng, 0.3, 7.7); };
  auto ua = [&rng] { return base::uniformReal(rng, -3.1, 3.1); };
  int checked = 0, visible = 0;
  for (int trial = 0; trial < 40; ++trial) {
    Pose pose{ux(), uy(), ua()};
    if (world.poseCollides(pose)) continue;
    auto p = senseAt(world, pose, c);
    Vec2 eye(pose.x, pose.y);
    for (size_t w = 0; w < map.walls.size(); ++w) {
      for (int k = 1; k < 200; ++k) {
        Vec2 q = map.walls[w].a + (map.walls[w].b - map.walls[w].a) * (k / 200.0);
        if ((q - eye).norm() > c.segmentRange - 1e-6) continue;
        Vec2 r = engine::toRobotFrame(pose, q);
        bool inPiece = false;
        double nearEnd = 1e9;
        for (const SeenSegment& s : p.segments) {
          if (s.wall != static_cast<int>(w)) continue;
          nearEnd = std::min({nearEnd, (s.a - r).norm(), (s.b - r).norm()});
          if (engine::distancePointSegment(r, s.a, s.b) < 1e-9) inPiece = true;
        }
        bool truth = visibleBruteForce(map, eye, static_cast<int>(w), q);
        if (nearEnd < 1e-3) continue;  // on a shadow boundary
        EXPECT_EQ(inPiece, truth) << "pose " << pose.x << "," << pose.y << " wall " << w;
        ++checked;
        visible += truth;
      }
    }
  }
  EXPECT_GT(checked, 2000);
  EXPECT_GT(visible, 200);
}

// Colour views reuse the segments found within the segment range; the result must be the same
// as casting every ray in full.
TEST(SensorsTest, ColourViewsDoNotDependOnTheSegmentRange) {
  Map map = simtest::smallOffice();
  World world = makeWorld(map);
  std::mt19937_64 rng(8);
  auto ux = [&rng] { return base::uniformReal(rng, 0.3, 11.7); };
  auto uy = [&rng] { return base::uniformReal(rng, 0.3, 7.7); };
  auto ua = [&rng] { return base::uniformReal(rng, -3.1, 3.1); };
  SensorConfig full, reuse;
  full.segmentRange = 0.0;
  full.colorAllRound = reuse.colorAllRound = true;
  full.numColorRays = reuse.numColorRays = 36;
  reuse.segmentRange = 2.5;
  int poses = 0, nonzero = 0;
  while (poses < 200) {
    Pose pose{ux(), uy(), ua()};
    if (world.poseCollides(pose)) continue;
    ++poses;
    for (Visibility v : {Visibility::kVisible, Visibility::kAll}) {
      reuse.visibility = v;
      auto a = senseAt(world, pose, full), b = senseAt(world, pose, reuse);
      EXPECT_TRUE(a.segments.empty());
      ASSERT_EQ(a.colors, b.colors) << pose.x << "," << pose.y << "," << pose.theta;
      for (int c : a.colors) nonzero += c != 0;
    }
  }
  EXPECT_GT(nonzero, 1000);
}

TEST(SensorsTest, LineOfSightAgreesWithRayCasts) {
  Map map = simtest::smallOffice();
  World world = makeWorld(map);
  std::mt19937_64 rng(4);
  auto ux = [&rng] { return base::uniformReal(rng, -1, 13); };
  auto uy = [&rng] { return base::uniformReal(rng, -1, 9); };
  int blocked = 0;
  for (int i = 0; i < 3000; ++i) {
    const Vec2 a{ux(), uy()};  // braces: drawn left to right
    const Vec2 b{ux(), uy()};
    double d = (b - a).norm();
    auto hit = world.castRay(a, std::atan2(b.y() - a.y(), b.x() - a.x()), d);
    bool rayBlocked = hit.hit && hit.distance < d - 1e-6;
    if (hit.hit && std::abs(hit.distance - d) <= 1e-6) continue;  // a wall through b
    EXPECT_EQ(world.lineOfSight(a, b), !rayBlocked) << a.transpose() << " -> " << b.transpose();
    blocked += rayBlocked;
  }
  EXPECT_GT(blocked, 1000);
  EXPECT_LT(blocked, 2900);
}

TEST(SensorsTest, PointLandmarksNeedRangeAndLineOfSight) {
  Map map;
  addWall(map, {2, -0.5}, {2, 0.5});
  map.landmarks.push_back({1, {3, 0}, 1});   // behind the wall
  map.landmarks.push_back({2, {1, 1}, 2});   // visible, 45° left
  map.landmarks.push_back({3, {0, 20}, 3});  // beyond d_max
  map.landmarks.push_back({4, {0, -3}, 4});  // visible, right
  World world = makeWorld(map);
  SensorConfig c;
  auto p = senseAt(world, {0, 0, 0}, c);
  ASSERT_EQ(p.landmarks.size(), 2u);
  for (const auto& l : p.landmarks) {
    if (l.id == 2) {
      EXPECT_EQ(l.color, 2);
      EXPECT_NEAR(l.bearing, degToRad(45), 1e-12);
      EXPECT_NEAR(l.distance, std::sqrt(2.0), 1e-12);
    } else {
      EXPECT_EQ(l.id, 4);
      EXPECT_NEAR(l.bearing, degToRad(-90), 1e-12);
      EXPECT_NEAR(l.distance, 3.0, 1e-12);
    }
  }
  // Heading north: landmark 2 is now 45° to the right; from above the wall, 1 is visible.
  p = senseAt(world, {0, 0, degToRad(90)}, c);
  ASSERT_EQ(p.landmarks.size(), 2u);
  for (const auto& l : p.landmarks) {
    if (l.id == 2) {
      EXPECT_NEAR(l.bearing, degToRad(-45), 1e-12);
    }
  }
  p = senseAt(world, {2.5, 1, 0}, c);
  bool sawOne = false;
  for (const auto& l : p.landmarks) sawOne |= l.id == 1;
  EXPECT_TRUE(sawOne);
  c.range = 20.5;
  EXPECT_EQ(senseAt(world, {0, 0, 0}, c).landmarks.size(), 3u);
  // Switched off (nothing reads them): none, and the walls and colours stay as they were.
  SensorConfig off = c;
  off.pointLandmarks = false;
  auto q = senseAt(world, {0, 0, 0}, off);
  EXPECT_TRUE(q.landmarks.empty());
  auto full = senseAt(world, {0, 0, 0}, c);
  EXPECT_EQ(q.colors, full.colors);
  EXPECT_EQ(q.segments.size(), full.segments.size());
}

TEST(SensorsTest, SigmaChangesColoursAtItsRate) {
  Map map = colourRoom();
  map.landmarks.push_back({1, {1, 1}, 3});
  World world = makeWorld(map);
  SensorConfig c;
  c.sigma = 0.25;
  const std::vector<int> truth{4, 4, 1, 1, 1, 2, 2};
  std::mt19937_64 rng(11);
  Percept p;
  const int n = 5000;
  int changed = 0, total = 0, lmChanged = 0;
  std::vector<int> counts(8, 0);
  for (int i = 0; i < n; ++i) {
    engine::senseAt(world, {2, 2, 0}, c, rng, p);
    for (size_t k = 0; k < truth.size(); ++k) {
      ++total;
      if (p.colors[k] != truth[k]) {
        ++changed;
        ASSERT_GE(p.colors[k], 0);
        ASSERT_LE(p.colors[k], 7);
        if (truth[k] == 1) ++counts[static_cast<size_t>(p.colors[k])];
      }
    }
    ASSERT_EQ(p.landmarks.size(), 1u);
    if (p.landmarks[0].color != 3) {
      ++lmChanged;
      ASSERT_GE(p.landmarks[0].color, 1);  // a landmark never becomes "plain"
      ASSERT_LE(p.landmarks[0].color, 7);
    }
    EXPECT_EQ(p.landmarks[0].id, 1);
  }
  EXPECT_NEAR(static_cast<double>(changed) / total, 0.25, 0.015);
  EXPECT_NEAR(static_cast<double>(lmChanged) / n, 0.25, 0.03);
  // A changed c_i = 1 becomes each of the other 7 values (0, 2..7) about equally often.
  EXPECT_EQ(counts[1], 0);
  int sum = 0;
  for (int v : counts) sum += v;
  for (int v = 0; v < 8; ++v) {
    if (v == 1) continue;
    EXPECT_NEAR(static_cast<double>(counts[static_cast<size_t>(v)]) / sum, 1.0 / 7, 0.03);
  }
  // σ = 0 changes nothing.
  c.sigma = 0.0;
  engine::senseAt(world, {2, 2, 0}, c, rng, p);
  EXPECT_EQ(p.colors, truth);
}

TEST(SensorsTest, RhoDistortsAndSplitsSegments) {
  Map map;
  addWall(map, {1, -1}, {1, 1});
  World world = makeWorld(map);
  SensorConfig c;
  c.rho = 0.1;
  std::mt19937_64 rng(3);
  Percept p;
  const int n = 4000;
  int splits = 0;
  double moved = 0;
  for (int i = 0; i < n; ++i) {
    engine::senseAt(world, {0, 0, 0}, c, rng, p);
    ASSERT_GE(p.segments.size(), 1u);
    ASSERT_LE(p.segments.size(), 2u);
    if (p.segments.size() == 2) {
      ++splits;
      continue;
    }
    const SeenSegment& s = p.segments[0];
    // Each endpoint within ρ·length = 0.2 m of the true one.
    EXPECT_LE((s.a - Vec2(1, -1)).norm(), 0.2 + 1e-12);
    EXPECT_LE((s.b - Vec2(1, 1)).norm(), 0.2 + 1e-12);
    moved += (s.a - Vec2(1, -1)).norm();
  }
  EXPECT_NEAR(static_cast<double>(splits) / n, 0.1, 0.015);
  // Uniform in a disc of radius 0.2: mean distance 2/3 · 0.2.
  EXPECT_NEAR(moved / (n - splits), 0.2 * 2.0 / 3.0, 0.005);
}

TEST(SensorsTest, SensingIsDeterministicAndReusesBuffers) {
  World world = makeWorld(simtest::smallOffice());
  SensorConfig c;
  c.sigma = 0.1;
  c.rho = 0.05;
  for (engine::SensorSource src :
       {engine::SensorSource::kGroundTruth, engine::SensorSource::kLaser}) {
    c.source = src;
    Percept a = senseAt(world, {3, 1.5, 0.2}, c, 9), b = senseAt(world, {3, 1.5, 0.2}, c, 9);
    ASSERT_EQ(a.segments.size(), b.segments.size());
    for (size_t i = 0; i < a.segments.size(); ++i) EXPECT_EQ(a.segments[i].a, b.segments[i].a);
    EXPECT_EQ(a.colors, b.colors);

    // Steady state: the same scene again never reallocates.
    std::mt19937_64 rng(1);
    Percept p;
    c.rho = 0.0;  // random splits could need one more slot
    for (int i = 0; i < 3; ++i) engine::senseAt(world, {3, 1.5, 0.2}, c, rng, p);
    const void* segs = p.segments.data();
    const void* cols = p.colors.data();
    const void* laser = p.laser.data();
    for (int i = 0; i < 50; ++i) {
      engine::senseAt(world, {3, 1.5, 0.2}, c, rng, p);
      EXPECT_EQ(p.segments.data(), segs);
      EXPECT_EQ(p.colors.data(), cols);
      EXPECT_EQ(p.laser.data(), laser);
    }
    c.rho = 0.05;
  }
}

TEST(SensorsTest, SenseUsesTheWorldPose) {
  World world = makeWorld(colourRoom());
  world.setPose({2, 2, degToRad(90)});
  std::mt19937_64 rng(1);
  Percept p;
  engine::sense(world, SensorConfig{}, rng, p);
  EXPECT_EQ(p.colors, (std::vector<int>{1, 1, 2, 2, 2, 3, 3}));
  EXPECT_TRUE(p.laser.empty());
}

// Pinned: noisy sensing gives the same bytes on every compiler and standard library. A change
// here means the noise model or its random draws changed. Update deliberately.
// (tests/determinism/pins.h; the check program there holds the libc++ build to the same pin.)
TEST(SensorsTest, NoisySensingIsPinned) {
  const uint64_t h = determinism::noisySensingHash(21);
  EXPECT_EQ(h, determinism::noisySensingHash(21));
  EXPECT_NE(h, determinism::noisySensingHash(22));
  EXPECT_EQ(h, determinism::kSensingHash) << std::hex << h;
}

}  // namespace
