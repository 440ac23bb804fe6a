#include "engine/map/building_import.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <vector>

#include "engine/map/grid_ops.h"
#include "engine/map/number_text.h"
#include "engine/map/wall_extraction.h"

namespace engine {

namespace {

// A grid with one blocked cell of padding all round, so the image border behaves as a wall.
struct Padded {
  int w = 0, h = 0;
  int at(int col, int row) const { return (col + 1) + (row + 1) * w; }
};

constexpr int kDx4[4] = {1, -1, 0, 0};
constexpr int kDy4[4] = {0, 0, 1, -1};

// Closed loops of the boundary of `region` (padded grid, never on its border), as the cell
// corners where the boundary turns; corner (x, y) is the top-left corner of cell (x, y).
std::vector<std::vector<Vec2>> traceBoundary(const std::vector<uint8_t>& region, int w, int h) {
  const int cw = w + 1;
  // Directed boundary edges with the region on the side (dy, -dx) of direction (dx, dy).
  struct Edge {
    int from, to;
  };
  std::vector<Edge> edges;
  auto corner = [&](int x, int y) { return x + y * cw; };
  for (int y = 1; y < h - 1; ++y) {
    for (int x = 1; x < w - 1; ++x) {
      if (!region[x + y * w]) continue;
      if (!region[x + (y - 1) * w]) edges.push_back({corner(x + 1, y), corner(x, y)});
      if (!region[x - 1 + y * w]) edges.push_back({corner(x, y), corner(x, y + 1)});
      if (!region[x + (y + 1) * w]) edges.push_back({corner(x, y + 1), corner(x + 1, y + 1)});
      if (!region[x + 1 + y * w]) edges.push_back({corner(x + 1, y + 1), corner(x + 1, y)});
    }
  }
  // At most two edges leave a corner (where two region cells touch diagonally).
  std::vector<int> firstOut(static_cast<size_t>(cw) * (h + 1), -1), secondOut(firstOut.size(), -1);
  for (int e = 0; e < static_cast<int>(edges.size()); ++e) {
    int& slot = firstOut[edges[e].from] < 0 ? firstOut[edges[e].from] : secondOut[edges[e].from];
    slot = e;
  }
  std::vector<char> used(edges.size(), 0);
  auto dir = [&](int e) {
    const int f = edges[e].from, t = edges[e].to;
    return std::pair{t % cw - f % cw, t / cw - f / cw};
  };
  std::vector<std::vector<Vec2>> loops;
  for (int start = 0; start < static_cast<int>(edges.size()); ++start) {
    if (used[start]) continue;
    std::vector<int> chain;
    for (int e = start; e >= 0 && !used[e];) {
      used[e] = 1;
      chain.push_back(e);
      const int v = edges[e].to;
      const int a = firstOut[v], b = secondOut[v];
      if (b < 0 || used[b]) {
        e = a;
      } else if (used[a]) {
        e = b;
      } else {
        // Two ways on: turn towards the region, so cells touching only diagonally get loops of
        // their own (the robot cannot pass between them).
        const auto [dx, dy] = dir(e);
        e = dir(a) == std::pair{dy, -dx} ? a : b;
      }
    }
    std::vector<Vec2> loop;
    const int n = static_cast<int>(chain.size());
    for (int i = 0; i < n; ++i) {
      if (dir(chain[i]) == dir(chain[(i + n - 1) % n])) continue;
      const int v = edges[chain[i]].from;
      loop.emplace_back(static_cast<double>(v % cw), static_cast<double>(v / cw));
    }
    if (loop.size() >= 3) loops.push_back(std::move(loop));
  }
  return loops;
}

// Douglas-Peucker on a closed loop: from its lowest-leftmost vertex (a corner) to the vertex
// farthest from it and back.
std::vector<Vec2> simplifyLoop(const std::vector<Vec2>& loop, double tolerance) {
  size_t i0 = 0;
  for (size_t i = 1; i < loop.size(); ++i) {
    if (loop[i].y() < loop[i0].y() || (loop[i].y() == loop[i0].y() && loop[i].x() < loop[i0].x()))
      i0 = i;
  }
  std::vector<Vec2> pts;
  for (size_t k = 0; k < loop.size(); ++k) pts.push_back(loop[(i0 + k) % loop.size()]);
  size_t i1 = 0;
  for (size_t i = 1; i < pts.size(); ++i) {
    if ((pts[i] - pts[0]).squaredNorm() > (pts[i1] - pts[0]).squaredNorm()) i1 = i;
  }
  std::vector<Vec2> first(pts.begin(), pts.begin() + static_cast<long>(i1) + 1);
  std::vector<Vec2> second(pts.begin() + static_cast<long>(i1), pts.end());
  second.push_back(pts[0]);
  std::vector<Vec2> out;
  for (size_t k : simplifyPolyline(first, tolerance)) out.push_back(first[k]);
  out.pop_back();
  const std::vector<size_t> keep = simplifyPolyline(second, tolerance);
  for (size_t k = 0; k + 1 < keep.size(); ++k) out.push_back(second[keep[k]]);
  return out;
}

// Image position (column, row; pixel centres at integers) of a world point.
Vec2 toCell(const OccupancyGrid& g, const Vec2& p) {
  const double c = std::cos(g.yaw), s = std::sin(g.yaw);
  const Vec2 d = p - g.origin;
  const Vec2 local(c * d.x() + s * d.y(), -s * d.x() + c * d.y());
  return Vec2(local.x() / g.resolution - 0.5, g.height - 1 - (local.y() / g.resolution - 0.5));
}

// The image on the padded grid: its free cells, and the blocked ones (not free, or padding).
struct PaddedImage {
  Padded pad;
  int n = 0;  // cells of the padded grid
  std::vector<uint8_t> free, blocked;
};

// The range checks of the options and the grid (the errors of the public comment).
bool checkCleanInput(const OccupancyGrid& grid, const BuildingImportOptions& options,
                     std::string& error) {
  if (!(options.robotRadius > 0.0) || !std::isfinite(options.robotRadius)) {
    error = "robot-radius: must be a finite number > 0, got " + formatShortest(options.robotRadius);
    return false;
  }
  if (!(options.tolerance >= 0.0) || !std::isfinite(options.tolerance)) {
    error = "tolerance: must be a finite number >= 0, got " + formatShortest(options.tolerance);
    return false;
  }
  if (!(options.maxClutterSize >= 0.0) || !std::isfinite(options.maxClutterSize)) {
    error = "clutter: must be a finite size >= 0, got " + formatShortest(options.maxClutterSize);
    return false;
  }
  if (grid.width <= 0 || grid.height <= 0 || !(grid.resolution > 0.0) ||
      grid.cells.size() != static_cast<size_t>(grid.width) * static_cast<size_t>(grid.height)) {
    error = "image: empty occupancy grid";
    return false;
  }
  if (static_cast<int64_t>(grid.width) * grid.height > kMaxCleanCells) {
    error = "image: " + std::to_string(grid.width) + " x " + std::to_string(grid.height) +
            " cells is more than the cleaning import takes (" + std::to_string(kMaxCleanCells) +
            "); crop the map, or use --walls centre";
    return false;
  }
  return true;
}

// The image with one blocked cell of padding all round; counts its cells of each kind.
PaddedImage padImage(const OccupancyGrid& grid, BuildingImportReport& report) {
  PaddedImage img;
  img.pad = Padded{grid.width + 2, grid.height + 2};
  img.n = img.pad.w * img.pad.h;
  img.free.assign(static_cast<size_t>(img.n), 0);
  img.blocked.assign(static_cast<size_t>(img.n), 1);
  for (int row = 0; row < grid.height; ++row) {
    for (int col = 0; col < grid.width; ++col) {
      const Occupancy o = grid.cells[col + static_cast<size_t>(row) * grid.width];
      report.freeCells += o == Occupancy::kFree;
      report.occupiedCells += o == Occupancy::kOccupied;
      report.unknownCells += o == Occupancy::kUnknown;
      img.free[img.pad.at(col, row)] = o == Occupancy::kFree;
      img.blocked[img.pad.at(col, row)] = o != Occupancy::kFree;
    }
  }
  return img;
}

// Where the disc's centre fits, on the padded grid.
struct DiscPlaces {
  double reach = 0.0;             // robot radius + half a cell, cells
  double reach2 = 0.0;            // reach², cells²
  std::vector<double> toBlocked;  // squared distance to the nearest blocked centre, cells²
  std::vector<uint8_t> fits;      // the disc fits with its centre here
  std::vector<int> comp, sizes;   // 4-connected components of `fits`, cells in each
};

// 1. Where the disc fits: the centre at least radius + half a cell from every blocked centre.
DiscPlaces findDiscPlaces(const OccupancyGrid& grid, double robotRadius, const PaddedImage& img) {
  DiscPlaces disc;
  disc.reach = robotRadius / grid.resolution + 0.5;
  disc.reach2 = disc.reach * disc.reach;
  disc.toBlocked = squaredDistance(img.blocked, img.pad.w, img.pad.h);
  disc.fits.assign(static_cast<size_t>(img.n), 0);
  for (int c = 0; c < img.n; ++c) disc.fits[c] = img.free[c] && disc.toBlocked[c] >= disc.reach2;
  disc.comp = components(disc.fits, img.pad.w, img.pad.h, false, disc.sizes);
  return disc;
}

// The component of the place nearest `options.inside` within the inside radius (at least the
// robot radius); -1 with `error` set if there is none.
int seedNearInside(const OccupancyGrid& grid, const BuildingImportOptions& options,
                   const Padded& pad, const DiscPlaces& disc, std::string& error) {
  int seed = -1;
  const Vec2 p = toCell(grid, *options.inside);
  const double radius = std::max(options.insideRadius, options.robotRadius) / grid.resolution;
  double best = std::numeric_limits<double>::infinity();
  const int c0 = static_cast<int>(std::floor(p.x() - radius)),
            c1 = static_cast<int>(std::ceil(p.x() + radius));
  const int r0 = static_cast<int>(std::floor(p.y() - radius)),
            r1 = static_cast<int>(std::ceil(p.y() + radius));
  for (int row = std::max(r0, 0); row <= std::min(r1, grid.height - 1); ++row) {
    for (int col = std::max(c0, 0); col <= std::min(c1, grid.width - 1); ++col) {
      const double d = (Vec2(col, row) - p).norm();
      if (d <= radius && d < best && disc.fits[pad.at(col, row)]) {
        best = d;
        seed = disc.comp[pad.at(col, row)];
      }
    }
  }
  if (seed < 0) {
    error = "inside: (" + formatShortest(options.inside->x()) + ", " +
            formatShortest(options.inside->y()) + ") has no place for the robot (radius " +
            formatShortest(options.robotRadius) + " m) within " +
            formatShortest(radius * grid.resolution) + " m in the free cells of the image";
  }
  return seed;
}

// The largest component of places (the first of equal ones); -1 with `error` set if the disc
// fits nowhere.
int largestPlace(const DiscPlaces& disc, double robotRadius, std::string& error) {
  int seed = -1;
  for (int k = 0; k < static_cast<int>(disc.sizes.size()); ++k) {
    if (seed < 0 || disc.sizes[k] > disc.sizes[seed]) seed = k;
  }
  if (seed < 0) {
    error = "image: no free space wide enough for the robot (radius " +
            formatShortest(robotRadius) + " m)";
  }
  return seed;
}

// The disc reaches into a hole in a thin wall from both sides and would bridge it. A cell is a
// bridge if the disc centres that reach it are not connected near it (through centres within
// two cells more than the reach): the robot reaches it from two places, but cannot pass.
std::vector<int> holeBridges(const PaddedImage& img, const DiscPlaces& disc,
                             const std::vector<uint8_t>& centres,
                             const std::vector<uint8_t>& region) {
  const int w = img.pad.w, h = img.pad.h, n = img.n;
  const double reach = disc.reach, reach2 = disc.reach2;
  const int span = static_cast<int>(std::ceil(reach)) + 2;
  const double link2 = (reach + 2.0) * (reach + 2.0);
  std::vector<int> stamp(static_cast<size_t>(n), -1), owners, queue;
  std::vector<int> bridges;
  for (int c = 0; c < n; ++c) {
    // Far from obstacles every centre around is connected (a disc of centres).
    if (!region[c] || disc.toBlocked[c] >= 4.0 * reach2) continue;
    const int cx = c % w, cy = c / w;
    owners.clear();
    for (int dy = std::max(-span, -cy); dy <= std::min(span, h - 1 - cy); ++dy) {
      for (int dx = std::max(-span, -cx); dx <= std::min(span, w - 1 - cx); ++dx) {
        const int x = cx + dx, y = cy + dy;
        if (centres[x + y * w] && dx * dx + dy * dy < reach2) owners.push_back(x + y * w);
      }
    }
    if (owners.size() < 2) continue;
    stamp[owners[0]] = c;
    queue.assign(1, owners[0]);
    for (size_t q = 0; q < queue.size(); ++q) {
      const int e = queue[q];
      for (int d = 0; d < 4; ++d) {
        const int x = e % w + kDx4[d], y = e / w + kDy4[d];
        const int dx = x - cx, dy = y - cy;
        if (dx * dx + dy * dy >= link2) continue;
        const int ne = x + y * w;
        if (centres[ne] && stamp[ne] != c) {
          stamp[ne] = c;
          queue.push_back(ne);
        }
      }
    }
    for (int o : owners) {
      if (stamp[o] != c) {
        bridges.push_back(c);
        break;
      }
    }
  }
  return bridges;
}

// The disc centre each region cell is reached from: breadth first through the region from all
// centres at once (in cell order), -1 for cells no centre reaches.
std::vector<int> sourceCentres(const std::vector<uint8_t>& centres,
                               const std::vector<uint8_t>& region, int w, int n) {
  std::vector<int> source(static_cast<size_t>(n), -1), queue;
  for (int c = 0; c < n; ++c) {
    if (centres[c]) {
      source[c] = c;
      queue.push_back(c);
    }
  }
  for (size_t q = 0; q < queue.size(); ++q) {
    const int c = queue[q];
    for (int d = 0; d < 4; ++d) {
      const int nc = c + kDx4[d] + kDy4[d] * w;
      if (region[nc] && source[nc] < 0) {
        source[nc] = source[c];
        queue.push_back(nc);
      }
    }
  }
  return source;
}

// Whether two disc centres are connected by a short walk through centres (3 times their
// distance + 6 steps), remembered per pair.
class NearCentres {
 public:
  NearCentres(const std::vector<uint8_t>& centres, int w)
      : centres_(centres), w_(w), walkStamp_(centres.size(), -1) {}

