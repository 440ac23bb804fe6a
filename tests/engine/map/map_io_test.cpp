#include "engine/map/map_io.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "tests/engine/map/map_equal.h"
#include "tests/engine/map/temp_dir.h"

namespace engine {
namespace {

using test::readBytes;
using test::sameMap;
using test::TempDir;
using test::writeBytes;

Region disc(double x, double y, double r) {
  Region g;
  g.kind = Region::Kind::kDisc;
  g.center = Vec2(x, y);
  g.radius = r;
  return g;
}

Region polygon(std::vector<Vec2> pts) {
  Region p;
  p.polygon = std::move(pts);
  return p;
}

// A map with numbers that do not print exactly in few digits.
Map awkwardMap() {
  Map m;
  m.name = "awk \"ward\" \\ map";
  m.palette = {{1, 2, 3}, {255, 0, 128}, {9, 99, 199}};
  m.walls.push_back({Vec2(0.1, 1.0 / 3.0), Vec2(1e-7, -2.5e10), 0});
  m.walls.push_back({Vec2(123456.789, std::nextafter(1.0, 2.0)), Vec2(-0.0, 5.0), 3});
  m.walls.push_back({Vec2(std::numeric_limits<double>::denorm_min(), 1e300), Vec2(2, 2), 1});
  m.landmarks.push_back({7, Vec2(0.7, 0.3), 2});
  m.landmarks.push_back({-3, Vec2(1e-3, 3e3), 3});
  m.starts.push_back(polygon({Vec2(0, 0), Vec2(1.1, 0), Vec2(0.55, 2.2)}));
  m.starts.push_back(disc(5.5, 6.25, 0.125));
  m.goals.push_back(disc(18.0, 10.0, 1.0 / 7.0));
  m.goals.push_back(polygon({Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1)}));
  m.robot.radius = 0.25;
  return m;
}

TEST(MapIo, RoundTripIsExact) {
  const Map m = awkwardMap();
  const std::string text = mapToJson(m);
  std::string error;
  std::optional<Map> back = parseMap(text, "mem.json", error);
  ASSERT_TRUE(back) << error;
  EXPECT_TRUE(sameMap(m, *back));
  EXPECT_EQ(mapToJson(*back), text);
  EXPECT_TRUE(std::signbit(back->walls[1].b.x())) << "-0.0 keeps its sign";
}

TEST(MapIo, CanonicalTextLayout) {
  Map m;
  m.name = "tiny";
  m.palette = {{230, 25, 75}};
  m.walls.push_back({Vec2(0, 0), Vec2(20, 0), 0});
  m.walls.push_back({Vec2(20, 0), Vec2(20, 12.5), 1});
  m.landmarks.push_back({1, Vec2(4, 6), 1});
  m.goals.push_back(disc(18, 10, 1));
  EXPECT_EQ(mapToJson(m),
            "{\n"
            "  \"format\": \"rlpr-map\",\n"
            "  \"version\": 1,\n"
            "  \"name\": \"tiny\",\n"
            "  \"units\": \"m\",\n"
            "  \"palette\": [\n"
            "    [230, 25, 75]\n"
            "  ],\n"
            "  \"walls\": [\n"
            "    {\"a\": [0.0, 0.0], \"b\": [20.0, 0.0], \"color\": 0},\n"
            "    {\"a\": [20.0, 0.0], \"b\": [20.0, 12.5], \"color\": 1}\n"
            "  ],\n"
            "  \"landmarks\": [\n"
            "    {\"id\": 1, \"pos\": [4.0, 6.0], \"color\": 1}\n"
            "  ],\n"
            "  \"starts\": [],\n"
            "  \"goals\": [\n"
            "    {\"disc\": {\"center\": [18.0, 10.0], \"radius\": 1.0}}\n"
            "  ],\n"
            "  \"robot\": {\"radius\": 0.2}\n"
            "}\n");
}

TEST(MapIo, ReadsTheFormatDocumentExample) {
  const std::string text = R"({
  "format": "rlpr-map",
  "version": 1,
  "name": "office",
  "units": "m",
  "palette": [[230, 25, 75], [60, 180, 75], [255, 225, 25], [0, 130, 200],
              [245, 130, 48], [145, 30, 180], [70, 240, 240]],
  "walls": [
    {"a": [0.0, 0.0], "b": [20.0, 0.0], "color": 0},
    {"a": [20.0, 0.0], "b": [20.0, 12.0], "color": 3}
  ],
  "landmarks": [
    {"id": 1, "pos": [4.0, 6.0], "color": 2}
  ],
  "starts": [
    {"polygon": [[1.0, 1.0], [8.0, 1.0], [8.0, 3.0], [1.0, 3.0]]}
  ],
  "goals": [
    {"disc": {"center": [18.0, 10.0], "radius": 1.0}}
  ],
  "robot": {"radius": 0.2}
})";
  std::string error;
  std::optional<Map> m = parseMap(text, "doc.json", error);
  ASSERT_TRUE(m) << error;
  EXPECT_EQ(m->name, "office");
  EXPECT_EQ(m->palette, defaultPalette());
  ASSERT_EQ(m->walls.size(), 2u);
  EXPECT_EQ(m->walls[1].b, Vec2(20, 12));
  EXPECT_EQ(m->walls[1].color, 3);
  ASSERT_EQ(m->landmarks.size(), 1u);
  EXPECT_EQ(m->landmarks[0].id, 1);
  EXPECT_EQ(m->landmarks[0].color, 2);
  ASSERT_EQ(m->starts.size(), 1u);
  EXPECT_EQ(m->starts[0].kind, Region::Kind::kPolygon);
  EXPECT_EQ(m->starts[0].polygon.size(), 4u);
  ASSERT_EQ(m->goals.size(), 1u);
  EXPECT_EQ(m->goals[0].kind, Region::Kind::kDisc);
  EXPECT_EQ(m->goals[0].radius, 1.0);
  EXPECT_EQ(m->robot.radius, 0.2);
}

