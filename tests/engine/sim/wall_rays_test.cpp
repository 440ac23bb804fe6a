// The exact ray casts (WallRays) against Box2D's float ray cast with the exact refinement, the
// reference World::castRay must reproduce bit for bit: random rays on the shipped maps, rays
// aimed at wall ends and corners, along walls, from walls and ending on walls.
#include "engine/sim/wall_rays.h"

#include <box2d/box2d.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "engine/map/map_io.h"
#include "engine/sim/world.h"
#include "tests/engine/sim/box2d_reference.h"
#include "tests/engine/sim/test_maps.h"

namespace {

using engine::Map;
using engine::RayHit;
using engine::Vec2;
using engine::WallRays;

using simtest::toB2;

// Box2D's ray cast of the walls, the nearest reported wall by its exact double distance to the
// wall's line (as World::castRay refines it).
class Reference {
 public:
  explicit Reference(const Map& map) : map_(map) {
    b2BodyDef def;
    simtest::addWallEdges(map, *physics_.CreateBody(&def));
  }

  RayHit cast(const Vec2& origin, const Vec2& dir, double range) const {
    RayHit hit;
    hit.distance = range;
    if (!(range > 0.0)) return hit;
    simtest::NearestWall cb(map_, origin, dir, range);
    physics_.RayCast(&cb, toB2(origin), toB2(origin + range * dir));
    if (cb.wall < 0 || cb.distance > range) return hit;
    hit.hit = true;
    hit.wall = cb.wall;
    hit.distance = cb.distance;
    hit.point = origin + hit.distance * dir;
    return hit;
  }

 private:
  const Map& map_;
  mutable b2World physics_{b2Vec2(0.0f, 0.0f)};
};

// Compares one ray three ways; counts the rays WallRays decided.
struct Checker {
  const Map& map;
  engine::World world;
  WallRays rays;
  Reference ref;
  int decided = 0, total = 0;

  explicit Checker(const Map& m)
      : map(m), world(m, engine::MotionConfig{}), rays(m.walls), ref(m) {
    world.setPose({-1000.0, -1000.0, 0.0});  // the robot out of the way, as in the reference
  }

  void check(const Vec2& origin, const Vec2& dir, double range) {
    const RayHit want = ref.cast(origin, dir, range);
    const RayHit got = world.castRay(origin, dir, range);
    ++total;
    ASSERT_EQ(got.hit, want.hit) << origin.transpose() << " dir " << dir.transpose();
    ASSERT_EQ(got.wall, want.wall) << origin.transpose() << " dir " << dir.transpose();
    ASSERT_EQ(got.distance, want.distance) << origin.transpose() << " dir " << dir.transpose();
    int wall = -1;
    double distance = 0.0;
    if (rays.cast(origin, dir, range, wall, distance)) {
      ++decided;
      ASSERT_EQ(wall, want.wall) << origin.transpose() << " dir " << dir.transpose();
      if (wall >= 0) {
        ASSERT_EQ(distance, want.distance);
      }
    }
  }
};

Map shipped(const std::string& path) {
  std::string error;
  auto map = engine::loadMap(path, error);
  EXPECT_TRUE(map.has_value()) << error;
  return map ? *map : Map{};
}

Vec2 unit(double angle) { return {std::cos(angle), std::sin(angle)}; }

void randomRays(const Map& map, uint64_t seed, int n) {
  Checker c(map);
  Vec2 lo, hi;
  simtest::wallExtent(map, lo, hi);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int k = 0; k < n; ++k) {
    const Vec2 o(lo.x() + u(rng) * (hi.x() - lo.x()), lo.y() + u(rng) * (hi.y() - lo.y()));
    const Vec2 d = unit(2.0 * engine::kPi * u(rng));
    // The colour views' pieces (from the RLPR range on) and whole rays.
    c.check(o + 2.5 * d, d, 7.5);
    c.check(o, d, 10.0);
    if (::testing::Test::HasFatalFailure()) return;
  }
  // The exact walk decides almost every ray: Box2D is the exception.
  EXPECT_GT(c.decided, c.total * 9 / 10) << c.decided << " of " << c.total;
}

