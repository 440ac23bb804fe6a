#include "engine/map/wall_extraction.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace engine {

namespace {

// Thinning shortens free ends by at most this many cells (Zhang-Suen on lines up to 2-3 thick).
constexpr int kRestoreSteps = 2;

// Offsets of the 8 neighbours P2..P9 of Zhang-Suen: N, NE, E, SE, S, SW, W, NW (row grows down).
constexpr int kDc[8] = {0, 1, 1, 1, 0, -1, -1, -1};
constexpr int kDr[8] = {-1, -1, 0, 1, 1, 1, 0, -1};

// m-adjacent neighbours of a set cell: 4-neighbours, and diagonal ones whose two shared
// 4-neighbours are both unset.
int neighbours(const BinaryImage& im, int cell, int out[8]) {
  const int c = cell % im.width, r = cell / im.width;
  int n = 0;
  for (int k = 0; k < 8; ++k) {
    const int nc = c + kDc[k], nr = r + kDr[k];
    if (!im.at(nc, nr)) continue;
    if (k % 2 == 1 && (im.at(c + kDc[k], r) || im.at(c, r + kDr[k]))) continue;
    out[n++] = nc + nr * im.width;
  }
  return n;
}

Vec2 cellPoint(const BinaryImage& im, int cell) {
  return Vec2(static_cast<double>(cell % im.width), static_cast<double>(cell / im.width));
}

double polylineLength(const BinaryImage& im, const std::vector<int>& line) {
  double len = 0.0;
  for (size_t i = 1; i < line.size(); ++i)
    len += (cellPoint(im, line[i]) - cellPoint(im, line[i - 1])).norm();
  return len;
}

// Drops branches that run from a junction to a free end and are shorter than `spurLength`.
void pruneSpurs(const BinaryImage& skel, std::vector<std::vector<int>>& lines, double spurLength) {
  int nb[8];
  auto degree = [&](int cell) { return neighbours(skel, cell, nb); };
  std::erase_if(lines, [&](const std::vector<int>& l) {
    const int d0 = degree(l.front()), d1 = degree(l.back());
    const bool spur = (d0 == 1 && d1 >= 3) || (d1 == 1 && d0 >= 3);
    return spur && polylineLength(skel, l) < spurLength;
  });
}

// Thinning eats up to a cell off the free ends of thick lines: walks the end `end` on along the
// direction from `inner` while the original raster stays set (at most `maxSteps` cells).
Vec2 restoreFreeEnd(const BinaryImage& original, const Vec2& end, const Vec2& inner, int maxSteps) {
  const Vec2 d = end - inner;
  if (d.norm() == 0.0) return end;
  const Vec2 step = d / d.norm();
  Vec2 out = end;
  for (int k = 1; k <= maxSteps; ++k) {
    const Vec2 q = end + step * k;
    if (!original.at(static_cast<int>(std::lround(q.x())), static_cast<int>(std::lround(q.y()))))
      break;
    out = q;
  }
  return out;
}

struct Piece {
  Vec2 a, b;
  bool alive = true;
};

// Joins pieces that meet end to end (within `joinDist`) and continue each other in a straight
// line (the joint within `tolerance` of the joined segment). Repeats until nothing changes.
void joinCollinear(std::vector<Piece>& pieces, double joinDist, double tolerance) {
  for (bool changed = true; changed;) {
    changed = false;
    // Endpoints bucketed on a grid of joinDist cells.
    std::unordered_map<int64_t, std::vector<std::pair<int, int>>> buckets;
    auto key = [&](const Vec2& p, int dx, int dy) {
      const int64_t x = static_cast<int64_t>(std::floor(p.x() / joinDist)) + dx;
      const int64_t y = static_cast<int64_t>(std::floor(p.y() / joinDist)) + dy;
      return (x << 32) ^ (y & 0xffffffff);
    };
    auto end = [&](int i, int e) -> Vec2& { return e == 0 ? pieces[i].a : pieces[i].b; };
    for (int i = 0; i < static_cast<int>(pieces.size()); ++i) {
      if (!pieces[i].alive) continue;
      for (int e = 0; e < 2; ++e) buckets[key(end(i, e), 0, 0)].push_back({i, e});
    }
    std::vector<char> touched(pieces.size(), 0);
    for (int i = 0; i < static_cast<int>(pieces.size()); ++i) {
      for (int e = 0; e < 2 && pieces[i].alive && !touched[i]; ++e) {
        const Vec2 joint = end(i, e), far = end(i, 1 - e);
        int best = -1, bestEnd = 0;
        double bestDev = tolerance;
        for (int dx = -1; dx <= 1; ++dx) {
          for (int dy = -1; dy <= 1; ++dy) {
            auto it = buckets.find(key(joint, dx, dy));
            if (it == buckets.end()) continue;
            for (auto [j, f] : it->second) {
              if (j == i || !pieces[j].alive || touched[j]) continue;
              if ((end(j, f) - joint).norm() > joinDist) continue;
              const Vec2 otherFar = end(j, 1 - f);
              const double len = (otherFar - far).norm();
              if (len < (far - joint).norm() || len < (otherFar - end(j, f)).norm()) continue;
              const double dev = std::max(distancePointSegment(joint, far, otherFar),
                                          distancePointSegment(end(j, f), far, otherFar));
              if (dev <= bestDev) {
                best = j;
                bestEnd = f;
                bestDev = dev;
              }
            }
          }
        }
        if (best < 0) continue;
        const Vec2 otherFar = end(best, 1 - bestEnd);
        pieces[i].a = far;
        pieces[i].b = otherFar;
        pieces[best].alive = false;
        touched[i] = touched[best] = 1;
        changed = true;
      }
    }
  }
}

}  // namespace

