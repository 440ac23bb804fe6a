#include "engine/map/auto_landmarks.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <map>
#include <memory>
#include <string>

#include "engine/map/free_space.h"
#include "engine/map/grid_ops.h"
#include "engine/map/landmark_scheme.h"
#include "engine/map/number_text.h"

namespace engine {

namespace {

// Samples along a wall, metres apart (about).
constexpr double kSampleStep = 0.25;
// Coloured pieces nearer than this (metres) are neighbours and get different colours.
constexpr double kNeighbourGap = 0.4;
// Rooms' back walls longer than this are coloured over this length, centred.
constexpr double kMaxBackWall = 6.0;
// A stretch shorter than this is no back wall while a longer one is left.
constexpr double kMinBackWall = 1.0;

// Distance along the ray p + s u (|u| = 1) to the first wall, at most maxLen.
double rayToWalls(const std::vector<Wall>& walls, const Vec2& p, const Vec2& u, double maxLen) {
  double best = maxLen;
  for (const Wall& w : walls) {
    const Vec2 v = w.b - w.a;
    const double denom = cross(u, v);
    if (std::abs(denom) < 1e-12) continue;
    const Vec2 d = w.a - p;
    const double s = cross(d, v) / denom, t = cross(d, u) / denom;
    if (s > 1e-9 && t >= 0.0 && t <= 1.0) best = std::min(best, s);
  }
  return best;
}

// A run of wall samples on one side of a wall that all face the same place.
struct Stretch {
  int wall = 0;
  int side = 1;  // +1: the left of a -> b, -1: the right
  int place = 0;
  double t0 = 0.0, t1 = 0.0;  // metres from the wall's a
  double length() const { return t1 - t0; }
};

// A coloured interval of a wall; later marks paint over earlier ones.
struct Mark {
  int wall = 0;
  double t0 = 0.0, t1 = 0.0;
  int color = 0;
  Vec2 p0 = Vec2::Zero(), p1 = Vec2::Zero();
};

// A doorway: where two places meet.
struct Door {
  bool jambs = false;
  int a = 0, b = 0;                           // places
  Vec2 e1 = Vec2::Zero(), e2 = Vec2::Zero();  // its two ends (extreme boundary cells)
  Vec2 centre = Vec2::Zero();
};

// Joins walls that continue each other in a straight line from a shared end point, so that a
// wall split by earlier colours (or drawn in pieces) is one wall again: the stretches, back
// walls and posters then see the whole wall. The lower index keeps the joined wall.
void mergeStraightRuns(std::vector<Wall>& walls) {
  auto key = [](const Vec2& p) {
    return std::pair{std::llround(p.x() * 1e6), std::llround(p.y() * 1e6)};
  };
  for (bool changed = true; changed;) {
    changed = false;
    std::map<std::pair<long long, long long>, std::vector<size_t>> at;
    for (size_t i = 0; i < walls.size(); ++i) {
      at[key(walls[i].a)].push_back(i);
      at[key(walls[i].b)].push_back(i);
    }
    std::vector<char> gone(walls.size(), 0);
    for (const auto& [k, list] : at) {
      for (size_t x = 0; x < list.size() && !changed; ++x) {
        for (size_t y = x + 1; y < list.size() && !changed; ++y) {
          const size_t i = list[x], j = list[y];
          if (i == j || gone[i] || gone[j]) continue;
          Wall& wi = walls[i];
          const Wall& wj = walls[j];
          // The far ends, seen from the shared point.
          const bool iAtA = key(wi.a) == k, jAtA = key(wj.a) == k;
          const Vec2 p = iAtA ? wi.a : wi.b;
          const Vec2 fi = iAtA ? wi.b : wi.a, fj = jAtA ? wj.b : wj.a;
          const Vec2 di = fi - p, dj = fj - p;
          if (di.norm() == 0 || dj.norm() == 0) continue;
          if (std::abs(cross(di, dj)) > 1e-9 * di.norm() * dj.norm() || di.dot(dj) >= 0) continue;
          wi.a = fi;
          wi.b = fj;
          gone[j] = 1;
          changed = true;
        }
      }
      if (changed) break;
    }
    if (changed) {
      std::vector<Wall> kept;
      for (size_t i = 0; i < walls.size(); ++i)
        if (!gone[i]) kept.push_back(walls[i]);
      walls = std::move(kept);
    }
  }
}

class Colourer {
 public:
  Colourer(const Map& map, const AutoLandmarkConfig& c)
      : c_(c), map_(map), draw_(c.seed), picker_(c.colors, draw_) {
    for (Wall& w : map_.walls) w.color = 0;
    mergeStraightRuns(map_.walls);
  }
  AutoLandmarkResult run();