  bool connected(int a, int b) {
    const auto key = std::pair{std::min(a, b), std::max(a, b)};
    if (auto it = near_.find(key); it != near_.end()) return it->second;
    const double gap = std::hypot(a % w_ - b % w_, a / w_ - b / w_);
    const int steps = static_cast<int>(std::ceil(3.0 * gap)) + 6;
    ++walk_;
    frontier_.assign(1, a);
    walkStamp_[a] = walk_;
    bool found = false;
    for (int step = 0; step < steps && !frontier_.empty() && !found; ++step) {
      next_.clear();
      for (int c : frontier_) {
        for (int d = 0; d < 4; ++d) {
          const int nc = c + kDx4[d] + kDy4[d] * w_;
          if (!centres_[nc] || walkStamp_[nc] == walk_) continue;
          walkStamp_[nc] = walk_;
          found = found || nc == b;
          next_.push_back(nc);
        }
      }
      frontier_.swap(next_);
    }
    near_[key] = found;
    return found;
  }

 private:
  const std::vector<uint8_t>& centres_;
  int w_;
  std::map<std::pair<int, int>, bool> near_;  // (centre, centre) -> connected within a short walk
  std::vector<int> walkStamp_, frontier_, next_;
  int walk_ = 0;
};

// Where the parts of the region reached from either side of a hole meet, neighbouring cells
// come from disc centres that are close but not connected nearby (the way round is through
// a doorway): such a seam is a bridge too, so a hole never stays open along its edge.
void addSeamBridges(const PaddedImage& img, const std::vector<uint8_t>& centres,
                    const std::vector<uint8_t>& region, std::vector<int>& bridges) {
  const int w = img.pad.w, n = img.n;
  const std::vector<int> source = sourceCentres(centres, region, w, n);
  NearCentres near(centres, w);
  for (int c = 0; c < n; ++c) {
    if (!region[c] || source[c] < 0) continue;
    for (int d : {0, 2}) {  // right and down neighbours
      const int nc = c + kDx4[d] + kDy4[d] * w;
      if (!region[nc] || source[nc] < 0) continue;
      const int a = source[c], b = source[nc];
      if (std::hypot(a % w - b % w, a / w - b / w) < 3.0 || near.connected(a, b)) continue;
      bridges.push_back(c);
      bridges.push_back(nc);
    }
  }
}

// 2. The free space the disc sweeps from the seed's centres, without the cells that bridge holes.
std::vector<uint8_t> sweptRegion(const PaddedImage& img, const DiscPlaces& disc, int seed) {
  const int n = img.n;
  std::vector<uint8_t> centres(static_cast<size_t>(n), 0);
  for (int c = 0; c < n; ++c) centres[c] = disc.comp[c] == seed;
  const std::vector<double> toCentres = squaredDistance(centres, img.pad.w, img.pad.h);
  std::vector<uint8_t> region(static_cast<size_t>(n), 0);
  for (int c = 0; c < n; ++c) region[c] = img.free[c] && toCentres[c] < disc.reach2;
  // Both kinds of bridge are found on the whole swept region before any is cut.
  std::vector<int> bridges = holeBridges(img, disc, centres, region);
  addSeamBridges(img, centres, region, bridges);
  for (int c : bridges) region[c] = 0;
  return region;
}

// Where one cut-off piece meets the region.
struct PieceContact {
  std::vector<int> touching;  // region cells next to the piece, in order of first contact
  bool hidesSpace = false;    // the disc fits somewhere in the piece
  double depth2 = 0.0;        // largest squared distance of its cells from the region, cells²
};

// The places where cut-off pieces meet the region, one piece after another; the marks are kept
// between pieces so each piece costs only its own cells.
class PieceContacts {
 public:
  PieceContacts(const std::vector<uint8_t>& region, int w, int n, double reach)
      : region_(region),
        w_(w),
        n_(n),
        walkSteps_(static_cast<int>(std::ceil(2.0 * reach)) + 2),
        contact_(static_cast<size_t>(n), 0),
        walked_(static_cast<size_t>(n), 0) {}

