// World's motion against a plain reference, bit for bit: the reference is the straightforward
// form of docs/simulation.md's stepping, a Box2D world of the same walls and disc in which the
// robot's body is placed at its pose after every action (so Box2D's tree re-inserts the disc's
// proxy on most moves). engine::World moves the body only when Box2D has work to do (a
// collision) and moves only the disc's proxy in Box2D's tree after a free move; the poses,
// collision flags and ray casts must be the same on the shipped maps, with collisions terminal
// (walks restart) and undone.
#include <box2d/box2d.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "engine/map/map_io.h"
#include "engine/sim/world.h"
#include "tests/engine/sim/box2d_reference.h"
#include "tests/engine/sim/test_maps.h"

namespace {

using engine::Map;
using engine::MotionConfig;
using engine::Pose;
using engine::Vec2;
using engine::World;

using simtest::toB2;

// The reference: Box2D set up as World sets it up, the body moved after every action.
class PlainWorld {
 public:
  PlainWorld(const Map& map, const MotionConfig& motion, const World& world)
      : motion_(motion), world_(world) {
    b2BodyDef wallDef;
    simtest::addWallEdges(map, *physics_.CreateBody(&wallDef));
    b2BodyDef rd;
    rd.type = b2_dynamicBody;
    rd.bullet = true;
    rd.fixedRotation = true;
    rd.allowSleep = false;
    robot_ = physics_.CreateBody(&rd);
    b2CircleShape disc;
    disc.m_radius = static_cast<float>(map.robot.radius) - b2_polygonRadius;
    b2FixtureDef fd;
    fd.shape = &disc;
    fd.density = 1.0f;
    robot_->CreateFixture(&fd);
  }

  void setPose(const Pose& pose) {
    pose_ = {pose.x, pose.y, engine::wrapAngle(pose.theta)};
    robot_->SetTransform(b2Vec2(static_cast<float>(pose.x), static_cast<float>(pose.y)),
                         static_cast<float>(pose_.theta));
    robot_->SetLinearVelocity(b2Vec2(0.0f, 0.0f));
  }

  // The move of World::move with the body placed at the end of every move.
  engine::StepResult move(double turn, double distance) {
    engine::StepResult result;
    result.before = pose_;
    const double heading = engine::wrapAngle(pose_.theta + turn);
    const Vec2 dir(std::cos(heading), std::sin(heading));
    const Vec2 from(pose_.x, pose_.y);
    const Vec2 to = from + distance * dir;
    result.collision = world_.pathCollides(from, to);
    if (result.collision) {
      const int subSteps =
          std::max(1, static_cast<int>(std::ceil(std::abs(distance) / motion_.maxSubStep)));
      const float h = static_cast<float>(motion_.dt / subSteps);
      robot_->SetTransform(toB2(from), static_cast<float>(heading));
      robot_->SetLinearVelocity(toB2((distance / motion_.dt) * dir));
      for (int k = 0; k < subSteps; ++k)
        physics_.Step(h, motion_.velocityIterations, motion_.positionIterations);
      robot_->SetLinearVelocity(b2Vec2(0.0f, 0.0f));
      const b2Vec2 p = robot_->GetPosition();
      pose_ = {static_cast<double>(p.x), static_cast<double>(p.y), heading};
    } else {
      pose_ = {to.x(), to.y(), heading};
    }
    robot_->SetTransform(toB2(Vec2(pose_.x, pose_.y)), static_cast<float>(heading));
    result.after = pose_;
    return result;
  }

  // World::castRay's answer by Box2D's ray cast alone: the nearest wall by the exact distance
  // along the ray, the first reported of equal ones (the robot's disc ignored).
  int castRay(const Map& map, const Vec2& origin, const Vec2& dir, double range) const {
    simtest::NearestWall cb(map, origin, dir, range);
    physics_.RayCast(&cb, toB2(origin), toB2(origin + range * dir));
    return cb.wall >= 0 && cb.distance <= range ? cb.wall : -1;
  }

