// Ground-truth sensing against a plain reference, bit for bit: the visible pieces computed with
// every occluder tested on every piece (no early rejects), and the colour views with every
// segment intersected in full. The reference is the straightforward form of docs/simulation.md's
// method; engine::senseAt skips work it can prove changes nothing, so the two must agree exactly
// on random poses of the shipped maps, on poses on wall lines and ends, and at headings along
// the walls.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "engine/map/map_io.h"
#include "engine/sim/sensors.h"
#include "engine/sim/world.h"
#include "tests/engine/sim/test_maps.h"

namespace {

using engine::Map;
using engine::Percept;
using engine::Pose;
using engine::SeenSegment;
using engine::SensorConfig;
using engine::Vec2;
using engine::Visibility;
using engine::World;

// ---- The plain reference -------------------------------------------------------------------

bool clipToDisc(Vec2& a, Vec2& b, double r) {
  Vec2 d = b - a;
  double qa = d.squaredNorm(), qb = a.dot(d), qc = a.squaredNorm() - r * r;
  if (qa <= 0.0) return qc <= 0.0;
  double disc = qb * qb - qa * qc;
  if (disc < 0.0) return false;
  double s = std::sqrt(disc);
  double t0 = (-qb - s) / qa, t1 = (-qb + s) / qa;
  if (t0 >= 1.0 || t1 <= 0.0 || t1 <= t0) return false;
  Vec2 a0 = a;
  if (t0 > 0.0) a = a0 + t0 * d;
  if (t1 < 1.0) b = a0 + t1 * d;
  return true;
}

bool keepNonNegative(double c0, double c1, double& lo, double& hi) {
  if (c1 == 0.0) return c0 >= 0.0;
  double t = -c0 / c1;
  if (c1 > 0.0) lo = std::max(lo, t);
  else hi = std::min(hi, t);
  return lo < hi;
}

// The part of p0->p1 hidden behind wall s (eye at the origin), as a parameter interval.
bool hiddenPart(const Vec2& p0, const Vec2& p1, const SeenSegment& s, double& lo, double& hi) {
  Vec2 q0 = s.a, q1 = s.b;
  double c = engine::cross(q0, q1);
  if (c < 0.0) {
    std::swap(q0, q1);
    c = -c;
  }
  if (c <= 1e-12 * q0.norm() * q1.norm()) return false;
  const Vec2 e = q1 - q0, d = p1 - p0;
  lo = 0.0;
  hi = 1.0;
  if (!keepNonNegative(engine::cross(q0, p0), engine::cross(q0, d), lo, hi)) return false;
  if (!keepNonNegative(engine::cross(p0, q1), engine::cross(d, q1), lo, hi)) return false;
  return keepNonNegative(-engine::cross(e, p0 - q0) - 1e-9 * e.norm(), -engine::cross(e, d), lo,
                         hi);
}

// Every wall's pieces cut by every other wall that is not wholly farther than the wall.
void keepVisible(std::vector<SeenSegment>& segs, double minLength) {
  const size_t m = segs.size();
  for (size_t i = 0; i < m; ++i) {
    const size_t first = segs.size();
    segs.push_back(segs[i]);
    const double farthest = std::sqrt(std::max(segs[i].a.squaredNorm(), segs[i].b.squaredNorm()));
    for (size_t o = 0; o < m && segs.size() > first; ++o) {
      if (o == i) continue;
      if (engine::distancePointSegment(Vec2::Zero(), segs[o].a, segs[o].b) > farthest) continue;
      for (size_t k = first; k < segs.size();) {
        double lo = 0.0, hi = 0.0;
        if (!hiddenPart(segs[k].a, segs[k].b, segs[o], lo, hi)) {
          ++k;
          continue;
        }
        const Vec2 a = segs[k].a, d = segs[k].b - segs[k].a;
        const double len = d.norm();
        bool left = lo * len >= minLength, right = (1.0 - hi) * len >= minLength;
        if (left && right) {
          SeenSegment rest = segs[k];
          rest.a = a + hi * d;
          segs[k].b = a + lo * d;
          segs.push_back(rest);
          ++k;
        } else if (left) {
          segs[k].b = a + lo * d;
          ++k;
        } else if (right) {
          segs[k].a = a + hi * d;
          ++k;
        } else {
          segs[k] = segs.back();
          segs.pop_back();
        }
      }
    }
  }
  segs.erase(segs.begin(), segs.begin() + static_cast<std::ptrdiff_t>(m));
}

// Segments and colour views (no noise) as engine::senseAt computes them with ground truth.
Percept reference(const World& world, const Pose& pose, const SensorConfig& config) {
  Percept out;
  const Map& map = world.map();
  const double r = config.segmentRange;
  const Vec2 p(pose.x, pose.y);
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  auto toRobot = [&](const Vec2& w) {
    Vec2 d = w - p;
    return Vec2(c * d.x() + s * d.y(), -s * d.x() + c * d.y());
  };
  world.wallIndex().forEachNear(p - Vec2(r, r), p + Vec2(r, r), [&](int i) {
    const engine::Wall& w = map.walls[static_cast<size_t>(i)];
    Vec2 a = toRobot(w.a), b = toRobot(w.b);
    if (!clipToDisc(a, b, r) || (b - a).norm() < config.minSegmentLength) return;
    out.segments.push_back({a, b, w.color, i});
  });
  if (config.visibility == Visibility::kVisible) keepVisible(out.segments, config.minSegmentLength);
  const double near = std::min(config.segmentRange, config.range);
  const double first = engine::colorRayAngle(config, 0);
  const double step = config.numColorRays > 1 ? engine::colorRayAngle(config, 1) - first : 0.0;
  const double cs = std::cos(step), ss = std::sin(step);
  Vec2 local(std::cos(first), std::sin(first));
  for (int i = 0; i < config.numColorRays; ++i) {
    if (i > 0) local = Vec2(cs * local.x() - ss * local.y(), ss * local.x() + cs * local.y());
    double best = near;
    int color = 0;
    bool found = false;
    for (const SeenSegment& g : out.segments) {
      const Vec2 e = g.b - g.a;
      const double denom = engine::cross(local, e);
      if (denom == 0.0) continue;
      const double t = engine::cross(g.a, e) / denom, u = engine::cross(g.a, local) / denom;
      if (t >= 0.0 && t <= best && u >= 0.0 && u <= 1.0) {
        best = t;
        color = g.color;
        found = true;
      }
    }
    if (!found) {
      const Vec2 dir(c * local.x() - s * local.y(), s * local.x() + c * local.y());
      engine::RayHit hit = world.castRay(p + near * dir, dir, config.range - near);
      color = hit.hit ? map.walls[static_cast<size_t>(hit.wall)].color : 0;
    }
    out.colors.push_back(color);
  }
  return out;
}

// ---- The comparison --------------------------------------------------------------------------

Map shipped(const std::string& path) {
  std::string error;
  auto map = engine::loadMap(path, error);
  EXPECT_TRUE(map.has_value()) << error;
  return map ? *map : Map{};
}

// Compares one pose; counts the pieces seen.
void check(const World& world, const Pose& pose, const SensorConfig& config, long& pieces) {
  std::mt19937_64 rng(1);
  Percept got;
  engine::senseAt(world, pose, config, rng, got);
  const Percept want = reference(world, pose, config);
  const std::string where = "pose " + std::to_string(pose.x) + " " + std::to_string(pose.y) +
                            " " + std::to_string(pose.theta) + " range " +
                            std::to_string(config.segmentRange);
  ASSERT_EQ(got.segments.size(), want.segments.size()) << where;
  for (size_t k = 0; k < got.segments.size(); ++k) {
    const SeenSegment &g = got.segments[k], &w = want.segments[k];
    ASSERT_TRUE(g.a == w.a && g.b == w.b && g.color == w.color && g.wall == w.wall)
        << where << " piece " << k;
  }
  ASSERT_EQ(got.colors, want.colors) << where;
  pieces += static_cast<long>(got.segments.size());
}

void compareOn(const std::string& path, uint64_t seed, int poses) {
  const Map map = shipped(path);
  ASSERT_FALSE(map.walls.empty());
  const World world(map, engine::MotionConfig{});
  Vec2 lo, hi;
  simtest::wallExtent(map, lo, hi);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  long pieces = 0;
  for (const double range : {2.5, 10.0}) {
    for (const Visibility v : {Visibility::kVisible, Visibility::kAll}) {
      SensorConfig config;
      config.segmentRange = range;
      config.visibility = v;
      config.pointLandmarks = false;
      for (int k = 0; k < poses; ++k) {
        // Random poses; poses on a wall's line or at its end, looking along the walls.
        Pose pose{lo.x() + u(rng) * (hi.x() - lo.x()), lo.y() + u(rng) * (hi.y() - lo.y()),
                  engine::kPi * (2.0 * u(rng) - 1.0)};
        if (k % 4 == 1) {
          const engine::Wall& w = map.walls[static_cast<size_t>(k / 4) % map.walls.size()];
          const Vec2 q = k % 8 == 1 ? w.a : Vec2(w.a + u(rng) * (w.b - w.a));
          pose.x = q.x() + (k % 16 == 1 ? 0.0 : 0.3 * (u(rng) - 0.5));
          pose.y = q.y();
        }
        if (k % 4 == 2) pose.theta = engine::kPi / 4.0 * std::floor(8.0 * u(rng) - 4.0);
        check(world, pose, config, pieces);
        if (::testing::Test::HasFatalFailure()) return;
      }
    }
  }
  EXPECT_GT(pieces, 4L * poses);  // the scenes are not empty
}

// Random scenes of walls joined at corners: rotated rooms, polylines turning by random, tiny,
// zero and right angles (a nearly or exactly collinear neighbour is the boundary case of the
// occluder-line test), and T-junctions; eyes at random, on wall lines and near corners.
Map cornerScene(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Map map;
  auto add = [&](const Vec2& a, const Vec2& b) {
    map.walls.push_back({a, b, 1 + static_cast<int>(map.walls.size() % 3)});
  };
  const double turns[] = {0.0, 1e-9, -1e-9, 1e-6, -1e-3, engine::kPi / 2.0, -engine::kPi / 2.0};
  for (int room = 0; room < 2; ++room) {
    const Vec2 c(1.0 + 6.0 * u(rng), 1.0 + 6.0 * u(rng));
    const double w = 0.5 + 3.0 * u(rng), h = 0.5 + 3.0 * u(rng), phi = 2.0 * engine::kPi * u(rng);
    const Vec2 ax(std::cos(phi), std::sin(phi)), ay(-ax.y(), ax.x());
    const Vec2 corners[4] = {c - w * ax - h * ay, c + w * ax - h * ay, c + w * ax + h * ay,
                             c - w * ax + h * ay};
    for (int k = 0; k < 4; ++k) add(corners[k], corners[(k + 1) % 4]);
  }
  for (int line = 0; line < 3; ++line) {
    Vec2 p(8.0 * u(rng), 8.0 * u(rng));
    double heading = 2.0 * engine::kPi * u(rng);
    for (int k = 0; k < 4; ++k) {
      const Vec2 q = p + (0.3 + 2.5 * u(rng)) * Vec2(std::cos(heading), std::sin(heading));
      add(p, q);
      p = q;
      heading += u(rng) < 0.5 ? turns[static_cast<size_t>(u(rng) * 7.0) % 7]
                              : 2.0 * engine::kPi * u(rng);
    }
  }
  // T-junctions: a wall from a point along another one.
  for (int t = 0; t < 2; ++t) {
    const engine::Wall w = map.walls[static_cast<size_t>(u(rng) * 8.0) % map.walls.size()];
    const Vec2 p = w.a + u(rng) * (w.b - w.a);
    const Vec2 n(-(w.b - w.a).y(), (w.b - w.a).x());
    add(p, p + (0.5 + u(rng)) * n.normalized());
  }
  return map;
}

TEST(SensingReference, CornerScenesAreThePlainComputationBitForBit) {
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  long pieces = 0;
  for (int scene = 0; scene < 200; ++scene) {
    const Map map = cornerScene(rng);
    const World world(map, engine::MotionConfig{});
    for (const double range : {2.5, 10.0}) {
      SensorConfig config;
      config.segmentRange = range;
      config.pointLandmarks = false;
      for (int k = 0; k < 60; ++k) {
        Pose pose{8.0 * u(rng), 8.0 * u(rng), engine::kPi * (2.0 * u(rng) - 1.0)};
        const engine::Wall& w = map.walls[static_cast<size_t>(k) % map.walls.size()];
        if (k % 3 == 1) {  // on the wall's line, before, on or beyond the wall
          const Vec2 q = w.a + (3.0 * u(rng) - 1.0) * (w.b - w.a);
          pose.x = q.x();
          pose.y = q.y();
        } else if (k % 3 == 2) {  // near a corner
          pose.x = w.a.x() + 0.4 * (u(rng) - 0.5);
          pose.y = w.a.y() + 0.4 * (u(rng) - 0.5);
        }
        check(world, pose, config, pieces);
        if (::testing::Test::HasFatalFailure()) return;
      }
    }
  }
  EXPECT_GT(pieces, 4L * 200 * 60);  // the scenes are not empty
}

TEST(SensingReference, OfficeIsThePlainComputationBitForBit) {
  compareOn("maps/office.json", 11, 6000);
}

TEST(SensingReference, RealOfficeIsThePlainComputationBitForBit) {
  compareOn("maps/real-office.json", 12, 3000);
}

}  // namespace
