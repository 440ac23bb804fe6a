#include "engine/map/generator.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdio>
#include <utility>

#include "base/random.h"
#include "engine/map/landmark_scheme.h"

namespace engine {
namespace {

// Every length is a whole number of quarter metres: coordinates are exact in binary and the
// JSON holds short numbers.
constexpr int kQ = 4;

int quarters(double metres) { return static_cast<int>(std::lround(metres * kQ)); }
double metres(int q) { return static_cast<double>(q) / kQ; }

// Room and band sizes that hold a door with its jambs and 0.25 m to either corner.
int doorMargin(const GeneratorConfig& c) {
  return 1 + quarters(c.jambLength) + (quarters(c.doorWidth) + 1) / 2;
}
int minRoomWidth(const GeneratorConfig& c) { return std::max(quarters(3.0), 2 * doorMargin(c)); }
int minBandDepth(const GeneratorConfig& c) { return std::max(quarters(3.5), 2 * doorMargin(c)); }

// `total` in `parts` lengths as equal as they go (the remainder to the first ones), then each
// boundary between two of them moved by a draw in [-maxShift, maxShift], kept only where both
// lengths beside it stay at least `least`.
std::vector<int> splitWithShifts(Draw& draw, int total, int parts, int maxShift, int least) {
  std::vector<int> len(static_cast<size_t>(parts), total / parts);
  for (int i = 0; i < total % parts; ++i) ++len[static_cast<size_t>(i)];
  for (int k = 0; k + 1 < parts; ++k) {
    const int shift = draw.between(-maxShift, maxShift);
    int& before = len[static_cast<size_t>(k)];
    int& after = len[static_cast<size_t>(k + 1)];
    if (before + shift >= least && after - shift >= least) {
      before += shift;
      after -= shift;
    }
  }
  return len;
}

// Corridors along x and y as the config asks, or by floor size.
int corridorsAlongX(const GeneratorConfig& c) {
  return c.corridors > 0 ? c.corridors
                         : std::max(1, static_cast<int>(std::lround((c.height - 5.0) / 9.0)));
}
int corridorsAlongY(const GeneratorConfig& c) {
  return c.crossCorridors > 0 ? c.crossCorridors
                              : std::max(1, static_cast<int>(std::lround((c.width - 10.0) / 15.0)));
}

// A straight wall line along +x or +y with doorways and coloured stretches, split into pieces
// at the end. s runs along the line from its start, in quarters.
struct WallRun {
  int x = 0, y = 0;
  bool alongX = true;
  int length = 0;
  struct Span {
    int s0 = 0, s1 = 0, color = 0;
  };
  std::vector<Span> gaps;
  std::vector<Span> marks;  // later marks paint over earlier ones

  // The pieces: colour per stretch, gaps left out, equal neighbours merged.
  std::vector<Span> pieces() const {
    std::vector<int> cuts = {0, length};
    for (const Span& g : gaps) cuts.insert(cuts.end(), {g.s0, g.s1});
    for (const Span& m : marks) cuts.insert(cuts.end(), {m.s0, m.s1});
    std::sort(cuts.begin(), cuts.end());
    cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
    std::vector<Span> out;
    for (size_t i = 0; i + 1 < cuts.size(); ++i) {
      const int a = cuts[i], b = cuts[i + 1];
      bool gap = false;
      for (const Span& g : gaps) gap = gap || (g.s0 <= a && b <= g.s1);
      if (gap) continue;
      int color = 0;
      for (const Span& m : marks)
        if (m.s0 <= a && b <= m.s1) color = m.color;
      if (!out.empty() && out.back().s1 == a && out.back().color == color) {
        out.back().s1 = b;
      } else {
        out.push_back({a, b, color});
      }
    }
    return out;
  }
  // Colours of the marks touching [s0, s1) at either end (the neighbours a new mark would have).
  std::vector<int> neighbours(int s0, int s1) const {
    std::vector<int> c;
    for (const Span& p : pieces())
      if (p.color != 0 && (p.s1 == s0 || p.s0 == s1 || (p.s0 < s1 && s0 < p.s1)))
        c.push_back(p.color);
    return c;
  }
  Vec2 at(int s) const {
    return alongX ? Vec2(metres(x + s), metres(y)) : Vec2(metres(x), metres(y + s));
  }
};

WallRun makeRun(int x, int y, bool alongX, int length) {
  WallRun r;
  r.x = x;
  r.y = y;
  r.alongX = alongX;
  r.length = length;
  return r;
}

// A band of rooms between two horizontal walls (outer wall or corridor wall).
struct Band {
  int y0 = 0, y1 = 0;
  bool corridorBelow = false;
  bool corridorAbove = false;
};

struct Room {
  int x0 = 0, x1 = 0;
  int band = 0;
  int leftCross = -1, rightCross = -1;  // cross corridor beside the room, -1: outer wall/room
  bool doorOnCross = false;  // main door on a cross corridor wall, else on a corridor wall
  bool doorBelow = false;    // horizontal door: on the lower wall
  bool doorLeft = false;     // door on a cross corridor: on the left side
  int doorAt = 0;            // door centre along its wall (x or y), quarters
  bool backBelow = false;    // back wall: the lower horizontal wall
  int backColor = 0;
};

struct CrossCorridor {
  int x0 = 0, x1 = 0;
  std::vector<bool> cuts;  // per band: the corridor runs through it
};

// A stretch of a band between two cross corridors (-1: the floor's end), in quarter metres.
struct RoomStretch {
  int band, x0, x1, left, right;
};

class Builder {
 public:
  explicit Builder(const GeneratorConfig& c)
      : c_(c),
        draw_(c.seed),
        colour_(c.seed ^ 0x9e3779b97f4a7c15ULL),
        W_(quarters(c.width)),
        H_(quarters(c.height)) {}

