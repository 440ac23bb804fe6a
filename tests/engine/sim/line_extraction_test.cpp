#include "engine/sim/line_extraction.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "base/random.h"
#include "engine/sim/sensors.h"
#include "tests/engine/sim/test_maps.h"

namespace {

using engine::degToRad;
using engine::Map;
using engine::Percept;
using engine::Pose;
using engine::SeenSegment;
using engine::SensorConfig;
using engine::Vec2;
using engine::World;

// Angle between two lines in degrees, in [0, 90].
double lineAngleDeg(Vec2 d, Vec2 e) {
  double a = std::abs(std::atan2(engine::cross(d, e), d.dot(e)));
  a = std::min(a, engine::kPi - a);
  return engine::radToDeg(a);
}

// The extracted segment matching [a, b] (robot frame): both ends within tol, either direction.
const SeenSegment* match(const std::vector<SeenSegment>& segs, Vec2 a, Vec2 b, double tol) {
  for (const SeenSegment& s : segs) {
    if (((s.a - a).norm() < tol && (s.b - b).norm() < tol) ||
        ((s.a - b).norm() < tol && (s.b - a).norm() < tol))
      return &s;
  }
  return nullptr;
}

SensorConfig laserConfig(double noise) {
  SensorConfig c;
  c.source = engine::SensorSource::kLaser;
  c.laserRangeNoise = noise;
  return c;
}

TEST(LineExtractionTest, FitLineIsTotalLeastSquares) {
  std::vector<Vec2> pts{{0, 1}, {1, 2}, {2, 3}, {3, 4}};
  auto f = engine::fitLine(pts, 0, 3);
  EXPECT_NEAR(std::abs(f.direction.x()), std::sqrt(0.5), 1e-12);
  EXPECT_GT(f.direction.x() * f.direction.y(), 0.0);
  EXPECT_NEAR(f.centroid.x(), 1.5, 1e-12);
  EXPECT_NEAR(f.maxResidual, 0.0, 1e-12);
  // A vertical line (ordinary y-on-x regression would fail here); indices wrap around.
  pts = {{5, 0}, {5.1, 1}, {5.1, 2}, {5, 3}};
  f = engine::fitLine(pts, 2, 5);  // points 2, 3, 0, 1
  EXPECT_NEAR(std::abs(f.direction.y()), 1.0, 1e-12);
  EXPECT_NEAR(f.centroid.x(), 5.05, 1e-12);
  EXPECT_NEAR(f.maxResidual, 0.05, 1e-12);
}

TEST(LineExtractionTest, LShapeGivesTwoLinesMeetingAtTheCorner) {
  // Points on x = 3 (y from -2 to 1), then on y = 1 (x from 3 to 1), as a non-cyclic scan.
  std::vector<Vec2> pts;
  for (int k = 0; k <= 60; ++k) pts.push_back({3.0, -2.0 + 0.05 * k});
  for (int k = 1; k <= 40; ++k) pts.push_back({3.0 - 0.05 * k, 1.0});
  std::vector<SeenSegment> out;
  engine::LineExtractionConfig cfg;
  // Evenly spaced synthetic points: a 5° beam step keeps the break test from firing.
  engine::extractLines(pts, degToRad(5), 0.0, cfg, false, out);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_TRUE(match(out, {3, -2}, {3, 1}, 1e-9));
  EXPECT_TRUE(match(out, {3, 1}, {1, 1}, 1e-9));
  EXPECT_EQ(out[0].wall, -1);
  EXPECT_EQ(out[0].color, 0);
}

TEST(LineExtractionTest, MissingReturnsBreakTheScan) {
  std::vector<Vec2> pts;
  for (int k = 0; k <= 40; ++k) pts.push_back({2.0, -2.0 + 0.1 * k});
  // A gap of missing returns, then the same line again.
  for (int k = 0; k < 3; ++k)
    pts.push_back(Vec2::Constant(std::numeric_limits<double>::quiet_NaN()));
  for (int k = 0; k <= 10; ++k) pts.push_back({2.0, 2.5 + 0.1 * k});
  std::vector<SeenSegment> out;
  engine::LineExtractionConfig cfg;
  engine::extractLines(pts, degToRad(5), 0.0, cfg, false, out);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_TRUE(match(out, {2, -2}, {2, 2}, 1e-9));
  EXPECT_TRUE(match(out, {2, 2.5}, {2, 3.5}, 1e-9));
}

// Poses inside the 4 × 3 m room [0, 4] × [0, 3], at least 0.4 m from the walls.
std::vector<Pose> roomPoses(int n, uint64_t seed) {
  std::mt19937_64 rng(seed);
  auto ux = [&rng] { return base::uniformReal(rng, 0.4, 3.6); };
  auto uy = [&rng] { return base::uniformReal(rng, 0.4, 2.6); };
  auto ua = [&rng] { return base::uniformReal(rng, -engine::kPi, engine::kPi); };
  std::vector<Pose> poses{{1.3, 1.1, 0.35}, {2.9, 2.2, -2.0}, {0.5, 0.5, 0.0}};
  while (static_cast<int>(poses.size()) < n) poses.push_back({ux(), uy(), ua()});
  return poses;
}

// Share of the room's walls recovered within `tol` metres (both ends) and `tolDeg` degrees.
double roomRecovery(double noise, double tol, double tolDeg, int n) {
  Map map;
  simtest::addRoom(map, 0, 0, 4, 3);
  World world(map, engine::MotionConfig{});
  std::mt19937_64 rng(17);
  int found = 0, total = 0;
  for (const Pose& pose : roomPoses(n, 5)) {
    Percept p;
    engine::senseAt(world, pose, laserConfig(noise), rng, p);
    EXPECT_EQ(p.laser.size(), 360u);
    for (const auto& w : map.walls) {
      Vec2 a = engine::toRobotFrame(pose, w.a), b = engine::toRobotFrame(pose, w.b);
      const SeenSegment* s = match(p.segments, a, b, tol);
      ++total;
      if (s && lineAngleDeg(s->b - s->a, b - a) < tolDeg) ++found;
    }
  }
  return static_cast<double>(found) / total;
}

// The wall behind the robot straddles the scan's seam in many of these poses.
TEST(LineExtractionTest, RecoversARoomsWallsWithoutNoise) {
  // Stated tolerance without noise: every wall, endpoints within 5 cm, directions within 2°.
  EXPECT_EQ(roomRecovery(0.0, 0.05, 2.0, 200), 1.0);
}

TEST(LineExtractionTest, RecoversARoomsWallsWithRangeNoise) {
  // σ_r = 1 cm: at least 97 % of the walls with endpoints within 10 cm and directions within
  // 3° (walls seen at grazing incidence near a far corner may be cut short by break points).
  EXPECT_GE(roomRecovery(0.01, 0.10, 3.0, 200), 0.97);
}

// An office scene with occlusions: extracted lines lie on real walls, and visible ground-truth
// pieces longer than 0.5 m are mostly covered by an extracted line.
TEST(LineExtractionTest, MatchesVisibleGroundTruthInAnOffice) {
  Map map = simtest::smallOffice();
  World world(map, engine::MotionConfig{});
  SensorConfig truthCfg;
  truthCfg.segmentRange = 5.0;
  SensorConfig laserCfg = laserConfig(0.0);
  laserCfg.segmentRange = 5.0;
  std::mt19937_64 rng(2);
  auto ux = [&rng] { return base::uniformReal(rng, 0.3, 11.7); };
  auto uy = [&rng] { return base::uniformReal(rng, 0.3, 7.7); };
  auto ua = [&rng] { return base::uniformReal(rng, -engine::kPi, engine::kPi); };
  int pieces = 0, covered = 0, lines = 0, onWalls = 0, poses = 0;
  while (poses < 60) {
    Pose pose{ux(), uy(), ua()};
    if (world.poseCollides(pose)) continue;
    ++poses;
    Percept truth, laser;
    engine::senseAt(world, pose, truthCfg, rng, truth);
    engine::senseAt(world, pose, laserCfg, rng, laser);
    for (const SeenSegment& s : laser.segments) {
      ++lines;
      for (const auto& w : map.walls) {
        Vec2 a = engine::toRobotFrame(pose, w.a), b = engine::toRobotFrame(pose, w.b);
        if (engine::distancePointSegment(s.a, a, b) < 0.02 &&
            engine::distancePointSegment(s.b, a, b) < 0.02 && lineAngleDeg(s.b - s.a, b - a) < 2) {
          ++onWalls;
          break;
        }
      }
    }
    for (const SeenSegment& t : truth.segments) {
      double len = (t.b - t.a).norm();
      if (len < 0.5) continue;
      ++pieces;
      // Length of t covered by the best extracted line lying on it.
      double best = 0;
      Vec2 d = (t.b - t.a) / len;
      for (const SeenSegment& s : laser.segments) {
        if (engine::distancePointSegment(s.a, t.a - 10 * d, t.b + 10 * d) > 0.02 ||
            engine::distancePointSegment(s.b, t.a - 10 * d, t.b + 10 * d) > 0.02)
          continue;
        double u0 = (s.a - t.a).dot(d), u1 = (s.b - t.a).dot(d);
        double lo = std::max(0.0, std::min(u0, u1)), hi = std::min(len, std::max(u0, u1));
        best = std::max(best, hi - lo);
      }
      if (best > 0.8 * len) ++covered;
    }
  }
  EXPECT_GT(lines, 200);
  // Measured: about 0.3 % of lines are short phantoms at T-junctions and doorways.
  EXPECT_GE(onWalls, lines * 98 / 100) << onWalls << " of " << lines;
  EXPECT_GE(covered, pieces * 9 / 10) << covered << " of " << pieces;
}

}  // namespace
