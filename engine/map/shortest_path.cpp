#include "engine/map/shortest_path.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

#include "engine/map/free_space.h"

namespace engine {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Vertices sit this much farther out than needed, so that the polygon sides between them and
// the straight runs along a wall pass the clearance test despite rounding.
constexpr double kMargin = 1e-6;

bool finite(const Vec2& p) { return std::isfinite(p.x()) && std::isfinite(p.y()); }

// Points along a region's boundary, at most `spacing` apart (the vertices included).
void boundaryPoints(const Region& r, double spacing, std::vector<Vec2>& out) {
  if (r.kind == Region::Kind::kDisc) {
    const double circumference = 2.0 * kPi * r.radius;
    const int n = std::max(16, static_cast<int>(std::ceil(circumference / spacing)));
    for (int i = 0; i < n; ++i) {
      const double a = 2.0 * kPi * i / n;
      out.push_back(r.center + r.radius * Vec2(std::cos(a), std::sin(a)));
    }
    return;
  }
  const std::size_t n = r.polygon.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = r.polygon[i];
    const Vec2& b = r.polygon[(i + 1) % n];
    const int parts = std::max(1, static_cast<int>(std::ceil((b - a).norm() / spacing)));
    for (int k = 0; k < parts; ++k) out.push_back(a + (b - a) * (static_cast<double>(k) / parts));
  }
}

}  // namespace

ShortestPaths::ShortestPaths(const Map& map, double radius, const ShortestPathConfig& config)
    : radius_(radius), goals_(map.goals) {
  for (const Wall& w : map.walls) {
    if (!finite(w.a) || !finite(w.b)) continue;
    walls_.push_back({w.a, w.b, w.a.cwiseMin(w.b), w.a.cwiseMax(w.b)});
  }
  for (const Region& g : goals_) boundaryPoints(g, std::max(1e-3, config.goalSpacing), targets_);
  std::erase_if(targets_, [&](const Vec2& t) { return !free(t); });

  // Polygon vertices around both ends of every wall, rotated with the wall so that two of them
  // lie on the wall's normals; only the free ones are kept.
  const int k = std::max(4, config.arcVertices / 4 * 4);
  const double reach = radius_ * (1.0 + kMargin) / std::cos(kPi / k);
  for (const Segment& s : walls_) {
    const Vec2 d = s.b - s.a;
    const double phi = d.squaredNorm() > 0.0 ? std::atan2(d.y(), d.x()) : 0.0;
    for (const Vec2& end : {s.a, s.b})
      for (int j = 0; j < k; ++j) {
        auto at = [&](int i) {
          const double a = phi + 2.0 * kPi * i / k;
          return Vec2(end + reach * Vec2(std::cos(a), std::sin(a)));
        };
        const Vec2 v = at(j);
        if (!free(v)) continue;
        vertices_.push_back(v);
        neighbours_.emplace_back(at(j - 1), at(j + 1));
      }
  }

  // Dijkstra from the goals over the (dense, implicit) visibility graph.
  const std::size_t n = vertices_.size();
  dist_.assign(n, kInf);
  for (std::size_t i = 0; i < n; ++i) dist_[i] = straightToGoal(vertices_[i], i);
  std::vector<char> done(n, 0);
  for (;;) {
    std::size_t u = n;
    for (std::size_t i = 0; i < n; ++i)
      if (!done[i] && dist_[i] < kInf && (u == n || dist_[i] < dist_[u])) u = i;
    if (u == n) break;
    done[u] = 1;
    for (std::size_t v = 0; v < n; ++v) {
      if (done[v]) continue;
      const Vec2 d = vertices_[v] - vertices_[u];
      const double via = dist_[u] + d.norm();
      if (via < dist_[v] && supports(u, d) && supports(v, d) && clear(vertices_[u], vertices_[v]))
        dist_[v] = via;
    }
  }
}

bool ShortestPaths::free(const Vec2& p) const {
  for (const Segment& s : walls_)
    if (distancePointSegment(p, s.a, s.b) < radius_) return false;
  return true;
}

bool ShortestPaths::clear(const Vec2& a, const Vec2& b) const {
  const Vec2 lo = a.cwiseMin(b).array() - radius_;
  const Vec2 hi = a.cwiseMax(b).array() + radius_;
  for (const Segment& s : walls_) {
    if (s.hi.x() < lo.x() || s.lo.x() > hi.x() || s.hi.y() < lo.y() || s.lo.y() > hi.y()) continue;
    if (distanceSegmentSegment(a, b, s.a, s.b) < radius_) return false;
  }
  return true;
}

bool ShortestPaths::supports(std::size_t i, const Vec2& d) const {
  // Relative tolerance: the neighbours of a vertex whose line runs along a polygon side are
  // collinear with it up to rounding.
  const double eps = 1e-9 * d.norm();
  const double s1 = cross(d, neighbours_[i].first - vertices_[i]);
  const double s2 = cross(d, neighbours_[i].second - vertices_[i]);
  return !((s1 > eps && s2 < -eps) || (s1 < -eps && s2 > eps));
}

double ShortestPaths::straightToGoal(const Vec2& p, std::size_t vertex) const {
  for (const Region& g : goals_)
    if (g.contains(p)) return 0.0;
  double best = kInf;
  for (const Vec2& t : targets_) {
    const double d = (t - p).norm();
    if (d < best && (vertex == kNoVertex || supports(vertex, t - p)) && clear(p, t)) best = d;
  }
  return best;
}

double ShortestPaths::toGoal(const Vec2& p) const {
  if (!finite(p) || !free(p)) return kInf;
  double best = straightToGoal(p);
  for (std::size_t i = 0; i < vertices_.size(); ++i) {
    const Vec2 d = vertices_[i] - p;
    const double via = d.norm() + dist_[i];
    if (via < best && supports(i, d) && clear(p, vertices_[i])) best = via;
  }
  return best;
}

EpisodeCap episodeCap(const Map& map, const EpisodeCapConfig& config) {
  assert(config.factor > 0.0 && config.forward > 0.0 && config.probe > 0.0);
  const double radius = map.robot.radius;
  const FreeSpace free(map, config.probe, radius);
  const ShortestPaths paths(map, radius);
  EpisodeCap cap;
  for (int cell : free.freeCells()) {
    const double d = paths.toGoal(free.cellCenter(cell));
    if (std::isfinite(d)) cap.longestPath = std::max(cap.longestPath, d);
  }
  if (!free.freeCells().empty())
    cap.maxSteps = static_cast<int>(std::ceil(config.factor * cap.longestPath / config.forward));
  return cap;
}

}  // namespace engine
