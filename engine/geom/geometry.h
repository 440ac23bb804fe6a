// Plane geometry shared by the map model, the simulator and the renderer.
// Units: metres and radians; x right, y up, angles counter-clockwise from +x.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace engine {

using Vec2 = Eigen::Vector2d;

/// A robot pose in world coordinates: position in metres, heading in radians.
struct Pose {
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;
};

inline constexpr double kPi = std::numbers::pi;
inline double degToRad(double d) { return d * kPi / 180.0; }
inline double radToDeg(double r) { return r * 180.0 / kPi; }

/// Wraps an angle to (-pi, pi].
inline double wrapAngle(double a) {
  a = std::fmod(a + kPi, 2.0 * kPi);
  if (a <= 0.0) a += 2.0 * kPi;
  return a - kPi;
}

/// 2D cross product (z of the 3D cross product).
inline double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

/// Closest point to p on segment ab.
inline Vec2 closestPointOnSegment(const Vec2& p, const Vec2& a, const Vec2& b) {
  Vec2 ab = b - a;
  double len2 = ab.squaredNorm();
  if (len2 <= 0.0) return a;
  double t = std::clamp((p - a).dot(ab) / len2, 0.0, 1.0);
  return a + t * ab;
}

/// Euclidean distance from p to segment ab.
inline double distancePointSegment(const Vec2& p, const Vec2& a, const Vec2& b) {
  return (p - closestPointOnSegment(p, a, b)).norm();
}

/// True iff segments ab and cd share a point (touching counts).
inline bool segmentsIntersect(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  auto orient = [](const Vec2& p, const Vec2& q, const Vec2& r) { return cross(q - p, r - p); };
  auto onSeg = [](const Vec2& p, const Vec2& q, const Vec2& r) {
    return std::min(p.x(), q.x()) <= r.x() && r.x() <= std::max(p.x(), q.x()) &&
           std::min(p.y(), q.y()) <= r.y() && r.y() <= std::max(p.y(), q.y());
  };
  double d1 = orient(c, d, a), d2 = orient(c, d, b), d3 = orient(a, b, c), d4 = orient(a, b, d);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0)))
    return true;
  if (d1 == 0 && onSeg(c, d, a)) return true;
  if (d2 == 0 && onSeg(c, d, b)) return true;
  if (d3 == 0 && onSeg(a, b, c)) return true;
  if (d4 == 0 && onSeg(a, b, d)) return true;
  return false;
}

/// Distance between two segments (0 if they intersect).
inline double distanceSegmentSegment(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  if (segmentsIntersect(a, b, c, d)) return 0.0;
  return std::min({distancePointSegment(a, c, d), distancePointSegment(b, c, d),
                   distancePointSegment(c, a, b), distancePointSegment(d, a, b)});
}

/// Point-in-polygon test (even-odd rule) for a simple polygon.
inline bool pointInPolygon(const Vec2& p, const std::vector<Vec2>& poly) {
  bool inside = false;
  for (size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Vec2& a = poly[i];
    const Vec2& b = poly[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) &&
        p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
      inside = !inside;
  }
  return inside;
}

/// Signed area of a polygon (positive if counter-clockwise).
inline double polygonArea(const std::vector<Vec2>& poly) {
  double s = 0.0;
  for (size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) s += cross(poly[j], poly[i]);
  return 0.5 * s;
}

/// World point -> robot frame (x forward, y left).
inline Vec2 toRobotFrame(const Pose& pose, const Vec2& w) {
  double c = std::cos(pose.theta), s = std::sin(pose.theta);
  Vec2 d(w.x() - pose.x, w.y() - pose.y);
  return Vec2(c * d.x() + s * d.y(), -s * d.x() + c * d.y());
}

/// Robot frame point -> world.
inline Vec2 toWorldFrame(const Pose& pose, const Vec2& r) {
  double c = std::cos(pose.theta), s = std::sin(pose.theta);
  return Vec2(pose.x + c * r.x() - s * r.y(), pose.y + s * r.x() + c * r.y());
}

}  // namespace engine