TEST(WallRays, RandomRaysOnTheOfficeAreBox2dsBitForBit) {
  randomRays(shipped("maps/office.json"), 1, 50000);
}

TEST(WallRays, RandomRaysOnTheRealOfficeAreBox2dsBitForBit) {
  randomRays(shipped("maps/real-office.json"), 2, 30000);
}

TEST(WallRays, RaysAtWallEndsAlongWallsAndFromWallsAreBox2ds) {
  const Map map = shipped("maps/office.json");
  Checker c(map);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double tiny[] = {0.0, 1e-12, -1e-12, 1e-9, -1e-9, 1e-7, -1e-7, 1e-5, -1e-5, 1e-3, -1e-3};
  for (const engine::Wall& w : map.walls) {
    for (const Vec2& end : {w.a, w.b}) {
      // Aimed at the end from a random place nearby, turned by tiny angles.
      for (int k = 0; k < 20; ++k) {
        const Vec2 o = end + 4.0 * unit(2.0 * engine::kPi * u(rng));
        const double angle = std::atan2(end.y() - o.y(), end.x() - o.x());
        for (double da : tiny) c.check(o, unit(angle + da), 10.0);
        // A range ending at the end.
        c.check(o, unit(angle), (end - o).norm());
      }
      // Along the wall's line, from beyond its end, and just beside it.
      const Vec2 along = (w.b - w.a).normalized(), side(-along.y(), along.x());
      for (double off : tiny) {
        c.check(end + 3.0 * along + off * side, -along, 10.0);
        c.check(end - 3.0 * along + off * side, along, 10.0);
      }
    }
    // From points on the wall, both ways across it.
    const Vec2 e = w.b - w.a, n = Vec2(-e.y(), e.x()).normalized();
    for (int k = 0; k < 5; ++k) {
      const Vec2 p = w.a + u(rng) * e;
      for (double off : tiny) {
        c.check(p + off * n, n, 10.0);
        c.check(p + off * n, -n, 10.0);
        c.check(p + off * n, unit(2.0 * engine::kPi * u(rng)), 10.0);
      }
    }
    if (HasFatalFailure()) return;
  }
}

TEST(WallRays, HandBuiltCasesAndNoWalls) {
  Map map;
  simtest::addWall(map, {9, -5}, {9, 5});
  simtest::addWall(map, {6, -5}, {6, 5});
  simtest::addWall(map, {3, -1}, {3, 1});
  simtest::addWall(map, {4, 4}, {4, 4});  // zero length: never hit
  WallRays rays(map.walls);
  int wall = -1;
  double distance = 0.0;
  ASSERT_TRUE(rays.cast({0, 0}, {1, 0}, 20.0, wall, distance));
  EXPECT_EQ(wall, 2);
  EXPECT_EQ(distance, 3.0);
  ASSERT_TRUE(rays.cast({0, 0}, {1, 0}, 2.9, wall, distance));
  EXPECT_EQ(wall, -1);
  EXPECT_EQ(distance, 2.9);
  // At the end of the short wall: left to Box2D.
  EXPECT_FALSE(rays.cast({0, 0}, Vec2(3, 1).normalized(), 20.0, wall, distance));
  // Nothing to hit.
  WallRays none(std::vector<engine::Wall>{});
  EXPECT_FALSE(none.cast({0, 0}, {1, 0}, 20.0, wall, distance));
  // Beyond the coordinate bound: left to Box2D.
  Map far;
  simtest::addWall(far, {500, -5}, {500, 5});
  EXPECT_FALSE(WallRays(far.walls).cast({490, 0}, {1, 0}, 20.0, wall, distance));
}

}  // namespace