 private:
  MotionConfig motion_;
  const World& world_;
  b2World physics_{b2Vec2(0.0f, 0.0f)};
  b2Body* robot_ = nullptr;
  Pose pose_;
};

bool sameBits(const Pose& a, const Pose& b) {
  return std::memcmp(&a.x, &b.x, sizeof(double)) == 0 &&
         std::memcmp(&a.y, &b.y, sizeof(double)) == 0 &&
         std::memcmp(&a.theta, &b.theta, sizeof(double)) == 0;
}

struct Counts {
  long moves = 0;
  long collisions = 0;
};

// Random walks with motion noise from free random starts; a collision ends the walk
// (`terminal`) or is undone; every walk is at most `maxSteps` long.
void compareWalks(const Map& map, uint64_t seed, int walks, int maxSteps, bool terminal,
                  Counts& counts) {
  const MotionConfig motion;
  World world(map, motion);
  PlainWorld plain(map, motion, world);
  Vec2 lo, hi;
  simtest::wallExtent(map, lo, hi);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int walk = 0; walk < walks; ++walk) {
    Pose start;
    do {
      start = {lo.x() + u(rng) * (hi.x() - lo.x()), lo.y() + u(rng) * (hi.y() - lo.y()),
               engine::kPi * (2.0 * u(rng) - 1.0)};
    } while (world.poseCollides(start));
    world.setPose(start);
    plain.setPose(start);
    for (int k = 0; k < maxSteps; ++k) {
      // Mostly forward, so that the walks reach the walls and corners.
      const int action = u(rng) < 0.6 ? engine::kActionForward : 1 + static_cast<int>(2 * u(rng));
      double turn = 0.0, distance = 0.0;
      engine::executedMotion(motion, action, rng, turn, distance);
      const engine::StepResult got = world.move(turn, distance);
      const engine::StepResult want = plain.move(turn, distance);
      ++counts.moves;
      ASSERT_EQ(got.collision, want.collision) << "walk " << walk << " step " << k;
      ASSERT_TRUE(sameBits(got.after, want.after))
          << "walk " << walk << " step " << k << ": " << got.after.x << " " << got.after.y << " vs "
          << want.after.x << " " << want.after.y;
      // The heading's cosine and sine kept with the pose are std::cos and std::sin of it.
      const double c = std::cos(got.after.theta), s = std::sin(got.after.theta);
      ASSERT_EQ(std::memcmp(&world.headingDir().x(), &c, sizeof c), 0);
      ASSERT_EQ(std::memcmp(&world.headingDir().y(), &s, sizeof s), 0);
      // Box2D's ray casts see the same tree order of walls (ties at shared ends).
      const double phi = engine::kPi * (2.0 * u(rng) - 1.0);
      const Vec2 origin(got.after.x, got.after.y), dir(std::cos(phi), std::sin(phi));
      ASSERT_EQ(world.castRay(origin, dir, 10.0).wall, plain.castRay(map, origin, dir, 10.0))
          << "walk " << walk << " step " << k;
      if (got.collision) {
        ++counts.collisions;
        if (terminal) break;
        world.setPose(got.before);
        plain.setPose(want.before);
      }
    }
  }
}

Map shipped(const std::string& path) {
  std::string error;
  auto map = engine::loadMap(path, error);
  EXPECT_TRUE(map.has_value()) << error;
  return map ? *map : Map{};
}

TEST(WorldReference, OfficesAreThePlainSteppingBitForBit) {
  for (const char* path : {"maps/office.json", "maps/real-office.json"}) {
    const Map map = shipped(path);
    ASSERT_FALSE(map.walls.empty());
    for (const bool terminal : {true, false}) {
      Counts counts;
      // 1 500 walks: moving the body only on collisions (the tree's history changed) gave a
      // collision pose 0.8 mm off within the first 900 walks on maps/office.json.
      compareWalks(map, terminal ? 5 : 6, 1500, 200, terminal, counts);
      if (HasFatalFailure()) return;
      EXPECT_GT(counts.collisions, 500) << path;
    }
  }
}

}  // namespace