  // The region cells touching `cells` (marked until places() is called), and what the piece holds.
  PieceContact touch(const std::vector<int>& cells, const std::vector<uint8_t>& fits,
                     const std::vector<double>& toRegion) {
    PieceContact pc;
    for (int c : cells) {
      pc.hidesSpace = pc.hidesSpace || fits[c];
      pc.depth2 = std::max(pc.depth2, toRegion[c]);
      for (int d = 0; d < 4; ++d) {
        const int nc = c + kDx4[d] + kDy4[d] * w_;
        if (region_[nc] && !contact_[nc]) {
          contact_[nc] = 1;
          pc.touching.push_back(nc);
        }
      }
    }
    return pc;
  }

  // Places where the piece meets the region: 8-connected groups of touching region cells,
  // and groups a short walk apart inside the region are one place (both sides of a corner).
  // Clears the marks of `touching`.
  int places(const std::vector<int>& touching) {
    const std::vector<std::vector<int>> groups = contactGroups(touching);
    int count = static_cast<int>(groups.size());
    if (count >= 2) count = placesApart(groups);
    for (int t : touching) contact_[t] = 0;
    return count;
  }

 private:
  // The 8-connected groups of the touching cells (marks 1 become 2).
  std::vector<std::vector<int>> contactGroups(const std::vector<int>& touching) {
    std::vector<std::vector<int>> groups;
    std::vector<int> queue;
    for (int t : touching) {
      if (contact_[t] != 1) continue;
      contact_[t] = 2;
      queue.assign(1, t);
      for (size_t q = 0; q < queue.size(); ++q) {
        const int c = queue[q];
        for (int dy = -1; dy <= 1; ++dy) {
          for (int dx = -1; dx <= 1; ++dx) {
            const int nc = c + dx + dy * w_;
            if (contact_[nc] == 1) {
              contact_[nc] = 2;
              queue.push_back(nc);
            }
          }
        }
      }
      groups.push_back(queue);
    }
    return groups;
  }

