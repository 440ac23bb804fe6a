#include "app/lab/grid_census.h"

#include <algorithm>
#include <array>
#include <unordered_set>

#include "app/lab/perception.h"
#include "engine/map/free_space.h"
#include "rl/tile_coding.h"

namespace lab {

namespace {

// The perception of representation repr (default settings otherwise) on map.
std::unique_ptr<Perception> censusPerception(const engine::Map& map, rl::ObserverKind repr,
                                             std::string& error) {
  TrainConfig c;
  c.repr = repr;
  return Perception::create(map, c, error);
}

// 64-bit hash of a set of tile ids (in tiling order, so equal sets hash equal).
uint64_t tileSetKey(const uint32_t* ids, int n) {
  uint64_t h = 0xcbf29ce484222325ull;
  for (int i = 0; i < n; ++i) {
    h ^= ids[i];
    h *= 0x100000001b3ull;
  }
  return h;
}

}  // namespace

bool stateCensus(const engine::Map& map, const GridWorld& world, double cell, int headings,
                 StateCensus& out, std::string& error) {
  out = StateCensus{};
  out.cell = cell;
  out.headings = headings;
  out.gridCells = static_cast<size_t>(world.mdp.cells());
  auto leRlpr = censusPerception(map, rl::ObserverKind::kLeRlpr, error);
  if (!leRlpr) return false;
  ObservationCensus census;
  if (!observationCensus(*leRlpr, cell, headings, census, error)) return false;
  out.poses = census.poses;
  out.leRlpr = census.distinct;
  out.leRlprTask = census.distinctTask;
  out.leRlprStructure = census.distinctStructure;
  // The metric baseline at the same poses (observationCensus visits the same free cells).
  auto metric = censusPerception(map, rl::ObserverKind::kMetric, error);
  if (!metric) return false;
  const rl::TileConfig& tiles = metric->config().agent.tiles;
  out.tilings = tiles.numTilings;
  engine::FreeSpace free(map, cell, map.robot.radius);
  std::unordered_set<uint64_t> sets, touched;
  engine::Percept percept;
  rl::Observation obs;
  std::array<uint32_t, rl::kMaxActiveFeatures> ids{};
  for (int c : free.freeCells()) {
    const engine::Vec2 p = free.cellCenter(c);
    for (int h = 0; h < headings; ++h) {
      metric->observeAt(engine::Pose{p.x(), p.y(), 2.0 * engine::kPi * h / headings}, percept, obs);
      const int n = rl::tileIndices(tiles, obs.c.data(), obs.nc, ids.data());
      sets.insert(tileSetKey(ids.data(), n));
      // A tile is a (tiling, index) pair: the same index in two tilings is two tiles.
      for (int t = 0; t < n; ++t)
        touched.insert((static_cast<uint64_t>(t) << 32) | ids[static_cast<size_t>(t)]);
    }
  }
  out.metricTileSets = sets.size();
  out.metricTiles = touched.size();
  return true;
}

}  // namespace lab