  GeneratedMap build();

 private:
  int door() const { return quarters(c_.doorWidth); }
  int jamb() const { return quarters(c_.jambLength); }
  int cw() const { return quarters(c_.corridorWidth); }
  int bands() const { return static_cast<int>(bands_.size()); }

  void layCorridors();
  void layCrossCorridors();
  void layRooms();
  // The stretches of each band between the cross corridors that cut it.
  std::vector<RoomStretch> roomStretches() const;
  // Rooms per stretch: `rooms` shared by length (largest remainders), else one per 4.5 m.
  std::vector<int> roomCounts(const std::vector<RoomStretch>& stretches) const;
  // Cuts a stretch into `n` rooms, each inner cut moved by up to a metre where room widths allow.
  void cutStretch(const RoomStretch& s, int n);
  void placeDoors();
  void buildRuns();
  void colourBackWalls();
  void colourJambs();
  void colourCorridorEnds();
  void colourSideStretches();
  void colourPosters();
  void addLandmarks(Map& map);
  void addGoal(GeneratedMap& out);
  int pick(const std::vector<int>& avoid);
  void markColoured(WallRun& run, int s0, int s1, std::vector<int> avoid = {});
  WallRun& horizontalWall(int band, bool below);
  WallRun& crossWall(int cross, int band, bool left);
  std::vector<WallRun*> allRuns();