  // A walk this long inside the region joins the two sides of a corner, never the two sides of
  // a hole in a wall (the way round is through a doorway, far away): groups it joins count once.
  int placesApart(const std::vector<std::vector<int>>& groups) {
    int count = 0;
    std::vector<int> groupOf(static_cast<size_t>(n_), -1);
    for (int g = 0; g < static_cast<int>(groups.size()); ++g)
      for (int c : groups[g]) groupOf[c] = g;
    std::vector<char> placed(groups.size(), 0);
    for (int g = 0; g < static_cast<int>(groups.size()); ++g) {
      if (placed[g]) continue;
      ++count;
      placed[g] = 1;
      ++walkId_;
      std::vector<int> frontier = groups[g], next;
      for (int c : frontier) walked_[c] = walkId_;
      for (int step = 0; step < walkSteps_ && !frontier.empty(); ++step) {
        next.clear();
        for (int c : frontier) {
          for (int d = 0; d < 4; ++d) {
            const int nc = c + kDx4[d] + kDy4[d] * w_;
            if (!region_[nc] || walked_[nc] == walkId_) continue;
            walked_[nc] = walkId_;
            if (groupOf[nc] >= 0) placed[groupOf[nc]] = 1;
            next.push_back(nc);
          }
        }
        frontier.swap(next);
      }
    }
    return count;
  }