 private:
  void findPlaces();
  // The places' cores as seeds of `queue`; returns the number of places.
  int seedPlaces(std::vector<int>& queue);
  // The other free cells join the place of the nearest seed.
  void growPlaces(const std::vector<uint8_t>& blocked, std::vector<int>& queue);
  // Area, centre, typical width and corridor flag of each place.
  void measurePlaces(int places);
  void findDoors();
  void findStretches();
  void colourBackWalls();
  void colourJambs();
  void colourCorridorEnds();
  void colourPosters();
  Map build() const;

  Vec2 at(int wall, double t) const {
    const Wall& w = map_.walls[static_cast<size_t>(wall)];
    const double len = (w.b - w.a).norm();
    return len > 0 ? Vec2(w.a + (w.b - w.a) * (t / len)) : w.a;
  }
  double length(int wall) const {
    const Wall& w = map_.walls[static_cast<size_t>(wall)];
    return (w.b - w.a).norm();
  }
  // Colours of marks near the piece [t0, t1] of `wall`.
  std::vector<int> nearColours(int wall, double t0, double t1) const {
    std::vector<int> out;
    const Vec2 p0 = at(wall, t0), p1 = at(wall, t1);
    for (const Mark& m : marks_) {
      if (distanceSegmentSegment(p0, p1, m.p0, m.p1) <= kNeighbourGap) out.push_back(m.color);
    }
    return out;
  }
  void mark(int wall, double t0, double t1, int color) {
    t0 = std::clamp(t0, 0.0, length(wall));
    t1 = std::clamp(t1, 0.0, length(wall));
    if (t1 - t0 < 1e-6) return;
    marks_.push_back({wall, t0, t1, color, at(wall, t0), at(wall, t1)});
  }
  // Colours a piece in a colour none of its neighbours (or `avoid`) has; returns the colour.
  int paint(int wall, double t0, double t1, std::vector<int> avoid = {}) {
    for (int c : nearColours(wall, t0, t1)) avoid.push_back(c);
    const int color = picker_.pick(avoid);
    mark(wall, t0, t1, color);
    return color;
  }

