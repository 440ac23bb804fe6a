// Sensing (book §6.2; docs/simulation.md). Everything is computed in the robot frame with the robot
// centre at the origin. Visibility: a point p of wall s is hidden by wall o iff p lies in o's
// angular wedge seen from the origin and beyond o's line; all three conditions are linear along s,
// so the hidden part of s behind o is one interval, and the visible parts are s minus those
// intervals. Only walls within the segment range can hide anything within it (the disc is convex).
#include "engine/sim/sensors.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <limits>

#include "base/random.h"
#include "engine/sim/line_extraction.h"

namespace engine {

namespace {

// Numerical slack for "strictly behind a wall", metres.
constexpr double kBehindSlack = 1e-9;

// Clips segment [a, b] to the disc of radius r around the origin; false if nothing is left.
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

// Restricts [lo, hi] to the t with c0 + c1·t >= 0; false if empty.
bool keepNonNegative(double c0, double c1, double& lo, double& hi) {
  if (c1 == 0.0) return c0 >= 0.0;
  double t = -c0 / c1;
  if (c1 > 0.0) lo = std::max(lo, t);
  else hi = std::min(hi, t);
  return lo < hi;
}

// An occluder as hiddenPart reads it, prepared once per wall: its ends in counter-clockwise
// order as seen from the eye, its direction and bounds of their lengths; the exact data (slack
// for "behind", nearest distance, edge-on) only for the walls some pair needs it for.
struct Occluder {
  Vec2 q0, q1, e;
  double b0, b1, be;  // |q0|, |q1|, |e| bounded from above by their 1-norms, metres
  double cross01;     // cross(q0, q1) >= 0
  double slack = 0.0, near = 0.0;
  bool edgeOn = false;  // seen edge-on: hides nothing
  bool exact = false;   // slack, near and edgeOn are set
};

double norm1(const Vec2& v) { return std::abs(v.x()) + std::abs(v.y()); }

Occluder occluderOf(const SeenSegment& s) {
  Occluder o;
  o.q0 = s.a;
  o.q1 = s.b;
  double c = cross(o.q0, o.q1);
  if (c < 0.0) {
    std::swap(o.q0, o.q1);
    c = -c;
  }
  o.cross01 = c;
  o.e = o.q1 - o.q0;
  o.b0 = norm1(o.q0);
  o.b1 = norm1(o.q1);
  o.be = norm1(o.e);
  return o;
}

// The exact data of occluder o of wall s.
void prepareExact(const SeenSegment& s, Occluder& o) {
  o.edgeOn = o.cross01 <= 1e-12 * o.q0.norm() * o.q1.norm();
  o.slack = kBehindSlack * o.e.norm();
  o.near = distancePointSegment(Vec2::Zero(), s.a, s.b);
  o.exact = true;
}

// The parameter interval [lo, hi] of segment p0->p1 hidden behind occluder q (origin = eye);
// q's exact data is set.
bool hiddenPart(const Vec2& p0, const Vec2& p1, const Occluder& q, double& lo, double& hi) {
  if (q.edgeOn) return false;
  const Vec2 d = p1 - p0;
  lo = 0.0;
  hi = 1.0;
  // Inside the wedge: cross(q0, p) >= 0 and cross(p, q1) >= 0.
  if (!keepNonNegative(cross(q.q0, p0), cross(q.q0, d), lo, hi)) return false;
  if (!keepNonNegative(cross(p0, q.q1), cross(d, q.q1), lo, hi)) return false;
  // Beyond the occluder's line (the origin side has cross(e, p - q0) > 0).
  return keepNonNegative(-cross(q.e, p0 - q.q0) - q.slack, -cross(q.e, d), lo, hi);
}

// Relative margin of surelyUnhidden, far above the rounding of hiddenPart's products.
constexpr double kSureMargin = 1e-9;
// Relative margin of the line test below: a thousand times the rounding of its cross products.
constexpr double kLineMargin = 1e-12;

// True if hiddenPart is false for every piece of the wall [a, b] (far: a bound of its farthest
// point from the eye): both ends lie clearly outside one of the three half-planes hiddenPart
// intersects, so each condition there fails already at both ends of any piece. Six products
// instead of hiddenPart's divisions per piece, and no square root.
bool surelyUnhidden(const Vec2& a, const Vec2& b, double far, const Occluder& q) {
  const double m0 = kSureMargin * q.b0 * far;
  if (cross(q.q0, a) < -m0 && cross(q.q0, b) < -m0) return true;
  const double m1 = kSureMargin * q.b1 * far;
  if (cross(a, q.q1) < -m1 && cross(b, q.q1) < -m1) return true;
  // Behind the occluder's line means cross(e, p - q0) <= -slack, and the slack is at least
  // kBehindSlack * be / sqrt(2) (be bounds |e| by its 1-norm). Both ends above -1/4 of
  // kBehindSlack * be (less the rounding margin) keep every point of the wall, and so both ends
  // of any piece, more than 0.45 kBehindSlack * be short of "behind": hiddenPart's line
  // condition fails on every piece. This settles a wall meeting the occluder at a corner seen
  // from inside (the shared end lies on the occluder's line, the other end on the eye's side).
  const double me = -0.25 * kBehindSlack * q.be + kLineMargin * q.be * (far + q.b0 + 1.0);
  return cross(q.e, a - q.q0) > me && cross(q.e, b - q.q0) > me;
}

// Replaces the m clipped walls at the front of `segs` by their visible pieces. Pieces are built
// at the back of the same vector, so nothing else is allocated.
void keepVisible(std::vector<SeenSegment>& segs, double minLength) {
  const size_t m = segs.size();
  // An occluder wholly farther from the eye than every point of a wall hides nothing of it: a
  // hidden point lies beyond the occluder's point on the same sight line. Each wall's occluder
  // data is prepared once for the first kCached walls (no allocation); others prepare it per use.
  constexpr size_t kCached = 64;
  std::array<Occluder, kCached> cached;
  for (size_t o = 0; o < std::min(m, kCached); ++o) cached[o] = occluderOf(segs[o]);
  Occluder uncached{};
  for (size_t i = 0; i < m; ++i) {
    const size_t first = segs.size();
    SeenSegment whole = segs[i];
    const double far = std::max(norm1(whole.a), norm1(whole.b));
    double farthest = -1.0;  // exact, when first needed
    segs.push_back(whole);
    for (size_t o = 0; o < m && segs.size() > first; ++o) {
      if (o == i) continue;
      if (o >= kCached) uncached = occluderOf(segs[o]);
      Occluder& q = o < kCached ? cached[o] : uncached;
      if (surelyUnhidden(whole.a, whole.b, far, q)) continue;
      if (!q.exact) prepareExact(segs[o], q);
      if (farthest < 0.0)
        farthest = std::sqrt(std::max(whole.a.squaredNorm(), whole.b.squaredNorm()));
      if (q.near > farthest || q.edgeOn) continue;
      for (size_t k = first; k < segs.size();) {
        double lo = 0.0, hi = 0.0;
        if (!hiddenPart(segs[k].a, segs[k].b, q, lo, hi)) {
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

// Map walls within the segment range, in the robot frame, clipped to the range disc.
// c, s: cosine and sine of the heading.
void groundTruthSegments(const World& world, const Pose& pose, double c, double s,
                         const SensorConfig& config, std::vector<SeenSegment>& out) {
  const Map& map = world.map();
  const double r = config.segmentRange;
  const Vec2 p(pose.x, pose.y);
  auto toRobot = [&](const Vec2& w) {
    Vec2 d = w - p;
    return Vec2(c * d.x() + s * d.y(), -s * d.x() + c * d.y());
  };
  const double minLength2 = config.minSegmentLength * config.minSegmentLength;
  world.wallIndex().forEachNear(p - Vec2(r, r), p + Vec2(r, r), [&](int i) {
    const Wall& w = map.walls[static_cast<size_t>(i)];
    Vec2 a = toRobot(w.a), b = toRobot(w.b);
    if (!clipToDisc(a, b, r)) return;
    // A piece clearly longer than the minimum needs no square root to say so.
    const double len2 = (b - a).squaredNorm();
    if (len2 < 4.0 * minLength2 && (b - a).norm() < config.minSegmentLength) return;
    out.push_back({a, b, w.color, i});
  });
  if (config.visibility == Visibility::kVisible) keepVisible(out, config.minSegmentLength);
}

// A simulated laser scan (out.laser, out.laserPoints) and the lines extracted from it.
void laserSegments(const World& world, const Pose& pose, const SensorConfig& config,
                   std::mt19937_64& rng, Percept& out) {
  const int beams = config.laserBeams;
  const double step = 2.0 * kPi / beams;
  const Vec2 p(pose.x, pose.y);
  out.laser.resize(static_cast<size_t>(beams));
  out.laserPoints.resize(static_cast<size_t>(beams));
  for (int k = 0; k < beams; ++k) {
    const double phi = -kPi + step * k;
    RayHit hit = world.castRay(p, pose.theta + phi, config.range);
    const auto kk = static_cast<size_t>(k);
    if (!hit.hit) {
      out.laser[kk] = std::numeric_limits<float>::infinity();
      out.laserPoints[kk] = Vec2::Constant(std::numeric_limits<double>::quiet_NaN());
      continue;
    }
    double range = hit.distance;
    if (config.laserRangeNoise > 0.0)
      range = std::max(0.0, range + base::normal(rng, 0.0, config.laserRangeNoise));
    out.laser[kk] = static_cast<float>(range);
    out.laserPoints[kk] = range * Vec2(std::cos(phi), std::sin(phi));
  }
  extractLines(out.laserPoints, step, config.laserRangeNoise, config.lines, true, out.segments);
  // The same range disc as the ground truth.
  size_t kept = 0;
  for (SeenSegment& seg : out.segments) {
    if (clipToDisc(seg.a, seg.b, config.segmentRange) &&
        (seg.b - seg.a).norm() >= config.minSegmentLength)
      out.segments[kept++] = seg;
  }
  out.segments.resize(kept);
}

// The colour of the nearest of `segs` (robot frame) that the ray from the origin along `dir`
// meets within `reach`; false if none does.
// bound: no coordinate of a segment exceeds it, metres.
bool nearestSegment(const std::vector<SeenSegment>& segs, const Vec2& dir, double reach,
                    double bound, int& color) {
  // Both ends clearly on one side of the ray's line: u lies outside [0, 1] whatever the rounding
  // (the margin is far above it), so the segment is skipped without the two divisions.
  const double margin = kSureMargin * bound;
  double best = reach;
  bool found = false;
  for (const SeenSegment& s : segs) {
    const double sa = cross(dir, s.a), sb = cross(dir, s.b);
    if ((sa > margin && sb > margin) || (sa < -margin && sb < -margin)) continue;
    const Vec2 e = s.b - s.a;
    const double denom = cross(dir, e);
    if (denom == 0.0) continue;
    const double t = cross(s.a, e) / denom, u = cross(s.a, dir) / denom;
    if (t >= 0.0 && t <= best && u >= 0.0 && u <= 1.0) {
      best = t;
      color = s.color;
      found = true;
    }
  }
  return found;
}

// Noise σ: with probability σ the value becomes a different one of lo..hi, uniformly.
void perturb(int& value, int lo, int hi, double sigma, std::mt19937_64& rng) {
  if (hi <= lo) return;
  if (base::uniform01(rng) >= sigma) return;
  const int v = base::uniformInt(rng, lo, hi - 1);
  value = v >= value ? v + 1 : v;
}

// Noise ρ: random splits, then each endpoint moved uniformly within a disc of radius ρ·length.
void distort(std::vector<SeenSegment>& segs, const SensorConfig& config, std::mt19937_64& rng) {
  auto u = [&rng] { return base::uniform01(rng); };
  const double split = std::min(1.0, config.rhoSplit * config.rho);
  const size_t m = segs.size();
  for (size_t k = 0; k < m; ++k) {
    if (u() >= split) continue;
    SeenSegment rest = segs[k];
    rest.a = segs[k].a + u() * (segs[k].b - segs[k].a);
    segs[k].b = rest.a;
    segs.push_back(rest);
  }
  auto jitter = [&](Vec2& v, double radius) {
    const double angle = 2.0 * kPi * u();
    const double r = radius * std::sqrt(u());
    v += r * Vec2(std::cos(angle), std::sin(angle));
  };
  for (SeenSegment& s : segs) {
    const double radius = config.rho * (s.b - s.a).norm();
    jitter(s.a, radius);
    jitter(s.b, radius);
  }
}

// The first colour view's unit direction (robot frame) and the cosine and sine of the turn
// from one view to the next, for the view settings they were computed from.
struct ViewTurns {
  double firstDeg = std::numeric_limits<double>::quiet_NaN(), stepDeg = 0.0;
  int n = 0;
  bool allRound = false;
  Vec2 first = Vec2::Zero();
  double cs = 1.0, ss = 0.0;
};

// The same for every percept of a configuration: computed again only when the view settings
// change (per thread), which spares each percept two fmod and four trigonometric calls.
const ViewTurns& viewTurns(const SensorConfig& config) {
  thread_local ViewTurns t;
  if (t.firstDeg == config.firstColorDeg && t.stepDeg == config.colorStepDeg &&
      t.n == config.numColorRays && t.allRound == config.colorAllRound)
    return t;
  t.firstDeg = config.firstColorDeg;
  t.stepDeg = config.colorStepDeg;
  t.n = config.numColorRays;
  t.allRound = config.colorAllRound;
  const double first = colorRayAngle(config, 0);
  const double step = config.numColorRays > 1 ? colorRayAngle(config, 1) - first : 0.0;
  t.cs = std::cos(step);
  t.ss = std::sin(step);
  t.first = Vec2(std::cos(first), std::sin(first));
  return t;
}

}  // namespace

double colorRayAngle(const SensorConfig& config, int i) {
  double first = degToRad(config.firstColorDeg);
  if (config.colorAllRound) return wrapAngle(first + 2.0 * kPi * i / config.numColorRays);
  return wrapAngle(first + degToRad(config.colorStepDeg) * i);
}

namespace {

// senseAt with the heading's cosine and sine given.
void senseWith(const World& world, const Pose& pose, double ct, double st,
               const SensorConfig& config, std::mt19937_64& rng, Percept& out) {
  out.clear();
  const Map& map = world.map();
  const Vec2 p(pose.x, pose.y);
  const int numColors = static_cast<int>(map.palette.size());

  // Wall segments.
  const bool truth = config.source == SensorSource::kGroundTruth;
  if (truth) groundTruthSegments(world, pose, ct, st, config, out.segments);
  else laserSegments(world, pose, config, rng, out);

  // Colour views: the landmark colour of the first wall on each ray within d_max. With ground
  // truth, a wall the ray meets within the segment range is among the segments just found, so
  // only rays that meet none of them are cast, from the segment range on.
  const double near = truth ? std::min(config.segmentRange, config.range) : 0.0;
  out.colors.resize(static_cast<size_t>(std::max(config.numColorRays, 0)));
  // The views are evenly spaced: each one's direction is the previous one's turned by the step.
  const ViewTurns& turns = viewTurns(config);
  const double cs = turns.cs, ss = turns.ss;
  Vec2 local = turns.first;
  for (int i = 0; i < config.numColorRays; ++i) {
    if (i > 0) local = Vec2(cs * local.x() - ss * local.y(), ss * local.x() + cs * local.y());
    int& c = out.colors[static_cast<size_t>(i)];
    if (!nearestSegment(out.segments, local, near, config.segmentRange, c)) {
      const Vec2 dir(ct * local.x() - st * local.y(), st * local.x() + ct * local.y());
      RayHit hit = world.castRay(p + near * dir, dir, config.range - near);
      c = hit.hit ? map.walls[static_cast<size_t>(hit.wall)].color : 0;
    }
    if (config.sigma > 0.0) perturb(c, 0, numColors, config.sigma, rng);
  }
  if (config.rho > 0.0) distort(out.segments, config, rng);

  // Point landmarks within d_max and in line of sight.
  if (!config.pointLandmarks) return;
  const Vec2 reach(config.range, config.range);
  world.landmarkIndex().forEachNear(p - reach, p + reach, [&](int i) {
    const PointLandmark& l = map.landmarks[static_cast<size_t>(i)];
    const Vec2 d = l.pos - p;
    const double dist = d.norm();
    if (dist > config.range) return;
    if (!world.lineOfSight(p, l.pos)) return;
    const double angle = std::atan2(d.y(), d.x());
    out.landmarks.push_back({l.id, l.color, wrapAngle(angle - pose.theta), dist});
  });
  if (config.sigma > 0.0)
    for (LandmarkSighting& s : out.landmarks) perturb(s.color, 1, numColors, config.sigma, rng);
}

}  // namespace

void senseAt(const World& world, const Pose& pose, const SensorConfig& config, std::mt19937_64& rng,
             Percept& out) {
  senseWith(world, pose, std::cos(pose.theta), std::sin(pose.theta), config, rng, out);
}

void sense(const World& world, const SensorConfig& config, std::mt19937_64& rng, Percept& out) {
  // The world keeps its heading's cosine and sine from the move (the same values).
  const Vec2& dir = world.headingDir();
  senseWith(world, world.pose(), dir.x(), dir.y(), config, rng, out);
}

}  // namespace engine
