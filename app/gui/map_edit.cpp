#include "app/gui/map_edit.h"

#include <algorithm>
#include <limits>

namespace gui {

namespace {

std::vector<int>& listOf(Selection& s, ElementKind k) {
  switch (k) {
    case ElementKind::kWall: return s.walls;
    case ElementKind::kLandmark: return s.landmarks;
    case ElementKind::kStart: return s.starts;
    case ElementKind::kGoal: return s.goals;
  }
  return s.walls;
}

const std::vector<int>& listOf(const Selection& s, ElementKind k) {
  return listOf(const_cast<Selection&>(s), k);
}

void insertSorted(std::vector<int>& v, int x) {
  auto it = std::lower_bound(v.begin(), v.end(), x);
  if (it == v.end() || *it != x) v.insert(it, x);
}

bool inBox(const Vec2& p, const Vec2& lo, const Vec2& hi) {
  return p.x() >= lo.x() && p.x() <= hi.x() && p.y() >= lo.y() && p.y() <= hi.y();
}

bool regionInBox(const engine::Region& r, const Vec2& lo, const Vec2& hi) {
  if (r.kind == engine::Region::Kind::kDisc)
    return inBox(r.center - Vec2::Constant(r.radius), lo, hi) &&
           inBox(r.center + Vec2::Constant(r.radius), lo, hi);
  if (r.polygon.empty()) return false;
  return std::all_of(r.polygon.begin(), r.polygon.end(),
                     [&](const Vec2& p) { return inBox(p, lo, hi); });
}

// Removes the elements at the (sorted) indices from v.
template <typename T>
void eraseIndices(std::vector<T>& v, const std::vector<int>& idx) {
  for (auto it = idx.rbegin(); it != idx.rend(); ++it)
    if (*it >= 0 && *it < static_cast<int>(v.size())) v.erase(v.begin() + *it);
}

void moveRegion(engine::Region& r, const Vec2& d) {
  r.center += d;
  for (Vec2& p : r.polygon) p += d;
}

}  // namespace

bool Selection::contains(const ElementRef& e) const {
  const std::vector<int>& v = listOf(*this, e.kind);
  return std::binary_search(v.begin(), v.end(), e.index);
}

void Selection::add(const ElementRef& e) { insertSorted(listOf(*this, e.kind), e.index); }

void Selection::toggle(const ElementRef& e) {
  std::vector<int>& v = listOf(*this, e.kind);
  auto it = std::lower_bound(v.begin(), v.end(), e.index);
  if (it != v.end() && *it == e.index)
    v.erase(it);
  else
    v.insert(it, e.index);
}

void Selection::merge(const Selection& other) {
  for (ElementKind k : {ElementKind::kWall, ElementKind::kLandmark, ElementKind::kStart,
                        ElementKind::kGoal})
    for (int i : listOf(other, k)) insertSorted(listOf(*this, k), i);
}

void Selection::clamp(const engine::Map& map) {
  auto cut = [](std::vector<int>& v, size_t n) {
    v.erase(std::remove_if(v.begin(), v.end(),
                           [n](int i) { return i < 0 || i >= static_cast<int>(n); }),
            v.end());
  };
  cut(walls, map.walls.size());
  cut(landmarks, map.landmarks.size());
  cut(starts, map.starts.size());
  cut(goals, map.goals.size());
}

std::optional<ElementRef> pickElement(const engine::Map& map, const Vec2& p, double tolerance) {
  // Landmarks are small targets on top of walls: they win within the tolerance.
  double best = tolerance;
  std::optional<ElementRef> hit;
  for (size_t i = 0; i < map.landmarks.size(); ++i) {
    double d = (map.landmarks[i].pos - p).norm();
    if (d <= best) {
      best = d;
      hit = ElementRef{ElementKind::kLandmark, static_cast<int>(i)};
    }
  }
  if (hit) return hit;
  best = tolerance;
  for (size_t i = 0; i < map.walls.size(); ++i) {
    double d = engine::distancePointSegment(p, map.walls[i].a, map.walls[i].b);
    if (d <= best) {
      best = d;
      hit = ElementRef{ElementKind::kWall, static_cast<int>(i)};
    }
  }
  if (hit) return hit;
  for (size_t i = map.goals.size(); i-- > 0;)
    if (map.goals[i].contains(p)) return ElementRef{ElementKind::kGoal, static_cast<int>(i)};
  for (size_t i = map.starts.size(); i-- > 0;)
    if (map.starts[i].contains(p)) return ElementRef{ElementKind::kStart, static_cast<int>(i)};
  return std::nullopt;
}

Selection boxSelect(const engine::Map& map, const Vec2& a, const Vec2& b) {
  Vec2 lo = a.cwiseMin(b), hi = a.cwiseMax(b);
  Selection s;
  for (size_t i = 0; i < map.walls.size(); ++i)
    if (inBox(map.walls[i].a, lo, hi) && inBox(map.walls[i].b, lo, hi))
      s.walls.push_back(static_cast<int>(i));
  for (size_t i = 0; i < map.landmarks.size(); ++i)
    if (inBox(map.landmarks[i].pos, lo, hi)) s.landmarks.push_back(static_cast<int>(i));
  for (size_t i = 0; i < map.starts.size(); ++i)
    if (regionInBox(map.starts[i], lo, hi)) s.starts.push_back(static_cast<int>(i));
  for (size_t i = 0; i < map.goals.size(); ++i)
    if (regionInBox(map.goals[i], lo, hi)) s.goals.push_back(static_cast<int>(i));
  return s;
}

bool deleteSelection(engine::Map& map, const Selection& sel) {
  if (sel.empty()) return false;
  eraseIndices(map.walls, sel.walls);
  eraseIndices(map.landmarks, sel.landmarks);
  eraseIndices(map.starts, sel.starts);
  eraseIndices(map.goals, sel.goals);
  return true;
}

bool moveSelection(engine::Map& map, const Selection& sel, const Vec2& delta) {
  if (sel.empty()) return false;
  auto valid = [](int i, size_t n) { return i >= 0 && i < static_cast<int>(n); };
  for (int i : sel.walls)
    if (valid(i, map.walls.size())) {
      map.walls[static_cast<size_t>(i)].a += delta;
      map.walls[static_cast<size_t>(i)].b += delta;
    }
  for (int i : sel.landmarks)
    if (valid(i, map.landmarks.size())) map.landmarks[static_cast<size_t>(i)].pos += delta;
  for (int i : sel.starts)
    if (valid(i, map.starts.size())) moveRegion(map.starts[static_cast<size_t>(i)], delta);
  for (int i : sel.goals)
    if (valid(i, map.goals.size())) moveRegion(map.goals[static_cast<size_t>(i)], delta);
  return true;
}

std::optional<DoorCut> planDoor(const engine::Map& map, const Vec2& p, double width,
                                double tolerance) {
  int best = -1;
  double bestDist = tolerance;
  for (size_t i = 0; i < map.walls.size(); ++i) {
    double d = engine::distancePointSegment(p, map.walls[i].a, map.walls[i].b);
    if (d <= bestDist) {
      bestDist = d;
      best = static_cast<int>(i);
    }
  }
  if (best < 0) return std::nullopt;
  const engine::Wall& w = map.walls[static_cast<size_t>(best)];
  Vec2 dir = w.b - w.a;
  double len = dir.norm();
  if (!(len > width)) return std::nullopt;
  dir /= len;
  // Centre of the gap along the wall, kept so that the whole gap lies on the wall.
  double t = std::clamp((p - w.a).dot(dir), 0.5 * width, len - 0.5 * width);
  DoorCut cut;
  cut.wall = best;
  cut.from = w.a + (t - 0.5 * width) * dir;
  cut.to = w.a + (t + 0.5 * width) * dir;
  return cut;
}

bool cutDoor(engine::Map& map, const DoorCut& cut, double minPiece) {
  if (cut.wall < 0 || cut.wall >= static_cast<int>(map.walls.size())) return false;
  engine::Wall w = map.walls[static_cast<size_t>(cut.wall)];
  map.walls.erase(map.walls.begin() + cut.wall);
  std::vector<engine::Wall> pieces;
  if ((cut.from - w.a).norm() >= minPiece) pieces.push_back({w.a, cut.from, w.color});
  if ((w.b - cut.to).norm() >= minPiece) pieces.push_back({cut.to, w.b, w.color});
  map.walls.insert(map.walls.begin() + cut.wall, pieces.begin(), pieces.end());
  return true;
}

int nextLandmarkId(const engine::Map& map) {
  std::vector<int> ids;
  for (const engine::PointLandmark& l : map.landmarks) ids.push_back(l.id);
  std::sort(ids.begin(), ids.end());
  int id = 1;
  for (int x : ids)
    if (x == id) ++id;
  return id;
}

std::optional<Vec2> nearestEndpoint(const engine::Map& map, const Vec2& p, double tolerance) {
  double best = tolerance;
  std::optional<Vec2> hit;
  for (const engine::Wall& w : map.walls)
    for (const Vec2& e : {w.a, w.b}) {
      double d = (e - p).norm();
      if (d <= best) {
        best = d;
        hit = e;
      }
    }
  return hit;
}

bool moveEndpoint(engine::Map& map, const Vec2& from, const Vec2& to) {
  bool moved = false;
  for (engine::Wall& w : map.walls) {
    if ((w.a - from).norm() <= 1e-9) {
      w.a = to;
      moved = true;
    }
    if ((w.b - from).norm() <= 1e-9) {
      w.b = to;
      moved = true;
    }
  }
  return moved;
}

}  // namespace gui
