#include "engine/map/auto_landmarks.h"

#include <gtest/gtest.h>

#include <set>

#include "engine/map/building_import.h"
#include "engine/map/generator.h"
#include "engine/map/map_check.h"
#include "engine/map/map_io.h"
#include "rlpr_paths.h"
#include "tests/engine/map/slam_grid.h"

namespace engine {
namespace {

Map plainOffice(uint64_t seed, double w = 20, double h = 12) {
  GeneratorConfig g;
  g.seed = seed;
  g.width = w;
  g.height = h;
  g.density = 0.0;
  return generateOffice(g).map;
}

// The cleaned import of a synthetic SLAM grid, with the office's goal.
Map importedOffice(uint64_t seed) {
  test::SlamGridConfig c;
  c.seed = seed;
  const test::SlamGrid s = test::makeSlamGrid(c);
  BuildingImportOptions o;
  o.inside = s.truth.map.goals[0].center;
  BuildingImportReport report;
  std::string error;
  std::optional<Map> m = cleanOccupancyToMap(s.grid, "slam", o, report, error);
  EXPECT_TRUE(m) << error;
  if (!m) return Map{};
  m->goals = s.truth.map.goals;
  return *m;
}

// Every room has a coloured back wall, the map still validates, its walls cover the same
// lines, and rooms joined by a door have different back colours.
void expectScheme(const Map& in, const AutoLandmarkResult& r) {
  EXPECT_TRUE(noErrors(checkMap(r.map)));
  int rooms = 0, corridors = 0;
  for (const AutoPlace& p : r.places) {
    if (p.corridor) {
      ++corridors;
      continue;
    }
    ++rooms;
    EXPECT_NE(p.backColor, 0) << "room at " << p.centre.transpose() << " has no landmark";
  }
  EXPECT_GE(rooms, 4);
  EXPECT_GE(corridors, 1);
  EXPECT_GE(r.jambPairs, 4);
  EXPECT_GE(r.corridorEnds, 2);
  for (const AutoDoor& d : r.doors) {
    const AutoPlace& a = r.places[d.a];
    const AutoPlace& b = r.places[d.b];
    if (!a.corridor && !b.corridor) {
      EXPECT_NE(a.backColor, b.backColor) << d.centre.transpose();
    }
  }
  double lenIn = 0.0, lenOut = 0.0;
  for (const Wall& w : in.walls) lenIn += (w.b - w.a).norm();
  for (const Wall& w : r.map.walls) lenOut += (w.b - w.a).norm();
  EXPECT_NEAR(lenIn, lenOut, 1e-6 * lenIn);
  EXPECT_GT(r.coloredWalls, 0);
  EXPECT_EQ(r.map.goals.size(), in.goals.size());
  EXPECT_EQ(r.map.landmarks.size(), in.landmarks.size());
}

// Coloured pieces that meet at a corner have different colours. Pieces that continue each other
// (within 37 degrees) may share one: in an imported map one landmark can span several walls (a
// face simplified into two segments, the faces of a thick jamb). On one straight wall equal
// neighbours are merged into one piece, so there different pieces always differ.
void expectTouchingPiecesDiffer(const Map& m) {
  for (size_t i = 0; i < m.walls.size(); ++i) {
    for (size_t j = i + 1; j < m.walls.size(); ++j) {
      const Wall& a = m.walls[i];
      const Wall& b = m.walls[j];
      if (a.color == 0 || a.color != b.color) continue;
      if (distanceSegmentSegment(a.a, a.b, b.a, b.b) > 0.01) continue;
      const Vec2 da = (a.b - a.a).normalized(), db = (b.b - b.a).normalized();
      if (std::abs(da.dot(db)) >= 0.8) continue;
      ADD_FAILURE() << "colour " << a.color << " twice at " << a.a.transpose() << " / "
                    << b.a.transpose() << " (parallel " << std::abs(da.dot(db)) << ")";
    }
  }
}

TEST(AutoLandmarks, GeneratedOfficesGetTheScheme) {
  for (uint64_t seed : {1, 2, 3, 4}) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const Map in = plainOffice(seed);
    AutoLandmarkConfig c;
    const AutoLandmarkResult r = autoLandmarks(in, c);
    expectScheme(in, r);
    expectTouchingPiecesDiffer(r.map);
  }
}

TEST(AutoLandmarks, LargeGeneratedOffice) {
  const Map in = plainOffice(7, 48, 24);
  const AutoLandmarkResult r = autoLandmarks(in, {});
  expectScheme(in, r);
  expectTouchingPiecesDiffer(r.map);
  EXPECT_GE(r.posters, 1);
}

TEST(AutoLandmarks, ImportedSlamOfficesGetTheScheme) {
  for (uint64_t seed : {1, 2, 3}) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const Map in = importedOffice(seed);
    const AutoLandmarkResult r = autoLandmarks(in, {});
    expectScheme(in, r);
    expectTouchingPiecesDiffer(r.map);
  }
}