void thinZhangSuen(BinaryImage& im) {
  std::vector<int> set;
  for (int i = 0; i < im.width * im.height; ++i) {
    if (im.cells[i]) set.push_back(i);
  }
  std::vector<int> remove;
  for (bool changed = true; changed;) {
    changed = false;
    for (int step = 0; step < 2; ++step) {
      remove.clear();
      for (int cell : set) {
        const int c = cell % im.width, r = cell / im.width;
        bool p[8];
        int count = 0;
        for (int k = 0; k < 8; ++k) count += (p[k] = im.at(c + kDc[k], r + kDr[k]));
        int transitions = 0;
        for (int k = 0; k < 8; ++k) transitions += (!p[k] && p[(k + 1) % 8]);
        if (count < 2 || count > 6 || transitions != 1) continue;
        // P2=p[0] N, P4=p[2] E, P6=p[4] S, P8=p[6] W.
        const bool ok = step == 0 ? !(p[0] && p[2] && p[4]) && !(p[2] && p[4] && p[6])
                                  : !(p[0] && p[2] && p[6]) && !(p[0] && p[4] && p[6]);
        if (ok) remove.push_back(cell);
      }
      for (int cell : remove) im.cells[cell] = 0;
      if (!remove.empty()) {
        changed = true;
        std::erase_if(set, [&](int cell) { return im.cells[cell] == 0; });
      }
    }
  }
}