  const AutoLandmarkConfig& c_;
  Map map_;
  Draw draw_;
  ColourPicker picker_;
  // The place grid: FreeSpace cells, place per cell (-1: not free or not connected to a goal).
  std::unique_ptr<FreeSpace> fs_;
  std::vector<int> placeOf_;
  std::vector<double> clearance2_;  // squared distance to the nearest blocked cell, cells²
  std::vector<AutoPlace> places_;
  std::vector<Door> doors_;
  std::vector<Stretch> stretches_;
  std::vector<Mark> marks_;
  AutoLandmarkResult out_;
};

void Colourer::findPlaces() {
  // Free cells: no wall passes through them; only those connected to a goal.
  fs_ = std::make_unique<FreeSpace>(map_, c_.resolution, 0.0);
  const int w = fs_->cols(), h = fs_->rows(), n = w * h;
  std::vector<uint8_t> blocked(static_cast<size_t>(n), 1);
  for (int cell : fs_->freeCells()) blocked[cell] = 0;
  clearance2_ = squaredDistance(blocked, w, h);
  std::vector<int> queue;
  const int places = seedPlaces(queue);
  growPlaces(blocked, queue);
  measurePlaces(places);
}

int Colourer::seedPlaces(std::vector<int>& queue) {
  const int w = fs_->cols(), h = fs_->rows(), n = w * h;
  // Cores: cells farther than half a doorway from every wall, so doorways cut them apart.
  const double cell = fs_->cellSize();
  const double half = c_.doorWidth / 2.0 / cell + 0.5;
  std::vector<uint8_t> core(static_cast<size_t>(n), 0);
  for (int c : fs_->freeCells()) core[c] = clearance2_[c] > half * half;
  std::vector<int> sizes;
  std::vector<int> coreOf = components(core, w, h, false, sizes);
  // Cores smaller than a 0.5 m square are bits of alcoves, not places.
  const int minCells = static_cast<int>(std::ceil(0.25 / (cell * cell)));
  std::vector<int> id(sizes.size(), -1);
  int places = 0;
  for (size_t k = 0; k < sizes.size(); ++k) {
    if (sizes[k] >= minCells) id[k] = places++;
  }
  placeOf_.assign(static_cast<size_t>(n), -1);
  for (int c : fs_->freeCells()) {
    if (coreOf[c] >= 0 && id[coreOf[c]] >= 0) {
      placeOf_[c] = id[coreOf[c]];
      queue.push_back(c);
    }
  }
  if (queue.empty() && !fs_->freeCells().empty()) {
    // No core at all (a small or narrow map): one place.
    places = 1;
    placeOf_[fs_->freeCells().front()] = 0;
    queue.push_back(fs_->freeCells().front());
  }
  return places;
}

void Colourer::growPlaces(const std::vector<uint8_t>& blocked, std::vector<int>& queue) {
  const int w = fs_->cols(), h = fs_->rows();
  // Every other free cell joins the nearest core (breadth first, in cell order).
  for (size_t q = 0; q < queue.size(); ++q) {
    const int c = queue[q], x = c % w, y = c / w;
    const int nb[4] = {x > 0 ? c - 1 : -1, x < w - 1 ? c + 1 : -1, y > 0 ? c - w : -1,
                       y < h - 1 ? c + w : -1};
    for (int m : nb) {
      if (m >= 0 && !blocked[m] && placeOf_[m] < 0) {
        placeOf_[m] = placeOf_[c];
        queue.push_back(m);
      }
    }
  }
}

void Colourer::measurePlaces(int places) {
  const int w = fs_->cols(), h = fs_->rows();
  const double cell = fs_->cellSize();
  places_.assign(static_cast<size_t>(places), AutoPlace{});
  std::vector<double> widest(static_cast<size_t>(places), 0.0);
  std::vector<int> count(static_cast<size_t>(places), 0);
  // The ridge of a place: cells whose clearance no neighbour exceeds (the centre line of a
  // corridor, the middle of a room); its median clearance is the place's typical half width,
  // which crossings (wider) do not change.
  std::vector<std::vector<double>> ridge(static_cast<size_t>(places));
  for (int c : fs_->freeCells()) {
    const int p = placeOf_[c];
    if (p < 0) continue;
    ++count[p];
    places_[p].centre += fs_->cellCenter(c);
    widest[p] = std::max(widest[p], clearance2_[c]);
    const int x = c % w, y = c / w;
    bool top = true;
    for (int dy = -1; dy <= 1 && top; ++dy) {
      for (int dx = -1; dx <= 1 && top; ++dx) {
        const int nx = x + dx, ny = y + dy;
        if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
        top = clearance2_[nx + ny * w] <= clearance2_[c];
      }
    }
    if (top) ridge[p].push_back(clearance2_[c]);
  }
  for (int p = 0; p < places; ++p) {
    AutoPlace& pl = places_[p];
    pl.area = count[p] * cell * cell;
    pl.centre /= std::max(count[p], 1);
    std::vector<double>& r = ridge[p];
    double typical = widest[p];
    if (!r.empty()) {
      std::nth_element(r.begin(), r.begin() + static_cast<long>(r.size() / 2), r.end());
      typical = r[r.size() / 2];
    }
    pl.width = 2.0 * (std::sqrt(typical) - 0.5) * cell;
    // A corridor: typically no wider than corridorWidth and at least 2.5 times as long as wide.
    pl.corridor = pl.width <= c_.corridorWidth && pl.area >= 2.5 * pl.width * pl.width;
  }
}

void Colourer::findDoors() {
  const int w = fs_->cols(), h = fs_->rows();
  // Boundary cells between two places, per pair of places.
  std::map<std::pair<int, int>, std::vector<int>> between;
  for (int c : fs_->freeCells()) {
    const int p = placeOf_[c];
    if (p < 0) continue;
    const int x = c % w, y = c / w;
    for (int m : {x < w - 1 ? c + 1 : -1, y < h - 1 ? c + w : -1}) {
      if (m < 0 || placeOf_[m] < 0 || placeOf_[m] == p) continue;
      auto& cells = between[{std::min(p, placeOf_[m]), std::max(p, placeOf_[m])}];
      cells.push_back(c);
      cells.push_back(m);
    }
  }
  for (auto& [pair, cells] : between) {
    std::sort(cells.begin(), cells.end());
    cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
    // Doorways: 8-connected groups of those cells.
    std::vector<char> done(cells.size(), 0);
    for (size_t s = 0; s < cells.size(); ++s) {
      if (done[s]) continue;
      std::vector<size_t> group = {s};
      done[s] = 1;
      for (size_t q = 0; q < group.size(); ++q) {
        const int c = cells[group[q]];
        for (size_t o = 0; o < cells.size(); ++o) {
          const int d = cells[o];
          if (!done[o] && std::abs(d % w - c % w) <= 1 && std::abs(d / w - c / w) <= 1) {
            done[o] = 1;
            group.push_back(o);
          }
        }
      }
      Door door;
      door.a = pair.first;
      door.b = pair.second;
      double far = -1.0;
      for (size_t i : group) {
        const Vec2 pi = fs_->cellCenter(cells[i]);
        door.centre += pi;
        for (size_t j : group) {
          const Vec2 pj = fs_->cellCenter(cells[j]);
          if ((pi - pj).squaredNorm() > far) {
            far = (pi - pj).squaredNorm();
            door.e1 = pi;
            door.e2 = pj;
          }
        }
      }
      door.centre /= static_cast<double>(group.size());
      if (std::sqrt(far) < 2.0 * fs_->cellSize()) continue;
      doors_.push_back(door);
      ++places_[door.a].doors;
      ++places_[door.b].doors;
    }
  }
}

void Colourer::findStretches() {
  const double cell = fs_->cellSize();
  const double reach = 2.2 * cell;
  for (int i = 0; i < static_cast<int>(map_.walls.size()); ++i) {
    const Wall& wall = map_.walls[static_cast<size_t>(i)];
    const double len = length(i);
    if (!(len > 0.0) || !wall.a.allFinite() || !wall.b.allFinite()) continue;
    // Walls near this one: a sample must not look through one of them (the other face of a
    // thick wall).
    std::vector<const Wall*> near;
    const Vec2 lo = wall.a.cwiseMin(wall.b) - Vec2(reach, reach);
    const Vec2 hi = wall.a.cwiseMax(wall.b) + Vec2(reach, reach);
    for (int j = 0; j < static_cast<int>(map_.walls.size()); ++j) {
      const Wall& o = map_.walls[static_cast<size_t>(j)];
      if (j == i || !o.a.allFinite() || !o.b.allFinite()) continue;
      const Vec2 olo = o.a.cwiseMin(o.b), ohi = o.a.cwiseMax(o.b);
      if (olo.x() <= hi.x() && olo.y() <= hi.y() && ohi.x() >= lo.x() && ohi.y() >= lo.y())
        near.push_back(&o);
    }
    const Vec2 d = (wall.b - wall.a) / len, nrm(-d.y(), d.x());
    const int samples = std::max(1, static_cast<int>(std::ceil(len / kSampleStep)));
    const double step = len / samples;
    for (int side : {1, -1}) {
      // The place just off the wall at each sample (the first free cell outwards).
      std::vector<int> facing(static_cast<size_t>(samples), -1);
      for (int k = 0; k < samples; ++k) {
        const Vec2 p = wall.a + d * ((k + 0.5) * step);
        for (double off : {0.6, 1.1, 1.6, 2.1}) {
          const Vec2 q = p + nrm * (side * off * cell);
          const Vec2 from = p + nrm * (side * 1e-6);
          if (std::any_of(near.begin(), near.end(),
                          [&](const Wall* o) { return segmentsIntersect(from, q, o->a, o->b); }))
            break;
          const int c = fs_->cellAt(q);
          if (c >= 0 && placeOf_[c] >= 0) {
            facing[k] = placeOf_[c];
            break;
          }
        }
      }
      for (int k = 0; k < samples;) {
        int e = k;
        while (e + 1 < samples && facing[e + 1] == facing[k]) ++e;
        if (facing[k] >= 0) stretches_.push_back({i, side, facing[k], k * step, (e + 1) * step});
        k = e + 1;
      }
    }
  }
}

// Back walls: each room's stretch farthest from its doors (the longest if it has none), in a
// colour unlike its neighbours' and unlike the rooms it has a door to.
void Colourer::colourBackWalls() {
  for (int p = 0; p < static_cast<int>(places_.size()); ++p) {
    AutoPlace& room = places_[p];
    if (room.corridor) continue;
    const Stretch* best = nullptr;
    double bestScore = -1.0;
    bool bestLong = false;
    for (const Stretch& s : stretches_) {
      if (s.place != p) continue;
      const Vec2 mid = at(s.wall, 0.5 * (s.t0 + s.t1));
      double score = s.length();
      bool any = false;
      double nearest = 1e300;
      for (const Door& d : doors_) {
        if (d.a != p && d.b != p) continue;
        any = true;
        nearest = std::min(nearest, (mid - d.centre).norm());
      }
      if (any) score = nearest;
      const bool isLong = s.length() >= kMinBackWall;
      if ((isLong && !bestLong) || (isLong == bestLong && score > bestScore)) {
        best = &s;
        bestScore = score;
        bestLong = isLong;
      }
    }
    if (!best) continue;
    std::vector<int> avoid;
    for (const Door& d : doors_) {
      if (d.a == p || d.b == p) avoid.push_back(places_[d.a == p ? d.b : d.a].backColor);
    }
    double t0 = best->t0, t1 = best->t1;
    if (t1 - t0 > kMaxBackWall) {
      const double mid = 0.5 * (t0 + t1);
      t0 = mid - kMaxBackWall / 2;
      t1 = mid + kMaxBackWall / 2;
    }
    room.backColor = paint(best->wall, t0, t1, avoid);
  }
}

// Jambs: a pair of distinct colours on the walls beside each door between a room and a
// corridor, along the door's line; both faces of a thick wall get the jamb's colour.
void Colourer::colourJambs() {
  std::vector<std::pair<int, int>> used;
  const double reach = 0.1 + 1.5 * fs_->cellSize();
  for (Door& door : doors_) {
    const AutoPlace& a = places_[door.a];
    const AutoPlace& b = places_[door.b];
    if (a.corridor == b.corridor) continue;
    const AutoPlace& room = a.corridor ? b : a;
    const Vec2 line = (door.e2 - door.e1).normalized();
    // The wall pieces of one jamb: walls along the door's line within reach of its end,
    // from the nearest point away from the door.
    struct Piece {
      int wall;
      double t0, t1;
    };
    auto jamb = [&](const Vec2& end) {
      std::vector<Piece> pieces;
      for (int i = 0; i < static_cast<int>(map_.walls.size()); ++i) {
        const Wall& w = map_.walls[static_cast<size_t>(i)];
        const double len = length(i);
        if (!(len > 0.0)) continue;
        const Vec2 d = (w.b - w.a) / len;
        if (std::abs(d.dot(line)) < 0.9 || distancePointSegment(end, w.a, w.b) > reach) continue;
        const double t = std::clamp((end - w.a).dot(d), 0.0, len);
        if ((door.centre - end).dot(d) > 0) {
          pieces.push_back({i, t - c_.jambLength, t});
        } else {
          pieces.push_back({i, t, t + c_.jambLength});
        }
      }
      return pieces;
    };
    const std::vector<Piece> left = jamb(door.e1), right = jamb(door.e2);
    if (left.empty() || right.empty()) continue;
    const auto [ca, cb] = picker_.jambPair({room.backColor}, used);
    for (const Piece& p : left) mark(p.wall, p.t0, p.t1, ca);
    for (const Piece& p : right) mark(p.wall, p.t0, p.t1, cb);
    door.jambs = true;
    ++out_.jambPairs;
  }
}

// Corridor ends: a stretch facing a corridor, about as long as the corridor is wide there, with
// a long free view in front of it and walls close on both sides just in front.
void Colourer::colourCorridorEnds() {
  for (const Stretch& s : stretches_) {
    if (!places_[s.place].corridor) continue;
    const double len = s.length();
    if (len < 0.8 || len > c_.corridorWidth + 0.6) continue;
    const Wall& w = map_.walls[static_cast<size_t>(s.wall)];
    const Vec2 d = (w.b - w.a).normalized(), nrm = Vec2(-d.y(), d.x()) * s.side;
    const Vec2 mid = at(s.wall, 0.5 * (s.t0 + s.t1));
    const double view = rayToWalls(map_.walls, mid + nrm * 0.02, nrm, 100.0);
    if (view < std::max(3.0, 2.0 * len)) continue;
    const Vec2 front = mid + nrm * 0.5;
    const double across =
        rayToWalls(map_.walls, front, d, 100.0) + rayToWalls(map_.walls, front, -d, 100.0);
    if (across > len + 0.6) continue;
    paint(s.wall, s.t0, s.t1);
    ++out_.corridorEnds;
  }
}

// Posters: a coloured piece somewhere on each plain part of a corridor wall longer than
// posterPlain.
void Colourer::colourPosters() {
  for (const Stretch& s : stretches_) {
    if (!places_[s.place].corridor) continue;
    // Plain parts of the stretch: the stretch minus the marks on its wall.
    std::vector<std::pair<double, double>> plain = {{s.t0, s.t1}};
    for (const Mark& m : marks_) {
      if (m.wall != s.wall) continue;
      std::vector<std::pair<double, double>> next;
      for (const auto& [a, b] : plain) {
        if (m.t1 <= a || m.t0 >= b) {
          next.push_back({a, b});
          continue;
        }
        if (m.t0 > a) next.push_back({a, m.t0});
        if (m.t1 < b) next.push_back({m.t1, b});
      }
      plain = std::move(next);
    }
    for (const auto& [a, b] : plain) {
      if (b - a <= c_.posterPlain) continue;
      // A place in quarters of a metre, 0.25 m from either end.
      const int slots = static_cast<int>(std::floor((b - a - 0.5 - c_.posterLength) / 0.25));
      const double t0 = a + 0.25 + 0.25 * draw_.between(0, std::max(slots, 0));
      paint(s.wall, t0, t0 + c_.posterLength);
      ++out_.posters;
    }
  }
}

Map Colourer::build() const {
  Map out = map_;
  out.walls.clear();
  for (int i = 0; i < static_cast<int>(map_.walls.size()); ++i) {
    const Wall& w = map_.walls[static_cast<size_t>(i)];
    const double len = length(i);
    std::vector<double> cuts = {0.0, len};
    for (const Mark& m : marks_) {
      if (m.wall == i) cuts.insert(cuts.end(), {m.t0, m.t1});
    }
    std::sort(cuts.begin(), cuts.end());
    cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
    size_t first = out.walls.size();
    for (size_t k = 0; k + 1 < cuts.size(); ++k) {
      const double a = cuts[k], b = cuts[k + 1];
      if (b - a < 1e-6) continue;
      int color = 0;
      for (const Mark& m : marks_) {
        if (m.wall == i && m.t0 <= a + 1e-9 && b <= m.t1 + 1e-9) color = m.color;
      }
      if (out.walls.size() > first && out.walls.back().color == color) {
        out.walls.back().b = k + 2 == cuts.size() ? w.b : at(i, b);
      } else {
        out.walls.push_back(
            {k == 0 ? w.a : at(i, a), k + 2 == cuts.size() ? w.b : at(i, b), color});
      }
    }
    if (out.walls.size() == first) out.walls.push_back(w);  // a degenerate wall stays as it was
  }
  return out;
}

AutoLandmarkResult Colourer::run() {
  findPlaces();
  findDoors();
  findStretches();
  colourBackWalls();
  colourJambs();
  colourCorridorEnds();
  colourPosters();
  out_.map = build();
  out_.places = places_;
  for (const Door& d : doors_) out_.doors.push_back({d.a, d.b, d.centre, d.jambs});
  for (const Wall& w : out_.map.walls) out_.coloredWalls += w.color != 0 ? 1 : 0;
  return out_;
}

std::string outside(const char* field, double v, double lo, double hi) {
  if (v >= lo && v <= hi) return "";
  return std::string(field) + ": " + formatShortest(v) + " is outside [" + formatShortest(lo) +
         ", " + formatShortest(hi) + "]";
}

}  // namespace

std::string validateAutoLandmarkConfig(const AutoLandmarkConfig& c, const Map& map) {
  const int paletteSize = static_cast<int>(map.palette.size());
  for (const std::string& e :
       {outside("colors", c.colors, 1, paletteSize),
        outside("jamb-length", c.jambLength, 0.25, 1.5),
        outside("door-width", c.doorWidth, 0.5, 3.0),
        outside("corridor-width", c.corridorWidth, 1.0, 5.0),
        outside("resolution", c.resolution, 0.02, 0.25),
        outside("poster-length", c.posterLength, 0.25, 3.0),
        outside("poster-plain", c.posterPlain, c.posterLength + 0.5, 100.0)}) {
    if (!e.empty()) return e;
  }
  return "";
}

AutoLandmarkResult autoLandmarks(const Map& map, const AutoLandmarkConfig& config) {
  assert(validateAutoLandmarkConfig(config, map).empty());
  return Colourer(map, config).run();
}

}  // namespace engine
