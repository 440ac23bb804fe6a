#include "engine/sim/world.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "tests/determinism/pins.h"
#include "tests/engine/sim/test_maps.h"

namespace {

using engine::degToRad;
using engine::Map;
using engine::MotionConfig;
using engine::Pose;
using engine::Vec2;
using engine::World;
using simtest::addWall;

using simtest::noiseless;

TEST(WorldTest, ForwardAndTurnsAreExactWithoutNoise) {
  World world(simtest::emptyRoom(), noiseless());
  std::mt19937_64 rng(1);
  world.setPose({5, 5, 0});
  auto r = world.step(engine::kActionForward, rng);
  EXPECT_FALSE(r.collision);
  EXPECT_DOUBLE_EQ(r.after.x, 5.25);
  EXPECT_DOUBLE_EQ(r.after.y, 5.0);
  EXPECT_DOUBLE_EQ(r.after.theta, 0.0);
  EXPECT_DOUBLE_EQ(r.before.x, 5.0);

  // Left: turn +30°, then 0.1 m along the new heading.
  r = world.step(engine::kActionLeft, rng);
  EXPECT_NEAR(r.after.theta, degToRad(30), 1e-15);
  EXPECT_NEAR(r.after.x, 5.25 + 0.1 * std::cos(degToRad(30)), 1e-12);
  EXPECT_NEAR(r.after.y, 5.0 + 0.1 * std::sin(degToRad(30)), 1e-12);

  // Right twice: -30° net.
  world.step(engine::kActionRight, rng);
  r = world.step(engine::kActionRight, rng);
  EXPECT_NEAR(r.after.theta, degToRad(-30), 1e-12);
  EXPECT_NEAR(world.pose().x, r.after.x, 0.0);
}

TEST(WorldTest, ConfiguredDistancesAreUsed) {
  MotionConfig m = noiseless();
  m.forward = 0.4;
  m.turnDeg = 45;
  m.turnForward = 0.0;
  World world(simtest::emptyRoom(), m);
  std::mt19937_64 rng(1);
  world.setPose({2, 2, degToRad(90)});
  auto r = world.step(engine::kActionForward, rng);
  EXPECT_NEAR(r.after.x, 2.0, 1e-12);
  EXPECT_NEAR(r.after.y, 2.4, 1e-12);
  r = world.step(engine::kActionRight, rng);
  EXPECT_NEAR(r.after.theta, degToRad(45), 1e-12);
  EXPECT_NEAR(r.after.y, 2.4, 1e-12);
}

TEST(WorldTest, HeadingWrapsToPlusMinusPi) {
  World world(simtest::emptyRoom(), noiseless());
  std::mt19937_64 rng(1);
  world.setPose({5, 5, degToRad(170)});
  auto r = world.step(engine::kActionLeft, rng);
  EXPECT_NEAR(r.after.theta, degToRad(-160), 1e-12);
  world.setPose({5, 5, 3 * engine::kPi});
  EXPECT_NEAR(world.pose().theta, engine::kPi, 1e-12);
}

TEST(WorldTest, MotionNoiseStaysWithinZetaAndIsIndependent) {
  MotionConfig m;  // ζ = 0.1
  std::mt19937_64 rng(7);
  const int n = 20000;
  double dMin = 1e9, dMax = -1e9, aMin = 1e9, aMax = -1e9;
  double sd = 0, sa = 0, sdd = 0, saa = 0, sda = 0;
  for (int i = 0; i < n; ++i) {
    double turn = 0, dist = 0;
    engine::executedMotion(m, engine::kActionLeft, rng, turn, dist);
    double u = dist / m.turnForward - 1.0, v = turn / degToRad(m.turnDeg) - 1.0;
    dMin = std::min(dMin, u);
    dMax = std::max(dMax, u);
    aMin = std::min(aMin, v);
    aMax = std::max(aMax, v);
    sd += u;
    sa += v;
    sdd += u * u;
    saa += v * v;
    sda += u * v;
  }
  EXPECT_GE(dMin, -0.1);
  EXPECT_LE(dMax, 0.1);
  EXPECT_GE(aMin, -0.1);
  EXPECT_LE(aMax, 0.1);
  // The whole interval is used (not a narrower one).
  EXPECT_LT(dMin, -0.099);
  EXPECT_GT(dMax, 0.099);
  EXPECT_LT(aMin, -0.099);
  EXPECT_GT(aMax, 0.099);
  // Uniform on [-0.1, 0.1]: variance 0.01 / 3; distance and angle uncorrelated.
  double md = sd / n, ma = sa / n;
  double vd = sdd / n - md * md, va = saa / n - ma * ma;
  EXPECT_NEAR(vd, 0.01 / 3, 0.0002);
  EXPECT_NEAR(va, 0.01 / 3, 0.0002);
  EXPECT_LT(std::abs((sda / n - md * ma) / std::sqrt(vd * va)), 0.03);

  // Forward: the angle stays exactly 0 (0 times anything).
  for (int i = 0; i < 100; ++i) {
    double turn = 1, dist = 0;
    engine::executedMotion(m, engine::kActionForward, rng, turn, dist);
    EXPECT_EQ(turn, 0.0);
    EXPECT_GE(dist, 0.225);
    EXPECT_LE(dist, 0.275);
  }
}

TEST(WorldTest, NoTunnellingThroughAThinWallAtLargeSteps) {
  Map map = simtest::emptyRoom();
  addWall(map, {5, 1}, {5, 9});  // thin wall across the room
  for (double step : {1.0, 3.0, 7.5}) {
    MotionConfig m = noiseless();
    m.forward = step;
    World world(map, m);
    std::mt19937_64 rng(1);
    world.setPose({4.5, 5, 0});
    auto r = world.step(engine::kActionForward, rng);
    EXPECT_TRUE(r.collision) << "step " << step;
    // Stopped on the near side, at the wall (within Box2D's slop of contact).
    EXPECT_LT(r.after.x, 5.0 - 0.2 + 0.02) << "step " << step;
    EXPECT_GT(r.after.x, 5.0 - 0.2 - 0.03) << "step " << step;
    EXPECT_NEAR(r.after.y, 5.0, 1e-3);
    // From farther away too (the wall is in the middle of the move).
    world.setPose({2.0, 5, 0});
    r = world.step(engine::kActionForward, rng);
    EXPECT_EQ(r.collision, step > 2.8) << "step " << step;
    EXPECT_LT(r.after.x, 4.82) << "step " << step;
  }
}

TEST(WorldTest, DiscHittingAWallEndpointCollides) {
  Map map = simtest::emptyRoom();
  addWall(map, {5, 5}, {5, 9});  // free-standing wall, lower end at (5, 5)
  MotionConfig m = noiseless();
  m.forward = 2.0;
  World world(map, m);
  std::mt19937_64 rng(1);
  // Passing 0.15 m below the endpoint: the disc (r = 0.2) clips the corner.
  world.setPose({4, 4.85, 0});
  auto r = world.step(engine::kActionForward, rng);
  EXPECT_TRUE(r.collision);
  // Box2D deflects the disc around the corner; it never ends inside the wall beyond its slop.
  const engine::Wall& w = map.walls.back();
  EXPECT_GT(engine::distancePointSegment({r.after.x, r.after.y}, w.a, w.b), 0.2 - 0.03);
  EXPECT_LT(r.after.y, 4.85);
  // Passing 0.25 m below: free.
  world.setPose({4, 4.75, 0});
  r = world.step(engine::kActionForward, rng);
  EXPECT_FALSE(r.collision);
  EXPECT_DOUBLE_EQ(r.after.x, 6.0);
  EXPECT_DOUBLE_EQ(r.after.y, 4.75);
  // Diagonal approach onto the endpoint.
  world.setPose({4, 4, degToRad(45)});
  r = world.step(engine::kActionForward, rng);
  EXPECT_TRUE(r.collision);
  EXPECT_GE((Vec2(r.after.x, r.after.y) - Vec2(5, 5)).norm(), 0.2 - 0.03);
}

TEST(WorldTest, GrazingParallelMotionDoesNotCollide) {
  Map map = simtest::emptyRoom();
  addWall(map, {1, 5}, {9, 5});
  MotionConfig m = noiseless();
  m.forward = 3.0;
  World world(map, m);
  std::mt19937_64 rng(1);
  // 1 cm clearance below and above the wall.
  for (double y : {5 - 0.21, 5 + 0.21}) {
    world.setPose({2, y, 0});
    auto r = world.step(engine::kActionForward, rng);
    EXPECT_FALSE(r.collision) << y;
    EXPECT_DOUBLE_EQ(r.after.x, 5.0);
    EXPECT_DOUBLE_EQ(r.after.y, y);
  }
  // 5 mm overlap is a touch, though Box2D's skin would let it pass.
  world.setPose({2, 5 - 0.195, 0});
  EXPECT_TRUE(world.step(engine::kActionForward, rng).collision);
}

TEST(WorldTest, PoseAndPathCollisionQueries) {
  Map map = simtest::emptyRoom();
  World world(map, noiseless());
  EXPECT_FALSE(world.poseCollides({5, 5, 0}));
  EXPECT_FALSE(world.poseCollides({0.21, 5, 0}));
  EXPECT_TRUE(world.poseCollides({0.19, 5, 0}));
  EXPECT_TRUE(world.poseCollides({-0.1, 5, 0}));
  EXPECT_FALSE(world.poseCollides({-5, 5, 0}));  // outside the room, far from walls
  EXPECT_TRUE(world.pathCollides({5, 5}, {12, 5}));
  EXPECT_FALSE(world.pathCollides({5, 5}, {9.7, 5}));
  EXPECT_DOUBLE_EQ(world.radius(), 0.2);
}

TEST(WorldTest, RadiusComesFromTheMap) {
  Map map = simtest::emptyRoom();
  map.robot.radius = 0.5;
  World world(map, noiseless());
  EXPECT_TRUE(world.poseCollides({0.45, 5, 0}));
  std::mt19937_64 rng(1);
  world.setPose({9.0, 5, 0});
  EXPECT_FALSE(world.step(engine::kActionForward, rng).collision);  // 9.25 + 0.5 < 10
  world.setPose({9.3, 5, 0});
  auto r = world.step(engine::kActionForward, rng);
  EXPECT_TRUE(r.collision);
  EXPECT_LT(r.after.x, 9.5 + 0.02);
}

TEST(WorldTest, RayCastKeepsTheNearestHit) {
  Map map;
  // Far walls first so that index order differs from distance order.
  addWall(map, {9, -5}, {9, 5}, 3);
  addWall(map, {6, -5}, {6, 5}, 2);
  addWall(map, {3, -1}, {3, 1}, 1);
  World world(map, noiseless());
  world.setPose({0, 0, 0});
  auto hit = world.castRay({0, 0}, 0.0, 20.0);
  ASSERT_TRUE(hit.hit);
  EXPECT_EQ(hit.wall, 2);
  EXPECT_NEAR(hit.distance, 3.0, 1e-12);
  EXPECT_NEAR(hit.point.x(), 3.0, 1e-12);
  // Past the short wall's end.
  hit = world.castRay({0, 0}, std::atan2(2.0, 3.0), 20.0);
  ASSERT_TRUE(hit.hit);
  EXPECT_EQ(hit.wall, 1);
  EXPECT_NEAR(hit.distance, std::hypot(6.0, 4.0), 1e-12);
  // Out of range.
  hit = world.castRay({0, 0}, 0.0, 2.9);
  EXPECT_FALSE(hit.hit);
  EXPECT_EQ(hit.wall, -1);
  EXPECT_DOUBLE_EQ(hit.distance, 2.9);
  // The robot's own disc is never hit, even from outside it.
  world.setPose({1.5, 0, 0});
  hit = world.castRay({0, 0}, 0.0, 20.0);
  EXPECT_EQ(hit.wall, 2);
  // Backwards: nothing.
  EXPECT_FALSE(world.castRay({0, 0}, engine::kPi, 20.0).hit);
}

// A scripted run with noise (tests/determinism/pins.h; the check program there holds the libc++
// build to the same pin).
TEST(WorldTest, DeterministicAndPinned) {
  Map map = simtest::smallOffice();
  uint64_t a = determinism::scriptedRunHash(map, 42, 3000);
  EXPECT_EQ(a, determinism::scriptedRunHash(map, 42, 3000));
  EXPECT_NE(a, determinism::scriptedRunHash(map, 43, 3000));
  // Pinned: a change here means the motion model or stepping changed. Update deliberately.
  EXPECT_EQ(a, determinism::kWorldHash) << std::hex << a;
}

}  // namespace