TEST(MapIo, OptionalKeysTakeDefaults) {
  const std::string text = R"({"format": "rlpr-map", "version": 1,
    "walls": [{"a": [0, 0], "b": [1, 0]}],
    "goals": [{"disc": {"center": [0, 1], "radius": 0.5}}]})";
  std::string error;
  std::optional<Map> m = parseMap(text, "min.json", error);
  ASSERT_TRUE(m) << error;
  EXPECT_EQ(m->name, "");
  EXPECT_EQ(m->palette, defaultPalette());
  EXPECT_EQ(m->walls[0].color, 0);
  EXPECT_TRUE(m->landmarks.empty());
  EXPECT_TRUE(m->starts.empty());
  EXPECT_EQ(m->robot.radius, RobotParams{}.radius);
  // An explicitly empty palette allows plain walls only.
  const std::string empty = R"({"format": "rlpr-map", "version": 1, "palette": [],
    "walls": [{"a": [0, 0], "b": [1, 0], "color": 0}],
    "goals": [{"disc": {"center": [0, 1], "radius": 0.5}}]})";
  m = parseMap(empty, "empty.json", error);
  ASSERT_TRUE(m) << error;
  EXPECT_TRUE(m->palette.empty());
}

TEST(MapIo, GoalsOptionalOnlyWhenAsked) {
  const std::string text = R"({"format": "rlpr-map", "version": 1,
    "walls": [{"a": [0, 0], "b": [1, 0]}]})";
  std::string error;
  EXPECT_FALSE(parseMap(text, "x.json", error));
  EXPECT_EQ(error, "x.json: goals: missing (at least one goal is required)");
  MapReadOptions lenient;
  lenient.requireGoal = false;
  std::optional<Map> m = parseMap(text, "x.json", error, lenient);
  ASSERT_TRUE(m) << error;
  EXPECT_TRUE(m->goals.empty());
}

TEST(MapIo, SaveLoadRoundTripAndStemName) {
  TempDir dir;
  Map m = awkwardMap();
  std::string error;
  const std::string path = dir.file("awk.json");
  ASSERT_TRUE(saveMap(m, path, error)) << error;
  EXPECT_EQ(dir.listing(), "awk.json");
  std::optional<Map> back = loadMap(path, error);
  ASSERT_TRUE(back) << error;
  EXPECT_TRUE(sameMap(m, *back));
  // A map without a name is named after its file.
  m.name = "";
  ASSERT_TRUE(saveMap(m, dir.file("stem-name.json"), error)) << error;
  back = loadMap(dir.file("stem-name.json"), error);
  ASSERT_TRUE(back) << error;
  EXPECT_EQ(back->name, "stem-name");
}

TEST(MapIo, SaveFailuresLeaveOldFile) {
  TempDir dir;
  std::string error;
  const std::string missing = dir.file("no/such/folder/m.json");
  EXPECT_FALSE(saveMap(awkwardMap(), missing, error));
  EXPECT_EQ(error, "cannot write '" + missing + "': No such file or directory");
  EXPECT_EQ(dir.listing(), "");

  const std::string path = dir.file("m.json");
  writeBytes(path, "old");
  Map bad = awkwardMap();
  bad.walls[2].b.y() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(saveMap(bad, path, error));
  EXPECT_EQ(error, "cannot save '" + path + "': walls[2] holds a non-finite number");
  EXPECT_EQ(readBytes(path), "old");
  EXPECT_EQ(dir.listing(), "m.json");
}

TEST(MapIo, NonFiniteNumbersAreWrittenAsNull) {
  Map m = awkwardMap();
  m.robot.radius = std::numeric_limits<double>::infinity();
  const std::string text = mapToJson(m);
  EXPECT_NE(text.find("\"robot\": {\"radius\": null}"), std::string::npos);
  std::string error;
  EXPECT_FALSE(parseMap(text, "inf.json", error));
  EXPECT_EQ(error, "inf.json: robot.radius: expected a number");
}

TEST(MapIo, LoadMissingFileNamesIt) {
  std::string error;
  EXPECT_FALSE(loadMap("/nonexistent/dir/x.json", error));
  EXPECT_EQ(error, "/nonexistent/dir/x.json: cannot open: No such file or directory");
}

}  // namespace
}  // namespace engine