  const GeneratorConfig& c_;
  // Two streams: the layout (corridors, rooms, doors, goal, landmark places) and the colours,
  // so that floors of one seed and size differ only in their colours along density, colours
  // and jambs.
  Draw draw_;
  Draw colour_;
  int W_, H_;
  std::vector<std::pair<int, int>> corridors_;  // y extents, bottom to top
  std::vector<Band> bands_;
  std::vector<CrossCorridor> cross_;
  std::vector<Room> rooms_;
  ColourPicker picker_{c_.colors, colour_};
  WallRun south_, east_, north_, west_;
  std::vector<WallRun> corridorWalls_;  // corridor k: [2k] lower wall, [2k + 1] upper wall
  std::vector<WallRun> crossWalls_;     // per (cross, band) cut: left wall, right wall
  std::vector<int> crossIndex_;         // cross * bands + band -> index of its left wall
  std::vector<WallRun> partitions_;     // between rooms i and i + 1 of partitionLeft_[k]
  std::vector<int> partitionLeft_;
  std::vector<GeneratedDoor> doors_;
};

// Corridors along x split the height into bands of rooms at least minBandDepth() deep; each
// corridor moves by up to 0.5 m so that floors of one size differ.
void Builder::layCorridors() {
  const int nh = corridorsAlongX(c_);
  const int depth = H_ - nh * cw();
  const std::vector<int> d = splitWithShifts(draw_, depth, nh + 1, 2, minBandDepth(c_));
  int y = 0;
  for (int b = 0; b <= nh; ++b) {
    Band band;
    band.y0 = y;
    band.y1 = y + d[static_cast<size_t>(b)];
    band.corridorBelow = b > 0;
    band.corridorAbove = b < nh;
    bands_.push_back(band);
    y = band.y1;
    if (b < nh) {
      corridors_.push_back({y, y + cw()});
      y += cw();
    }
  }
  assert(y == H_);
}

// Corridors along y spread over the width (moved by up to 1 m). The first joins every corridor
// along x, so the corridor system is connected; with a single corridor along x it leaves it to
// one side, as in the shipped office. The others cut each inner band with chance 0.7 (at least
// one) and reach an outer wall with chance 0.3.
void Builder::layCrossCorridors() {
  const int nv = corridorsAlongY(c_);
  const int nb = bands();
  const int free = W_ - nv * cw();
  const std::vector<int> gap = splitWithShifts(draw_, free, nv + 1, 4, minRoomWidth(c_));
  int x = 0;
  for (int k = 0; k < nv; ++k) {
    x += gap[static_cast<size_t>(k)];
    CrossCorridor cc;
    cc.x0 = x;
    cc.x1 = x + cw();
    x = cc.x1;
    cc.cuts.assign(static_cast<size_t>(nb), false);
    if (nb == 2) {
      const int side = draw_.between(0, k == 0 ? 1 : 2);  // 0 south, 1 north, 2 both
      cc.cuts[0] = side != 1;
      cc.cuts[1] = side != 0;
    } else {
      bool any = false;
      for (int b = 1; b + 1 < nb; ++b) {
        const bool cut = k == 0 || draw_.chance(0.7);
        cc.cuts[static_cast<size_t>(b)] = cut;
        any = any || cut;
      }
      if (!any) cc.cuts[static_cast<size_t>(draw_.between(1, nb - 2))] = true;
      cc.cuts[0] = draw_.chance(0.3);
      cc.cuts[static_cast<size_t>(nb - 1)] = draw_.chance(0.3);
    }
    cross_.push_back(cc);
  }
}

// Each band is cut into stretches by the cross corridors through it, each stretch into rooms:
// `rooms` shared out by stretch length (at least one per stretch, at most one per minimum room
// width), or one per 4.5 m; widths vary by up to 1 m.
void Builder::layRooms() {
  const std::vector<RoomStretch> stretches = roomStretches();
  const std::vector<int> count = roomCounts(stretches);
  for (size_t i = 0; i < stretches.size(); ++i) cutStretch(stretches[i], count[i]);
}

std::vector<RoomStretch> Builder::roomStretches() const {
  std::vector<RoomStretch> stretches;
  for (int b = 0; b < bands(); ++b) {
    int x = 0, left = -1;
    for (int k = 0; k <= static_cast<int>(cross_.size()); ++k) {
      const bool end = k == static_cast<int>(cross_.size());
      if (!end && !cross_[static_cast<size_t>(k)].cuts[static_cast<size_t>(b)]) continue;
      const int x1 = end ? W_ : cross_[static_cast<size_t>(k)].x0;
      stretches.push_back({b, x, x1, left, end ? -1 : k});
      if (!end) {
        x = cross_[static_cast<size_t>(k)].x1;
        left = k;
      }
    }
  }
  return stretches;
}

std::vector<int> Builder::roomCounts(const std::vector<RoomStretch>& stretches) const {
  const int minW = minRoomWidth(c_);
  int total = 0;
  for (const RoomStretch& s : stretches) total += s.x1 - s.x0;
  std::vector<int> count(stretches.size());
  std::vector<double> rest(stretches.size());
  int made = 0;
  for (size_t i = 0; i < stretches.size(); ++i) {
    const int len = stretches[i].x1 - stretches[i].x0;
    const int cap = std::max(1, len / minW);
    const double ideal = c_.rooms > 0 ? static_cast<double>(c_.rooms) * len / total
                                      : static_cast<double>(len) / quarters(4.5);
    const int n =
        c_.rooms > 0 ? static_cast<int>(std::floor(ideal)) : static_cast<int>(std::lround(ideal));
    count[i] = std::clamp(n, 1, cap);
    rest[i] = ideal - count[i];
    made += count[i];
  }
  // Largest remainders first (lowest index on ties) until `rooms` are placed or nothing fits.
  while (c_.rooms > 0 && made < c_.rooms) {
    int best = -1;
    for (size_t i = 0; i < stretches.size(); ++i) {
      const int cap = std::max(1, (stretches[i].x1 - stretches[i].x0) / minW);
      if (count[i] < cap && (best < 0 || rest[i] > rest[static_cast<size_t>(best)])) {
        best = static_cast<int>(i);
      }
    }
    if (best < 0) break;
    ++count[static_cast<size_t>(best)];
    rest[static_cast<size_t>(best)] -= 1.0;
    ++made;
  }
  return count;
}

void Builder::cutStretch(const RoomStretch& s, int n) {
  const int minW = minRoomWidth(c_);
  const int len = s.x1 - s.x0;
  std::vector<int> cut(static_cast<size_t>(n + 1));
  for (int j = 0; j <= n; ++j) cut[static_cast<size_t>(j)] = s.x0 + len * j / n;
  for (int j = 1; j < n; ++j) {
    const int shift = draw_.between(-4, 4);
    const int moved = cut[static_cast<size_t>(j)] + shift;
    if (moved - cut[static_cast<size_t>(j - 1)] >= minW &&
        cut[static_cast<size_t>(j + 1)] - moved >= minW)
      cut[static_cast<size_t>(j)] = moved;
  }
  for (int j = 0; j < n; ++j) {
    Room r;
    r.x0 = cut[static_cast<size_t>(j)];
    r.x1 = cut[static_cast<size_t>(j + 1)];
    r.band = s.band;
    r.leftCross = j == 0 ? s.left : -1;
    r.rightCross = j == n - 1 ? s.right : -1;
    rooms_.push_back(r);
  }
}

// Main doors: on a corridor wall, or (chance 0.35 for rooms beside a cross corridor) on the
// cross corridor's wall; the back wall is the horizontal wall away from the door.
void Builder::placeDoors() {
  const int m = doorMargin(c_);
  for (Room& r : rooms_) {
    const Band& b = bands_[static_cast<size_t>(r.band)];
    const bool crossSide = r.leftCross >= 0 || r.rightCross >= 0;
    if (crossSide && draw_.chance(0.35)) {
      r.doorOnCross = true;
      r.doorLeft = r.leftCross >= 0 && (r.rightCross < 0 || draw_.chance(0.5));
      r.doorAt = draw_.between(b.y0 + m, b.y1 - m);
    } else {
      r.doorBelow = b.corridorBelow && (!b.corridorAbove || draw_.chance(0.5));
      r.doorAt = draw_.between(r.x0 + m, r.x1 - m);
    }
    if (!b.corridorBelow) {
      r.backBelow = true;
    } else if (!b.corridorAbove) {
      r.backBelow = false;
    } else {
      r.backBelow = r.doorOnCross ? draw_.chance(0.5) : !r.doorBelow;
    }
  }
}

WallRun& Builder::horizontalWall(int band, bool below) {
  if (below) {
    return band == 0 ? south_ : corridorWalls_[static_cast<size_t>(2 * (band - 1) + 1)];
  }
  return band == bands() - 1 ? north_ : corridorWalls_[static_cast<size_t>(2 * band)];
}

WallRun& Builder::crossWall(int cross, int band, bool left) {
  const int i = crossIndex_[static_cast<size_t>(cross * bands() + band)];
  assert(i >= 0);
  return crossWalls_[static_cast<size_t>(i + (left ? 0 : 1))];
}

// The wall lines, with the cross corridor openings and the doorways cut out.
void Builder::buildRuns() {
  south_ = makeRun(0, 0, true, W_);
  east_ = makeRun(W_, 0, false, H_);
  north_ = makeRun(0, H_, true, W_);
  west_ = makeRun(0, 0, false, H_);
  for (size_t k = 0; k < corridors_.size(); ++k) {
    WallRun lower = makeRun(0, corridors_[k].first, true, W_);
    WallRun upper = makeRun(0, corridors_[k].second, true, W_);
    for (const CrossCorridor& cc : cross_) {
      if (cc.cuts[k]) lower.gaps.push_back({cc.x0, cc.x1, 0});
      if (cc.cuts[k + 1]) upper.gaps.push_back({cc.x0, cc.x1, 0});
    }
    corridorWalls_.push_back(lower);
    corridorWalls_.push_back(upper);
  }
  crossIndex_.assign(cross_.size() * static_cast<size_t>(bands()), -1);
  for (size_t k = 0; k < cross_.size(); ++k) {
    for (int b = 0; b < bands(); ++b) {
      if (!cross_[k].cuts[static_cast<size_t>(b)]) continue;
      const Band& band = bands_[static_cast<size_t>(b)];
      crossIndex_[k * static_cast<size_t>(bands()) + static_cast<size_t>(b)] =
          static_cast<int>(crossWalls_.size());
      crossWalls_.push_back(makeRun(cross_[k].x0, band.y0, false, band.y1 - band.y0));
      crossWalls_.push_back(makeRun(cross_[k].x1, band.y0, false, band.y1 - band.y0));
    }
  }
  const int half = door() / 2;
  for (size_t i = 0; i < rooms_.size(); ++i) {
    const Room& r = rooms_[i];
    const Band& b = bands_[static_cast<size_t>(r.band)];
    WallRun& w = r.doorOnCross
                     ? crossWall(r.doorLeft ? r.leftCross : r.rightCross, r.band, !r.doorLeft)
                     : horizontalWall(r.band, r.doorBelow);
    const int s0 = r.doorAt - half - (r.doorOnCross ? w.y : w.x);
    w.gaps.push_back({s0, s0 + door(), 0});
    doors_.push_back({w.at(s0), w.at(s0 + door()), false});
    // A partition to the next room of the same stretch, maybe with an inner door.
    const bool next =
        i + 1 < rooms_.size() && rooms_[i + 1].band == r.band && rooms_[i + 1].x0 == r.x1;
    if (!next) continue;
    WallRun p = makeRun(r.x1, b.y0, false, b.y1 - b.y0);
    if (draw_.chance(c_.innerDoors)) {
      const int at = draw_.between(1 + half + 1, p.length - 1 - half - 1);
      p.gaps.push_back({at - half, at - half + door(), 0});
      doors_.push_back({p.at(at - half), p.at(at - half + door()), true});
    }
    partitions_.push_back(p);
    partitionLeft_.push_back(static_cast<int>(i));
  }
}

// A colour by the scheme's rule (engine/map/landmark_scheme.h).
int Builder::pick(const std::vector<int>& avoid) { return picker_.pick(avoid); }

// Colours [s0, s1) of a run, different from the marks it touches and from `avoid`.
void Builder::markColoured(WallRun& run, int s0, int s1, std::vector<int> avoid) {
  for (int c : run.neighbours(s0, s1)) avoid.push_back(c);
  run.marks.push_back({s0, s1, pick(avoid)});
}

// Back walls: the room's whole side away from its door, different from the previous room's.
void Builder::colourBackWalls() {
  for (size_t i = 0; i < rooms_.size(); ++i) {
    Room& r = rooms_[i];
    if (!colour_.chance(c_.density)) continue;
    WallRun& w = horizontalWall(r.band, r.backBelow);
    std::vector<int> avoid;
    if (i > 0 && rooms_[i - 1].band == r.band) avoid.push_back(rooms_[i - 1].backColor);
    markColoured(w, r.x0, r.x1, avoid);
    r.backColor = w.marks.back().color;
  }
}

// Jambs: a pair of distinct colours per door, a pair not used before where one is left.
void Builder::colourJambs() {
  if (!c_.jambs) return;
  const int half = door() / 2;
  std::vector<std::pair<int, int>> used;
  for (const Room& r : rooms_) {
    if (!colour_.chance(c_.density)) continue;
    WallRun& w = r.doorOnCross
                     ? crossWall(r.doorLeft ? r.leftCross : r.rightCross, r.band, !r.doorLeft)
                     : horizontalWall(r.band, r.doorBelow);
    const int s0 = r.doorAt - half - (r.doorOnCross ? w.y : w.x);
    const int s1 = s0 + door();
    const auto [a, b] = picker_.jambPair({r.backColor}, used);
    w.marks.push_back({s0 - jamb(), s0, a});
    w.marks.push_back({s1, s1 + jamb(), b});
  }
}

// Corridor ends: where a corridor meets an outer wall.
void Builder::colourCorridorEnds() {
  for (const auto& [y0, y1] : corridors_) {
    if (colour_.chance(c_.density)) markColoured(west_, y0, y1);
    if (colour_.chance(c_.density)) markColoured(east_, y0, y1);
  }
  for (const CrossCorridor& cc : cross_) {
    if (cc.cuts.front() && colour_.chance(c_.density)) markColoured(south_, cc.x0, cc.x1);
    if (cc.cuts.back() && colour_.chance(c_.density)) markColoured(north_, cc.x0, cc.x1);
  }
}

// A 1.5 m coloured stretch on some side walls of rooms (outer side walls and partitions), away
// from their doorway.
void Builder::colourSideStretches() {
  const int len = quarters(1.5);
  auto stretch = [&](WallRun& w) {
    if (!colour_.chance(0.4 * c_.density) || w.length < len + 2) return;
    // The longest door-free part of the wall.
    int lo = 0, hi = w.length;
    for (const WallRun::Span& g : w.gaps) {
      if (g.s0 - lo >= hi - g.s1) {
        hi = g.s0;
      } else {
        lo = g.s1;
      }
    }
    if (hi - lo < len + 2) return;
    const int s0 = colour_.between(lo + 1, hi - 1 - len);
    markColoured(w, s0, s0 + len);
  };
  // The outer side walls of the first and last room of each band.
  for (const Band& band : bands_) {
    for (WallRun* outer : {&west_, &east_}) {
      if (!colour_.chance(0.4 * c_.density)) continue;
      const int s0 = colour_.between(band.y0 + 1, band.y1 - 1 - len);
      markColoured(*outer, s0, s0 + len);
    }
  }
  for (WallRun& p : partitions_) stretch(p);
}

// Posters: 1.25 m coloured pieces on corridor walls with more than 4 m of plain wall.
void Builder::colourPosters() {
  const int len = quarters(1.25), need = quarters(4.0);
  std::vector<WallRun*> walls;
  for (WallRun& w : corridorWalls_) walls.push_back(&w);
  for (WallRun& w : crossWalls_) walls.push_back(&w);
  for (WallRun* w : walls) {
    for (const WallRun::Span& p : w->pieces()) {
      if (p.color != 0 || p.s1 - p.s0 <= need || !colour_.chance(c_.density)) continue;
      const int s0 = colour_.between(p.s0 + kQ, p.s1 - kQ - len);
      markColoured(*w, s0, s0 + len);
    }
  }
}

// One point landmark per room (0.3 m off its back wall) and per stretch of corridor along x.
void Builder::addLandmarks(Map& map) {
  if (!c_.pointLandmarks) return;
  const double off = 0.3;
  auto add = [&](double x, double y) {
    PointLandmark lm;
    lm.id = static_cast<int>(map.landmarks.size()) + 1;
    lm.pos = Vec2(x, y);
    lm.color = colour_.between(1, c_.colors);
    map.landmarks.push_back(lm);
  };
  for (const Room& r : rooms_) {
    const Band& b = bands_[static_cast<size_t>(r.band)];
    const double x = metres(draw_.between(r.x0 + kQ, r.x1 - kQ));
    add(x, r.backBelow ? metres(b.y0) + off : metres(b.y1) - off);
  }
  for (size_t k = 0; k < corridors_.size(); ++k) {
    int x = 0;
    for (size_t j = 0; j <= cross_.size(); ++j) {
      const int x1 = j == cross_.size() ? W_ : cross_[j].x0;
      if (j < cross_.size() && !cross_[j].cuts[k] && !cross_[j].cuts[k + 1]) continue;
      if (x1 - x > 2 * kQ) {
        const double y = draw_.chance(0.5) ? metres(corridors_[k].first) + off
                                           : metres(corridors_[k].second) - off;
        add(metres(draw_.between(x + kQ, x1 - kQ)), y);
      }
      if (j < cross_.size()) x = cross_[j].x1;
    }
  }
}

// The goal: a disc of radius 0.9 m in the middle of a room drawn at random.
void Builder::addGoal(GeneratedMap& out) {
  out.goalRoom = draw_.between(0, static_cast<int>(rooms_.size()) - 1);
  const Room& r = rooms_[static_cast<size_t>(out.goalRoom)];
  const Band& b = bands_[static_cast<size_t>(r.band)];
  Region goal;
  goal.kind = Region::Kind::kDisc;
  goal.center = Vec2(metres(r.x0 + r.x1) / 2.0, metres(b.y0 + b.y1) / 2.0);
  goal.radius = 0.9;
  out.map.goals.push_back(goal);
}

std::vector<WallRun*> Builder::allRuns() {
  std::vector<WallRun*> runs = {&south_, &east_, &north_, &west_};
  for (WallRun& w : corridorWalls_) runs.push_back(&w);
  for (WallRun& w : crossWalls_) runs.push_back(&w);
  for (WallRun& w : partitions_) runs.push_back(&w);
  return runs;
}

std::string formatMetres(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

GeneratedMap Builder::build() {
  layCorridors();
  layCrossCorridors();
  layRooms();
  placeDoors();
  buildRuns();
  colourBackWalls();
  colourJambs();
  colourCorridorEnds();
  colourSideStretches();
  colourPosters();
  GeneratedMap out;
  Map& map = out.map;
  map.name = !c_.name.empty() ? c_.name
                              : "gen-" + std::to_string(c_.seed) + "-" + formatMetres(metres(W_)) +
                                    "x" + formatMetres(metres(H_));
  map.robot.radius = c_.robotRadius;
  for (const WallRun* run : allRuns()) {
    for (const WallRun::Span& p : run->pieces()) {
      map.walls.push_back({run->at(p.s0), run->at(p.s1), p.color});
      out.coloredWalls += p.color != 0 ? 1 : 0;
    }
  }
  addLandmarks(map);
  addGoal(out);
  for (const Room& r : rooms_) {
    const Band& b = bands_[static_cast<size_t>(r.band)];
    out.rooms.push_back({Vec2(metres(r.x0), metres(b.y0)), Vec2(metres(r.x1), metres(b.y1))});
  }
  out.corridors = static_cast<int>(corridors_.size());
  out.crossCorridors = static_cast<int>(cross_.size());
  out.doors = doors_;
  return out;
}

std::string outside(const char* field, double v, double lo, double hi) {
  if (v >= lo && v <= hi) return {};
  return std::string(field) + ": " + formatMetres(v) + " is outside [" + formatMetres(lo) + ", " +
         formatMetres(hi) + "]";
}

}  // namespace

std::string validateGeneratorConfig(const GeneratorConfig& c) {
  for (const std::string& e :
       {outside("size: width", c.width, 12.0, 100.0), outside("size: height", c.height, 8.0, 60.0),
        outside("rooms", c.rooms, 0, 400), outside("corridors", c.corridors, 0, 6),
        outside("cross-corridors", c.crossCorridors, 0, 8),
        outside("corridor-width", c.corridorWidth, 1.0, 4.0),
        outside("robot-radius", c.robotRadius, 0.05, 0.45),
        outside("door-width", c.doorWidth, 2.0 * c.robotRadius, 2.0),
        outside("jamb-length", c.jambLength, 0.25, 1.5), outside("density", c.density, 0.0, 1.0),
        outside("colors", c.colors, 1, 7), outside("inner-doors", c.innerDoors, 0.0, 1.0)})
    if (!e.empty()) return e;
  // The bands of rooms between the corridors along x, and the stretches between those along y.
  const int nh = corridorsAlongX(c), nv = corridorsAlongY(c);
  const int needH = nh * quarters(c.corridorWidth) + (nh + 1) * minBandDepth(c);
  if (quarters(c.height) < needH)
    return "size: height " + formatMetres(c.height) + " m holds no " + std::to_string(nh) +
           " corridor(s) of " + formatMetres(c.corridorWidth) + " m with rooms of " +
           formatMetres(metres(minBandDepth(c))) + " m between them (needs " +
           formatMetres(metres(needH)) + " m)";
  const int needW = nv * quarters(c.corridorWidth) + (nv + 1) * minRoomWidth(c);
  if (quarters(c.width) < needW)
    return "size: width " + formatMetres(c.width) + " m holds no " + std::to_string(nv) +
           " cross corridor(s) of " + formatMetres(c.corridorWidth) + " m with rooms of " +
           formatMetres(metres(minRoomWidth(c))) + " m between them (needs " +
           formatMetres(metres(needW)) + " m)";
  return {};
}

GeneratedMap generateOffice(const GeneratorConfig& config) {
  assert(validateGeneratorConfig(config).empty());
  return Builder(config).build();
}

}  // namespace engine
