// Writes a synthetic SLAM-like occupancy grid of a generated office (tests/engine/map/slam_grid.h)
// as map_server YAML + PGM, and the office it was drawn from as an rlpr-map:
//   slam_grid_tool SEED WIDTH HEIGHT OUT.yaml [TRUTH.json]
#include <cstdio>
#include <cstdlib>
#include <string>

#include "engine/map/map_io.h"
#include "tests/engine/map/slam_grid.h"

int main(int argc, char** argv) {
  if (argc != 5 && argc != 6) {
    std::fprintf(stderr, "usage: slam_grid_tool SEED WIDTH HEIGHT OUT.yaml [TRUTH.json]\n");
    return 2;
  }
  engine::test::SlamGridConfig c;
  c.seed = std::strtoull(argv[1], nullptr, 10);
  c.width = std::strtod(argv[2], nullptr);
  c.height = std::strtod(argv[3], nullptr);
  engine::GeneratorConfig g;
  g.width = c.width;
  g.height = c.height;
  if (const std::string e = engine::validateGeneratorConfig(g); !e.empty()) {
    std::fprintf(stderr, "slam_grid_tool: %s\n", e.c_str());
    return 2;
  }
  // More defects on larger floors: per 240 m² as many as on the default 20 x 12 m.
  const double scale = std::max(1.0, c.width * c.height / 240.0);
  c.rayFans = static_cast<int>(c.rayFans * scale);
  c.holes = static_cast<int>(c.holes * scale);
  const engine::test::SlamGrid s = engine::test::makeSlamGrid(c);
  std::string error;
  if (!engine::test::writeSlamGrid(s.grid, argv[4], error) ||
      (argc == 6 && !engine::saveMap(s.truth.map, argv[5], error))) {
    std::fprintf(stderr, "slam_grid_tool: %s\n", error.c_str());
    return 1;
  }
  const engine::Region& goal = s.truth.map.goals[0];
  std::printf(
      "wrote %s: %d x %d cells, %d inner and %d outer wall holes, %d rays, %d clutter items; "
      "goal %g,%g,%g\n",
      argv[4], s.grid.width, s.grid.height, s.innerHoles, s.outerHoles, s.rays, s.clutterBlobs,
      goal.center.x(), goal.center.y(), goal.radius);
  return 0;
}
