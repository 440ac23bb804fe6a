// The office generator: same seed, same bytes (pinned); 50 seeds on three floor sizes and three
// landmark densities all validate, every doorway lets the robot through, the goal is reachable
// from every free place; sizes, corridors, rooms and colour density follow the config; the
// episode cap rule.
#include "engine/map/generator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "engine/map/free_space.h"
#include "engine/map/map_check.h"
#include "engine/map/map_io.h"
#include "engine/map/shortest_path.h"
#include "map_builders.h"

namespace engine {
namespace {

uint64_t fnv1a(const std::string& s) {
  uint64_t h = 0xcbf29ce484222325ull;
  for (char c : s) {
    h ^= static_cast<uint8_t>(c);
    h *= 0x100000001b3ull;
  }
  return h;
}

GeneratorConfig sized(uint64_t seed, double w, double h) {
  GeneratorConfig c;
  c.seed = seed;
  c.width = w;
  c.height = h;
  return c;
}

TEST(Generator, SameSeedSameBytes) {
  const GeneratorConfig c = sized(7, 30, 15);
  const std::string a = mapToJson(generateOffice(c).map);
  EXPECT_EQ(a, mapToJson(generateOffice(c).map));
  EXPECT_NE(a, mapToJson(generateOffice(sized(8, 30, 15)).map));
  // Pinned: a sweep's maps must not change under it. This hash changes only if the generator
  // does (then say so in its commit) or if the platform maps the random numbers differently,
  // which base/random.h rules out.
  EXPECT_EQ(fnv1a(mapToJson(generateOffice(GeneratorConfig{}).map)), 8718610479285029192ull);
}

// Every generated map validates; doorways are at least the robot's diameter and open; no free
// place is cut off from the goal.
void expectSound(const GeneratedMap& g, const std::string& what) {
  const std::vector<MapProblem> problems = checkMap(g.map);
  for (const MapProblem& p : problems) ADD_FAILURE() << what << ": " << formatProblem(p);
  const double r = g.map.robot.radius;
  const FreeSpace free(g.map, 0.05, r);
  EXPECT_TRUE(free.enclosed()) << what;
  for (const FreeComponent& c : free.components())
    EXPECT_TRUE(c.touchesBorder || c.hasGoal)
        << what << ": a free area of " << c.area << " m² is cut off from the goal";
  ASSERT_FALSE(g.doors.empty()) << what;
  for (const GeneratedDoor& d : g.doors) {
    EXPECT_GE((d.b - d.a).norm(), 2.0 * r) << what;
    EXPECT_TRUE(free.isFree((d.a + d.b) / 2.0)) << what << ": door at " << d.a.transpose();
    // A real gap: wall pieces end at both sides of it.
    int ends = 0;
    for (const Wall& w : g.map.walls)
      for (const Vec2& p : {w.a, w.b}) ends += (p == d.a || p == d.b) ? 1 : 0;
    EXPECT_GE(ends, 2) << what;
  }
}

TEST(Generator, FiftySeedsOnThreeSizesAndDensitiesValidate) {
  struct Size {
    double w, h;
  };
  for (const Size s : {Size{20, 12}, Size{32, 18}, Size{50, 25}}) {
    for (uint64_t seed = 1; seed <= 50; ++seed) {
      GeneratorConfig c = sized(seed, s.w, s.h);
      // Densities in turn: the full scheme, sparse without jambs, dense with three colours.
      if (seed % 3 == 1) {
        c.density = 0.3;
        c.jambs = false;
      } else if (seed % 3 == 2) {
        c.colors = 3;
      }
      expectSound(generateOffice(c), "seed " + std::to_string(seed) + " " + std::to_string(s.w) +
                                         "x" + std::to_string(s.h));
    }
  }
}

TEST(Generator, LargerFloorsGetMoreCorridorsAndRooms) {
  const GeneratedMap small = generateOffice(sized(3, 20, 12));
  const GeneratedMap large = generateOffice(sized(3, 50, 25));
  EXPECT_EQ(small.corridors, 1);
  EXPECT_EQ(small.crossCorridors, 1);
  EXPECT_EQ(large.corridors, 2);
  EXPECT_EQ(large.crossCorridors, 3);
  EXPECT_GE(small.rooms.size(), 6u);
  EXPECT_GE(large.rooms.size(), 3 * small.rooms.size());
  // The walls span the floor.
  double maxX = 0, maxY = 0;
  for (const Wall& w : large.map.walls) {
    maxX = std::max({maxX, w.a.x(), w.b.x()});
    maxY = std::max({maxY, w.a.y(), w.b.y()});
  }
  EXPECT_EQ(maxX, 50.0);
  EXPECT_EQ(maxY, 25.0);
  // Rooms at least 3 m wide and 3.5 m deep, and the goal inside its room.
  for (const GeneratedRoom& r : large.rooms) {
    EXPECT_GE(r.hi.x() - r.lo.x(), 3.0);
    EXPECT_GE(r.hi.y() - r.lo.y(), 3.5);
  }
  const GeneratedRoom& g = large.rooms[static_cast<size_t>(large.goalRoom)];
  const Vec2 goal = large.map.goals.at(0).center;
  EXPECT_TRUE(goal.x() > g.lo.x() && goal.x() < g.hi.x() && goal.y() > g.lo.y() &&
              goal.y() < g.hi.y());
}

TEST(Generator, RoomsAsAskedWhereTheyFit) {
  GeneratorConfig c = sized(5, 30, 15);
  c.rooms = 12;
  EXPECT_EQ(generateOffice(c).rooms.size(), 12u);
  c.rooms = 400;  // more than fit: one per 3 m of room row at most
  const GeneratedMap g = generateOffice(c);
  EXPECT_LT(g.rooms.size(), 400u);
  for (const GeneratedRoom& r : g.rooms) EXPECT_GE(r.hi.x() - r.lo.x(), 3.0);
}

// The share of coloured pieces and the colours used follow density, jambs and colors.
TEST(Generator, LandmarkDensityAndColourRepeats) {
  auto share = [](const GeneratedMap& g) {
    return static_cast<double>(g.coloredWalls) / static_cast<double>(g.map.walls.size());
  };
  GeneratorConfig c = sized(11, 30, 15);
  const GeneratedMap full = generateOffice(c);
  c.density = 0.3;
  const GeneratedMap sparse = generateOffice(c);
  c.jambs = false;
  const GeneratedMap noJambs = generateOffice(c);
  c.density = 0.0;
  const GeneratedMap plain = generateOffice(c);
  EXPECT_GT(share(full), 0.45);
  EXPECT_LT(share(sparse), share(full) - 0.15);
  EXPECT_LT(noJambs.coloredWalls, sparse.coloredWalls);
  EXPECT_EQ(plain.coloredWalls, 0);
  for (const Wall& w : plain.map.walls) EXPECT_EQ(w.color, 0);
  c = sized(11, 30, 15);
  c.colors = 2;
  std::set<int> used;
  for (const Wall& w : generateOffice(c).map.walls) used.insert(w.color);
  EXPECT_EQ(used, (std::set<int>{0, 1, 2}));
}

// With the full scheme every room of the south row has its own coloured back wall, one piece
// from partition to partition (two neighbours of one colour would have merged into one piece),
// and every main door has two jambs of different colours.
TEST(Generator, NeighbouringBackWallsAndJambPairsDiffer) {
  const GeneratedMap g = generateOffice(sized(2, 30, 15));
  // Pieces run along +x or +y: the one starting at p, the one ending at p.
  auto starting = [&](const Vec2& p) -> const Wall* {
    for (const Wall& w : g.map.walls)
      if (w.a == p) return &w;
    return nullptr;
  };
  auto ending = [&](const Vec2& p) -> const Wall* {
    for (const Wall& w : g.map.walls)
      if (w.b == p) return &w;
    return nullptr;
  };
  for (const GeneratedRoom& r : g.rooms) {
    if (r.lo.y() != 0.0) continue;
    const Wall* back = nullptr;
    for (const Wall& w : g.map.walls)
      if (w.a == r.lo && w.b.y() == 0.0) back = &w;
    ASSERT_NE(back, nullptr);
    EXPECT_NE(back->color, 0);
    EXPECT_DOUBLE_EQ((back->b - back->a).norm(), r.hi.x() - r.lo.x()) << r.lo.transpose();
  }
  int checked = 0;
  for (const GeneratedDoor& d : g.doors) {
    if (d.inner) continue;
    const Wall* left = ending(d.a);
    const Wall* right = starting(d.b);
    ASSERT_TRUE(left && right);
    EXPECT_DOUBLE_EQ((left->b - left->a).norm(), 0.75);
    EXPECT_DOUBLE_EQ((right->b - right->a).norm(), 0.75);
    EXPECT_NE(left->color, 0);
    EXPECT_NE(left->color, right->color) << d.a.transpose();
    ++checked;
  }
  EXPECT_EQ(checked, static_cast<int>(g.rooms.size()));
}

// Density, colours and jambs change only the colours: the rooms, doors, goal and landmark
// places of one seed and size stay, so a density sweep compares the same floor plan.
TEST(Generator, DensityChangesOnlyTheColours) {
  GeneratorConfig dense = sized(3, 35, 18);
  GeneratorConfig sparse = dense;
  sparse.density = 0.2;
  sparse.colors = 3;
  sparse.jambs = false;
  const GeneratedMap a = generateOffice(dense), b = generateOffice(sparse);
  ASSERT_EQ(a.rooms.size(), b.rooms.size());
  for (size_t i = 0; i < a.rooms.size(); ++i) {
    EXPECT_EQ(a.rooms[i].lo, b.rooms[i].lo) << "room " << i;
    EXPECT_EQ(a.rooms[i].hi, b.rooms[i].hi) << "room " << i;
  }
  ASSERT_EQ(a.doors.size(), b.doors.size());
  for (size_t i = 0; i < a.doors.size(); ++i) {
    EXPECT_EQ(a.doors[i].a, b.doors[i].a) << "door " << i;
    EXPECT_EQ(a.doors[i].b, b.doors[i].b) << "door " << i;
  }
  EXPECT_EQ(a.goalRoom, b.goalRoom);
  ASSERT_EQ(a.map.landmarks.size(), b.map.landmarks.size());
  for (size_t i = 0; i < a.map.landmarks.size(); ++i)
    EXPECT_EQ(a.map.landmarks[i].pos, b.map.landmarks[i].pos) << "landmark " << i;
  EXPECT_GT(a.coloredWalls, b.coloredWalls);
  EXPECT_NEAR(episodeCap(a.map).longestPath, episodeCap(b.map).longestPath, 1e-9);
}

TEST(Generator, ValidationNamesTheFlag) {
  GeneratorConfig c;
  c.width = 7;
  EXPECT_EQ(validateGeneratorConfig(c), "size: width: 7 is outside [12, 100]");
  c = {};
  c.doorWidth = 0.3;
  EXPECT_EQ(validateGeneratorConfig(c), "door-width: 0.3 is outside [0.4, 2]");
  c = {};
  c.height = 10;
  c.corridors = 2;
  EXPECT_EQ(validateGeneratorConfig(c),
            "size: height 10 m holds no 2 corridor(s) of 2 m with rooms of 3.5 m between them "
            "(needs 14.5 m)");
  EXPECT_EQ(validateGeneratorConfig(GeneratorConfig{}), "");
}

TEST(EpisodeCap, LongestShortestPathOverTheStepTimesTheFactor) {
  // A 10 m x 1 m corridor, goal disc r 0.5 at its east end. The farthest free probe centre is
  // (0.375, 0.375) (or y 0.625): sqrt(9.125² + 0.125²) - 0.5 = 8.626 m from the goal.
  Map m;
  test::addBox(m, 0, 0, 10, 1);
  m.goals.push_back(test::discAt(9.5, 0.5, 0.5));
  const EpisodeCap cap = episodeCap(m);
  EXPECT_NEAR(cap.longestPath, std::hypot(9.125, 0.125) - 0.5, 0.06);
  EXPECT_EQ(cap.maxSteps, static_cast<int>(std::ceil(17.0 * cap.longestPath / 0.25)));
  EpisodeCapConfig twice;
  twice.factor = 34.0;
  EXPECT_EQ(episodeCap(m, twice).maxSteps,
            static_cast<int>(std::ceil(34.0 * cap.longestPath / 0.25)));
}

}  // namespace
}  // namespace engine