std::vector<std::vector<int>> traceSkeleton(const BinaryImage& im) {
  const int n = im.width * im.height;
  std::vector<uint8_t> degree(static_cast<size_t>(n), 0);
  std::vector<char> visited(static_cast<size_t>(n), 0);
  int nb[8];
  for (int i = 0; i < n; ++i) {
    if (im.cells[i]) degree[i] = static_cast<uint8_t>(neighbours(im, i, nb));
  }
  auto isNode = [&](int cell) { return degree[cell] != 2; };
  std::vector<std::vector<int>> lines;
  // Walks from `from` through `next` along degree-2 cells until a node (or back to the start).
  auto walk = [&](int from, int next) {
    std::vector<int> line = {from, next};
    int prev = from, cur = next;
    while (!isNode(cur) && cur != from) {
      visited[cur] = 1;
      int m[8];
      const int k = neighbours(im, cur, m);
      const int step = (k == 2 && m[0] == prev) ? m[1] : m[0];
      prev = cur;
      cur = step;
      line.push_back(cur);
    }
    lines.push_back(std::move(line));
  };
  for (int i = 0; i < n; ++i) {
    if (!im.cells[i] || !isNode(i)) continue;
    const int k = neighbours(im, i, nb);
    for (int e = 0; e < k; ++e) {
      const int q = nb[e];
      if (isNode(q)) {
        if (i < q) lines.push_back({i, q});
      } else if (!visited[q]) {
        walk(i, q);
      }
    }
  }
  // What is left are closed loops of degree-2 cells.
  for (int i = 0; i < n; ++i) {
    if (!im.cells[i] || isNode(i) || visited[i]) continue;
    visited[i] = 1;
    neighbours(im, i, nb);
    walk(i, nb[0]);
  }
  return lines;
}

std::vector<size_t> simplifyPolyline(const std::vector<Vec2>& pts, double tolerance) {
  if (pts.size() < 3) {
    std::vector<size_t> all(pts.size());
    for (size_t i = 0; i < pts.size(); ++i) all[i] = i;
    return all;
  }
  std::vector<char> keep(pts.size(), 0);
  keep.front() = keep.back() = 1;
  std::vector<std::pair<size_t, size_t>> stack = {{0, pts.size() - 1}};
  while (!stack.empty()) {
    const auto [lo, hi] = stack.back();
    stack.pop_back();
    double worst = -1.0;
    size_t at = lo;
    for (size_t i = lo + 1; i < hi; ++i) {
      const double d = distancePointSegment(pts[i], pts[lo], pts[hi]);
      if (d > worst) {
        worst = d;
        at = i;
      }
    }
    if (worst > tolerance) {
      keep[at] = 1;
      stack.push_back({lo, at});
      stack.push_back({at, hi});
    }
  }
  std::vector<size_t> out;
  for (size_t i = 0; i < pts.size(); ++i) {
    if (keep[i]) out.push_back(i);
  }
  return out;
}

std::vector<CellSegment> extractWallSegments(const BinaryImage& occupied,
                                             const WallExtractionConfig& config) {
  BinaryImage skel = occupied;
  thinZhangSuen(skel);
  std::vector<std::vector<int>> lines = traceSkeleton(skel);
  pruneSpurs(skel, lines, config.spurLength);
  std::vector<Piece> pieces;
  int nb[8];
  for (const std::vector<int>& line : lines) {
    std::vector<Vec2> pts;
    for (int cell : line) pts.push_back(cellPoint(skel, cell));
    // Free ends (skeleton degree 1) get back what thinning took; the direction comes from a
    // few cells inside so a one-cell kink at the end does not matter.
    const size_t back = std::min<size_t>(pts.size() - 1, 4);
    if (neighbours(skel, line.front(), nb) == 1)
      pts.front() = restoreFreeEnd(occupied, pts.front(), pts[back], kRestoreSteps);
    if (neighbours(skel, line.back(), nb) == 1)
      pts.back() = restoreFreeEnd(occupied, pts.back(), pts[pts.size() - 1 - back], kRestoreSteps);
    const std::vector<size_t> kept = simplifyPolyline(pts, config.tolerance);
    for (size_t k = 1; k < kept.size(); ++k) pieces.push_back({pts[kept[k - 1]], pts[kept[k]]});
  }
  // Pieces meet at shared cells or neighbouring ones (a diagonal step).
  joinCollinear(pieces, std::sqrt(2.0) + 1e-9, config.tolerance);
  std::vector<CellSegment> out;
  for (const Piece& p : pieces) {
    if (p.alive && (p.b - p.a).norm() >= config.minLength) out.push_back({p.a, p.b});
  }
  return out;
}

}  // namespace engine
