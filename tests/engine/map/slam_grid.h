// Synthetic occupancy grids that look like a robot's SLAM map of a known office: a generated
// floor (engine/map/generator.h) rasterised at 5 cm, unknown outside, then spoilt with the
// defects of real maps, each drawn from one seeded generator:
//   - laser rays: fans of 1-2 cell wide free rays through the outer walls into unknown space;
//   - wall holes of 2-6 cells (less than the robot's diameter) in inner and outer walls;
//   - furniture clutter: small occupied blobs and chair legs in the rooms, unknown specks;
//   - wall noise: occupied cells sticking out of walls by one cell;
//   - an open border: the image ends just inside the east outer wall (no wall drawn there).
// The office itself (`truth`) is what an import should give back.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "base/random.h"
#include "engine/io/atomic_file.h"
#include "engine/map/generator.h"
#include "engine/map/gray_image.h"
#include "engine/map/number_text.h"
#include "engine/map/ros_map.h"

namespace engine::test {

/// What to draw.
struct SlamGridConfig {
  uint64_t seed = 1;         ///< office and defects
  double width = 20.0;       ///< floor, metres (generator range)
  double height = 12.0;      ///< floor, metres
  double resolution = 0.05;  ///< metres per cell
  int rayFans = 4;           ///< fans of 3 laser rays through the outer walls
  int holes = 6;             ///< holes of 2-6 cells in walls
  int clutterPerRoom = 3;    ///< blobs and chair legs per room
  bool openBorder = true;    ///< crop the image inside the east outer wall
};

/// The grid and what it was drawn from.
struct SlamGrid {
  OccupancyGrid grid;
  GeneratedMap truth;       ///< the office (its walls are the true walls, it has the goal)
  int innerHoles = 0;       ///< holes drawn in walls between two free sides
  int outerHoles = 0;       ///< holes drawn in outer walls
  std::vector<Vec2> holes;  ///< centre of every hole, metres
  int rays = 0;             ///< laser rays drawn
  int clutterBlobs = 0;     ///< blobs, legs and specks drawn
};

/// Draws the grid (deterministic in the config).
inline SlamGrid makeSlamGrid(const SlamGridConfig& c) {
  SlamGrid out;
  GeneratorConfig g;
  g.seed = c.seed;
  g.width = c.width;
  g.height = c.height;
  out.truth = generateOffice(g);
  const Map& m = out.truth.map;
  RosExportOptions ro;
  ro.resolution = c.resolution;
  OccupancyGrid grid = rasteriseMap(m, ro);
  base::Rng rng(c.seed * 0x2545F4914F6CDD1DULL + 7);
  const double res = c.resolution;
  const int w = grid.width, h = grid.height;
  auto cellOf = [&](const Vec2& p, int& col, int& row) {
    col = static_cast<int>(std::floor((p.x() - grid.origin.x()) / res));
    row = h - 1 - static_cast<int>(std::floor((p.y() - grid.origin.y()) / res));
    return col >= 0 && row >= 0 && col < w && row < h;
  };
  auto set = [&](const Vec2& p, Occupancy o) {
    int col = 0, row = 0;
    if (cellOf(p, col, row)) grid.cells[col + row * w] = o;
  };
  auto get = [&](int col, int row) {
    if (col < 0 || row < 0 || col >= w || row >= h) return Occupancy::kUnknown;
    return grid.cells[col + row * w];
  };
  const double W = c.width, H = c.height;
  auto isOuter = [&](const Wall& wall) {
    return (wall.a.x() == 0 && wall.b.x() == 0) || (wall.a.x() == W && wall.b.x() == W) ||
           (wall.a.y() == 0 && wall.b.y() == 0) || (wall.a.y() == H && wall.b.y() == H);
  };
  // Wall noise: a free cell beside a wall turns occupied now and then.
  std::vector<int> bumps;
  for (int row = 0; row < h; ++row) {
    for (int col = 0; col < w; ++col) {
      if (get(col, row) != Occupancy::kFree) continue;
      const bool besideWall =
          get(col + 1, row) == Occupancy::kOccupied || get(col - 1, row) == Occupancy::kOccupied ||
          get(col, row + 1) == Occupancy::kOccupied || get(col, row - 1) == Occupancy::kOccupied;
      if (besideWall && base::uniform01(rng) < 0.08) bumps.push_back(col + row * w);
    }
  }
  for (int cell : bumps) grid.cells[cell] = Occupancy::kOccupied;
  // Holes: a few cells of a wall, away from its ends, made free across the wall's thickness.
  std::vector<const Wall*> longWalls;
  for (const Wall& wall : m.walls) {
    if ((wall.b - wall.a).norm() >= 1.5) longWalls.push_back(&wall);
  }
  std::vector<Vec2> holeAt;
  for (int k = 0; k < c.holes && !longWalls.empty(); ++k) {
    // Holes 1 m apart (two that overlap would be one).
    const Wall* pick = nullptr;
    double at = 0.0;
    for (int tries = 0; tries < 10 && !pick; ++tries) {
      const Wall& wall = *longWalls[base::uniformIndex(rng, longWalls.size())];
      const double len = (wall.b - wall.a).norm();
      at = base::uniformReal(rng, 0.5, len - 0.5);
      const Vec2 p = wall.a + (wall.b - wall.a) * (at / len);
      if (std::all_of(holeAt.begin(), holeAt.end(),
                      [&](const Vec2& q) { return (q - p).norm() >= 1.0; })) {
        pick = &wall;
        holeAt.push_back(p);
      }
    }
    if (!pick) continue;
    const Wall& wall = *pick;
    const double len = (wall.b - wall.a).norm();
    const Vec2 d = (wall.b - wall.a) / len, nrm(-d.y(), d.x());
    const int cells = base::uniformInt(rng, 2, 6);
    for (int i = 0; i < cells; ++i) {
      for (double s = -0.1; s <= 0.1; s += res / 2) {
        set(wall.a + d * (at + (i - cells / 2.0 + 0.5) * res) + nrm * s, Occupancy::kFree);
      }
    }
    (isOuter(wall) ? out.outerHoles : out.innerHoles) += 1;
    out.holes.push_back(holeAt.back());
  }
  // Laser rays through the outer walls (glass): fans of three, 0.5-3 m into the unknown.
  std::vector<const Wall*> outer;
  for (const Wall& wall : m.walls) {
    if (isOuter(wall) && !(c.openBorder && wall.a.x() == W) && (wall.b - wall.a).norm() >= 1.0)
      outer.push_back(&wall);
  }
  for (int k = 0; k < c.rayFans && !outer.empty(); ++k) {
    const Wall& wall = *outer[base::uniformIndex(rng, outer.size())];
    const double len = (wall.b - wall.a).norm();
    const Vec2 d = (wall.b - wall.a) / len;
    const Vec2 p = wall.a + d * base::uniformReal(rng, 0.3, len - 0.3);
    // Outward normal: away from the middle of the floor.
    Vec2 nrm(-d.y(), d.x());
    if (nrm.dot(p - Vec2(W / 2, H / 2)) < 0) nrm = -nrm;
    const double base = std::atan2(nrm.y(), nrm.x()) + base::uniformReal(rng, -0.6, 0.6);
    for (int r = 0; r < 3; ++r) {
      const double a = base + (r - 1) * 0.12;
      const Vec2 dir(std::cos(a), std::sin(a)), side(-dir.y(), dir.x());
      const double length = base::uniformReal(rng, 0.5, 3.0);
      const int width = base::uniformInt(rng, 1, 2);
      for (double s = -0.3; s <= length; s += res / 2) {
        for (int wv = 0; wv < width; ++wv) set(p + dir * s + side * (wv * res), Occupancy::kFree);
      }
      ++out.rays;
    }
  }
  // Clutter in the rooms, at least 0.7 m from their walls (items are up to 0.4 m across).
  for (const GeneratedRoom& room : out.truth.rooms) {
    const Vec2 lo = room.lo + Vec2(0.7, 0.7), hi = room.hi - Vec2(1.1, 1.1);
    if (lo.x() >= hi.x() || lo.y() >= hi.y()) continue;
    std::vector<Vec2> placed;
    for (int k = 0; k < c.clutterPerRoom; ++k) {
      // Items 1 m apart (closer ones are one piece of furniture to the import).
      Vec2 p = Vec2::Zero();
      bool apart = false;
      for (int tries = 0; tries < 10 && !apart; ++tries) {
        p = Vec2(base::uniformReal(rng, lo.x(), hi.x()), base::uniformReal(rng, lo.y(), hi.y()));
        apart = std::all_of(placed.begin(), placed.end(),
                            [&](const Vec2& q) { return (q - p).norm() >= 1.0; });
      }
      if (!apart) continue;
      placed.push_back(p);
      const int kind = base::uniformInt(rng, 0, 2);
      if (kind == 0) {
        // A box up to 0.4 x 0.4 m.
        const double bw = base::uniformReal(rng, 0.1, 0.4), bh = base::uniformReal(rng, 0.1, 0.4);
        for (double x = 0; x <= bw; x += res / 2)
          for (double y = 0; y <= bh; y += res / 2) set(p + Vec2(x, y), Occupancy::kOccupied);
      } else if (kind == 1) {
        // Four chair legs.
        for (const Vec2& leg : {Vec2(0, 0), Vec2(0.4, 0), Vec2(0, 0.4), Vec2(0.4, 0.4)})
          set(p + leg, Occupancy::kOccupied);
      } else {
        set(p, Occupancy::kUnknown);
      }
      ++out.clutterBlobs;
    }
  }
  // An open border: keep only the columns west of the east outer wall.
  if (c.openBorder) {
    const int keep = static_cast<int>(std::floor((W - grid.origin.x()) / res + 1e-9)) - 1;
    OccupancyGrid cropped = grid;
    cropped.width = keep;
    cropped.cells.clear();
    for (int row = 0; row < h; ++row)
      for (int col = 0; col < keep; ++col) cropped.cells.push_back(grid.cells[col + row * w]);
    grid = std::move(cropped);
  }
  out.grid = std::move(grid);
  return out;
}

/// Writes a grid as map_server YAML + PGM (map_saver's grey levels: 254 free, 0 occupied,
/// 205 unknown); false and `error` set if a write fails.
inline bool writeSlamGrid(const OccupancyGrid& grid, const std::string& yamlPath,
                          std::string& error) {
  GrayImage im;
  im.width = grid.width;
  im.height = grid.height;
  for (Occupancy o : grid.cells) {
    im.pixels.push_back(o == Occupancy::kFree ? 254 : o == Occupancy::kOccupied ? 0 : 205);
  }
  const std::string pgm = yamlPath.substr(0, yamlPath.rfind('.')) + ".pgm";
  const std::string name = pgm.substr(pgm.rfind('/') + 1);
  if (!writeFileAtomic(pgm, encodePgm(im), error)) return false;
  const std::string yaml =
      "image: " + name + "\nmode: trinary\nresolution: " + formatShortest(grid.resolution) +
      "\norigin: [" + formatFloat(grid.origin.x()) + ", " + formatFloat(grid.origin.y()) +
      ", 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
  return writeFileAtomic(yamlPath, yaml, error);
}

}  // namespace engine::test