TEST(AutoLandmarks, ShippedOfficeIsRecoloured) {
  std::string error;
  std::optional<Map> in = loadMap(RLPR_SOURCE_DIR "/maps/office.json", error);
  ASSERT_TRUE(in) << error;
  const AutoLandmarkResult r = autoLandmarks(*in, {});
  expectScheme(*in, r);
  // The default office: 8 rooms, one corridor system, corridor ends west, east and north.
  int rooms = 0;
  for (const AutoPlace& p : r.places) rooms += p.corridor ? 0 : 1;
  EXPECT_EQ(rooms, 8);
  EXPECT_EQ(r.corridorEnds, 3);
}

// The other shipped floors: a corridor system with crossings and wide openings (real-office's
// open plan joins its corridors) is still one corridor, and its doors get jambs.
TEST(AutoLandmarks, ShippedFloorsFindTheirCorridors) {
  for (const char* name : {"office-unseen.json", "real-office.json"}) {
    SCOPED_TRACE(name);
    std::string error;
    std::optional<Map> in = loadMap(std::string(RLPR_SOURCE_DIR "/maps/") + name, error);
    ASSERT_TRUE(in) << error;
    const AutoLandmarkResult r = autoLandmarks(*in, {});
    EXPECT_TRUE(noErrors(checkMap(r.map)));
    int corridors = 0;
    for (const AutoPlace& p : r.places) {
      corridors += p.corridor ? 1 : 0;
      if (!p.corridor) {
        EXPECT_NE(p.backColor, 0) << p.centre.transpose();
      }
    }
    EXPECT_EQ(corridors, 1);
    EXPECT_GE(r.jambPairs, 5);
    EXPECT_GE(r.corridorEnds, 1);
    expectTouchingPiecesDiffer(r.map);
  }
}

TEST(AutoLandmarks, SameSeedSameMapOtherSeedOtherColours) {
  const Map in = plainOffice(2);
  AutoLandmarkConfig c;
  c.seed = 5;
  const std::string a = mapToJson(autoLandmarks(in, c).map);
  EXPECT_EQ(a, mapToJson(autoLandmarks(in, c).map));
  std::set<std::string> other;
  for (uint64_t s : {1, 2, 3, 4}) {
    c.seed = s;
    other.insert(mapToJson(autoLandmarks(in, c).map));
  }
  other.insert(a);
  EXPECT_GE(other.size(), 4u);
}

TEST(AutoLandmarks, FewerColoursStillDistinctNeighbours) {
  const Map in = plainOffice(3);
  AutoLandmarkConfig c;
  c.colors = 3;
  const AutoLandmarkResult r = autoLandmarks(in, c);
  std::set<int> used;
  for (const Wall& w : r.map.walls) used.insert(w.color);
  EXPECT_EQ(used, (std::set<int>{0, 1, 2, 3}));
  expectTouchingPiecesDiffer(r.map);
}

TEST(AutoLandmarks, ConfigErrorsNameTheFlag) {
  const Map in = plainOffice(1);
  AutoLandmarkConfig c;
  c.colors = 9;
  EXPECT_EQ(validateAutoLandmarkConfig(c, in), "colors: 9 is outside [1, 7]");
  c = {};
  c.jambLength = 0;
  EXPECT_EQ(validateAutoLandmarkConfig(c, in), "jamb-length: 0 is outside [0.25, 1.5]");
  c = {};
  c.doorWidth = std::nan("");
  EXPECT_EQ(validateAutoLandmarkConfig(c, in).rfind("door-width: ", 0), 0u);
  EXPECT_EQ(validateAutoLandmarkConfig({}, in), "");
}

}  // namespace
}  // namespace engine