  const std::vector<uint8_t>& region_;
  int w_, n_;
  int walkSteps_;                 // steps of the corner walk
  std::vector<uint8_t> contact_;  // 1 touching the piece, 2 grouped, 0 otherwise
  std::vector<int> walked_;       // id of the last walk through the cell
  int walkId_ = 0;
};

// 3. The free cells cut off next to the region: gaps (closed), corners the disc cannot reach
// (given back to the region) or spikes (dropped); pieces touching nothing are unreachable.
void sortCutPieces(const OccupancyGrid& grid, double robotRadius, const PaddedImage& img,
                   const DiscPlaces& disc, std::vector<uint8_t>& region,
                   BuildingImportReport& report) {
  const int w = img.pad.w, h = img.pad.h, n = img.n;
  std::vector<uint8_t> cut(static_cast<size_t>(n), 0);
  for (int c = 0; c < n; ++c) cut[c] = img.free[c] && !region[c];
  std::vector<int> cutSizes;
  const std::vector<int> cutComp = components(cut, w, h, false, cutSizes);
  const std::vector<double> toRegion = squaredDistance(region, w, h);
  const int pieces = static_cast<int>(cutSizes.size());
  std::vector<std::vector<int>> cellsOf(static_cast<size_t>(pieces));
  for (int c = 0; c < n; ++c) {
    if (cutComp[c] >= 0) cellsOf[cutComp[c]].push_back(c);
  }
  // A corner the disc cannot reach is (sqrt 2 - 1) radius deep; two cells more for wall noise
  // in the corner.
  const double cornerDepth = (std::sqrt(2.0) - 1.0) * robotRadius / grid.resolution + 2.0;
  PieceContacts contacts(region, w, n, disc.reach);
  std::vector<int> restore;
  for (int k = 0; k < pieces; ++k) {
    const PieceContact pc = contacts.touch(cellsOf[k], disc.fits, toRegion);
    if (pc.touching.empty()) {
      report.unreachableCells += cutSizes[k];
      continue;
    }
    const int places = contacts.places(pc.touching);
    if (places >= 2 || pc.hidesSpace) {
      ++report.gapsClosed;
      report.gapCells += cutSizes[k];
    } else if (pc.depth2 <= cornerDepth * cornerDepth) {
      restore.insert(restore.end(), cellsOf[k].begin(), cellsOf[k].end());
    } else {
      ++report.spikesDropped;
      report.spikeCells += cutSizes[k];
    }
  }
  for (int c : restore) region[c] = 1;
}

// 4. Obstacles enclosed by the region: small ones are clutter (filled into the region). Counts
// the free cells kept.
void dropClutter(const OccupancyGrid& grid, double maxClutterSize, const PaddedImage& img,
                 std::vector<uint8_t>& region, BuildingImportReport& report) {
  const int w = img.pad.w, h = img.pad.h, n = img.n;
  std::vector<uint8_t> outside(static_cast<size_t>(n), 0);
  for (int c = 0; c < n; ++c) outside[c] = !region[c];
  std::vector<int> holeSizes;
  const std::vector<int> holeComp = components(outside, w, h, true, holeSizes);
  const int border = holeComp[0];  // the padding corner is never in the region
  // Bounding box of each obstacle, in cells.
  std::vector<std::array<int, 4>> box(holeSizes.size(), {w, h, -1, -1});
  for (int c = 0; c < n; ++c) {
    if (holeComp[c] < 0) continue;
    std::array<int, 4>& b = box[holeComp[c]];
    b = {std::min(b[0], c % w), std::min(b[1], c / w), std::max(b[2], c % w),
         std::max(b[3], c / w)};
  }
  const double clutterCells = maxClutterSize / grid.resolution;
  std::vector<char> fill(holeSizes.size(), 0);
  for (int k = 0; k < static_cast<int>(holeSizes.size()); ++k) {
    if (k == border) continue;
    const int extent = std::max(box[k][2] - box[k][0], box[k][3] - box[k][1]) + 1;
    if (extent <= clutterCells + 1e-9) {
      fill[k] = 1;
      ++report.clutterDropped;
      report.clutterCells += holeSizes[k];
    } else {
      ++report.obstaclesKept;
    }
  }
  int keptFree = 0;
  for (int c = 0; c < n; ++c) {
    if (holeComp[c] >= 0 && fill[holeComp[c]]) region[c] = 1;
    keptFree += region[c] && img.free[c];
  }
  report.keptCells = keptFree;
}

// 5. The boundary of the region, simplified, as the walls of a map without goals.
Map regionWalls(const OccupancyGrid& grid, const std::string& name,
                const BuildingImportOptions& options, const Padded& pad,
                const std::vector<uint8_t>& region, BuildingImportReport& report) {
  Map map;
  map.name = name;
  map.robot.radius = options.robotRadius;
  const double tol = options.tolerance / grid.resolution;
  for (const std::vector<Vec2>& loop : traceBoundary(region, pad.w, pad.h)) {
    report.wallsBefore += static_cast<int>(loop.size());
    const std::vector<Vec2> kept = simplifyLoop(loop, tol);
    for (size_t i = 0; i < kept.size(); ++i) {
      const Vec2& a = kept[i];
      const Vec2& b = kept[(i + 1) % kept.size()];
      Wall wall;
      // Padded corner (x, y) is the top-left corner of image pixel (x - 1, y - 1).
      wall.a = grid.toWorld(a.x() - 1.5, a.y() - 1.5);
      wall.b = grid.toWorld(b.x() - 1.5, b.y() - 1.5);
      map.walls.push_back(wall);
    }
  }
  report.wallsAfter = static_cast<int>(map.walls.size());
  return map;
}

}  // namespace

std::optional<Map> cleanOccupancyToMap(const OccupancyGrid& grid, const std::string& name,
                                       const BuildingImportOptions& options,
                                       BuildingImportReport& report, std::string& error) {
  report = BuildingImportReport{};
  if (!checkCleanInput(grid, options, error)) return std::nullopt;
  const PaddedImage img = padImage(grid, report);
  const DiscPlaces disc = findDiscPlaces(grid, options.robotRadius, img);
  // The seed: the part of the places at the goal, or the largest.
  const int seed = options.inside ? seedNearInside(grid, options, img.pad, disc, error)
                                  : largestPlace(disc, options.robotRadius, error);
  if (seed < 0) return std::nullopt;
  std::vector<uint8_t> region = sweptRegion(img, disc, seed);
  sortCutPieces(grid, options.robotRadius, img, disc, region, report);
  dropClutter(grid, options.maxClutterSize, img, region, report);
  return regionWalls(grid, name, options, img.pad, region, report);
}

std::vector<uint8_t> drawWallsOverGrid(const OccupancyGrid& grid, const std::vector<Wall>& walls,
                                       int scale, int& width, int& height) {
  scale = std::max(scale, 1);
  width = grid.width * scale;
  height = grid.height * scale;
  std::vector<uint8_t> rgba(static_cast<size_t>(width) * height * 4, 255);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const Occupancy o = grid.cells[x / scale + static_cast<size_t>(y / scale) * grid.width];
      const uint8_t v = o == Occupancy::kFree ? 255 : o == Occupancy::kOccupied ? 0 : 190;
      uint8_t* p = &rgba[(x + static_cast<size_t>(y) * width) * 4];
      p[0] = p[1] = p[2] = v;
    }
  }
  // Walls as red lines about 1.5 pixels wide: pixels whose centre is near the segment.
  const double half = 0.75;
  for (const Wall& wall : walls) {
    const Vec2 a = (toCell(grid, wall.a) + Vec2(0.5, 0.5)) * scale;
    const Vec2 b = (toCell(grid, wall.b) + Vec2(0.5, 0.5)) * scale;
    const int x0 = std::max(0, static_cast<int>(std::floor(std::min(a.x(), b.x()) - 2)));
    const int x1 = std::min(width - 1, static_cast<int>(std::ceil(std::max(a.x(), b.x()) + 2)));
    const int y0 = std::max(0, static_cast<int>(std::floor(std::min(a.y(), b.y()) - 2)));
    const int y1 = std::min(height - 1, static_cast<int>(std::ceil(std::max(a.y(), b.y()) + 2)));
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        if (distancePointSegment(Vec2(x + 0.5, y + 0.5), a, b) > half) continue;
        uint8_t* p = &rgba[(x + static_cast<size_t>(y) * width) * 4];
        p[0] = 230;
        p[1] = 25;
        p[2] = 40;
      }
    }
  }
  return rgba;
}

std::string formatBuildingReport(const BuildingImportReport& r, double resolution) {
  const double a = resolution * resolution;
  char buf[1024];
  std::snprintf(buf, sizeof buf,
                "cells: %d free, %d occupied, %d unknown; kept %d free cells (%.1f m²), %d "
                "unreachable\n"
                "gaps closed: %d (%d cells); spikes dropped: %d (%d cells); clutter dropped: %d "
                "(%d cells); obstacles kept: %d\n"
                "walls: %d boundary runs before simplification, %d after\n",
                r.freeCells, r.occupiedCells, r.unknownCells, r.keptCells, r.keptCells * a,
                r.unreachableCells, r.gapsClosed, r.gapCells, r.spikesDropped, r.spikeCells,
                r.clutterDropped, r.clutterCells, r.obstaclesKept, r.wallsBefore, r.wallsAfter);
  return buf;
}

}  // namespace engine
