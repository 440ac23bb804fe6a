// Every rejection names the file and the JSON path (or line and column) of what is wrong.
#include <gtest/gtest.h>

#include <map>
#include <utility>
#include <vector>

#include "engine/map/map_io.h"

namespace engine {
namespace {

// A valid map as ordered (key, JSON text) pairs; cases replace or drop single keys.
using Fields = std::vector<std::pair<std::string, std::string>>;

Fields validFields() {
  return {{"format", "\"rlpr-map\""},
          {"version", "1"},
          {"name", "\"t\""},
          {"units", "\"m\""},
          {"palette", "[[230, 25, 75], [60, 180, 75], [255, 225, 25]]"},
          {"walls",
           "[{\"a\": [0, 0], \"b\": [4, 0], \"color\": 1}, "
           "{\"a\": [4, 0], \"b\": [4, 4], \"color\": 0}, "
           "{\"a\": [4, 4], \"b\": [0, 4], \"color\": 2}, "
           "{\"a\": [0, 4], \"b\": [0, 0], \"color\": 3}]"},
          {"landmarks",
           "[{\"id\": 1, \"pos\": [1, 1], \"color\": 1}, "
           "{\"id\": 2, \"pos\": [3, 3], \"color\": 2}]"},
          {"starts", "[{\"polygon\": [[0.5, 0.5], [1.5, 0.5], [1.5, 1.5]]}]"},
          {"goals", "[{\"disc\": {\"center\": [3, 3], \"radius\": 0.5}}]"},
          {"robot", "{\"radius\": 0.2}"}};
}

std::string join(const Fields& f) {
  std::string s = "{\n";
  for (size_t i = 0; i < f.size(); ++i)
    s += "  \"" + f[i].first + "\": " + f[i].second + (i + 1 < f.size() ? ",\n" : "\n");
  return s + "}\n";
}

// The valid map with `key` set to `value` (appended if new); an empty value drops the key.
std::string with(const std::string& key, const std::string& value) {
  Fields f = validFields();
  bool found = false;
  for (auto it = f.begin(); it != f.end(); ++it) {
    if (it->first != key) continue;
    found = true;
    if (value.empty()) {
      f.erase(it);
    } else {
      it->second = value;
    }
    break;
  }
  if (!found) f.push_back({key, value});
  return join(f);
}

// "[a, b, ...]", built by appending (GCC 12 warns falsely on "[" + std::string chains).
std::string array(const std::vector<std::string>& items) {
  std::string s = "[";
  for (size_t i = 0; i < items.size(); ++i) {
    if (i) s += ", ";
    s += items[i];
  }
  return s += "]";
}

struct Case {
  const char* what;
  std::string text;
  std::string error;
};

std::vector<Case> cases() {
  const std::string w = "{\"a\": [0, 0], \"b\": [4, 0], \"color\": 1}";
  return {
      {"syntax error", "{\n  \"format\": \"rlpr-map\",\n  \"version\": tru\n}",
       "maps/x.json:3:17: syntax error while parsing value - invalid literal; last read: "
       "'\"version\": tru<U+000A>'"},
      {"empty file", "",
       "maps/x.json:1:1: syntax error while parsing value - unexpected end of input; expected "
       "'[', '{', or a literal"},
      {"trailing comma", "{\"format\": \"rlpr-map\",}",
       "maps/x.json:1:23: syntax error while parsing object key - unexpected '}'; expected "
       "string literal"},
      {"trailing garbage", with("robot", "{\"radius\": 0.2}") + "x",
       "maps/x.json:13:1: syntax error while parsing value - invalid literal; last read: "
       "'0.2}<U+000A>}<U+000A>x'; expected end of input"},
      {"NaN literal", with("robot", "{\"radius\": NaN}"),
       "maps/x.json:11:23: syntax error while parsing value - invalid literal; last read: "
       "'\"radius\": N'"},
      {"huge literal", with("robot", "{\"radius\": 1e400}"),
       "maps/x.json:11:27: number overflow parsing '1e400'"},
      {"NaN as a string", with("robot", "{\"radius\": \"NaN\"}"),
       "maps/x.json: robot.radius: expected a number"},
      {"top level array", "[1, 2]", "maps/x.json: expected a JSON object at the top level"},
      {"format missing", with("format", ""),
       "maps/x.json: format: missing (expected \"rlpr-map\")"},
      {"wrong format", with("format", "\"geojson\""), "maps/x.json: format: expected \"rlpr-map\""},
      {"version missing", with("version", ""), "maps/x.json: version: missing (expected 1)"},
      {"version 2", with("version", "2"),
       "maps/x.json: version: unsupported version 2 (this reader reads 1)"},
      {"version as string", with("version", "\"1\""), "maps/x.json: version: expected an integer"},
      {"version as float", with("version", "1.0"), "maps/x.json: version: expected an integer"},
      {"unknown top-level key", with("colour", "1"), "maps/x.json: unknown key 'colour'"},
      {"duplicate key", with("walls", "[{\"a\": [0, 0], \"b\": [4, 0], \"a\": [1, 1]}]"),
       "maps/x.json: walls[0]: duplicate key 'a'"},
      {"duplicate top-level key", with("name", "\"t\", \"name\": \"u\""),
       "maps/x.json: duplicate key 'name'"},
      {"name not a string", with("name", "3"), "maps/x.json: name: expected a string"},
      {"units not metres", with("units", "\"cm\""), "maps/x.json: units: expected \"m\" (metres)"},
      {"palette not an array", with("palette", "{}"), "maps/x.json: palette: expected an array"},
      {"palette entry short", with("palette", "[[1, 2, 3], [1, 2]]"),
       "maps/x.json: palette[1]: expected [r, g, b] with integers 0..255"},
      {"palette channel 256", with("palette", "[[1, 2, 256]]"),
       "maps/x.json: palette[0]: expected [r, g, b] with integers 0..255"},
      {"palette channel negative", with("palette", "[[1, -2, 3]]"),
       "maps/x.json: palette[0]: expected [r, g, b] with integers 0..255"},
      {"palette channel fraction", with("palette", "[[1, 2.5, 3]]"),
       "maps/x.json: palette[0]: expected [r, g, b] with integers 0..255"},
      {"palette of 16", with("palette", array(std::vector<std::string>(16, "[1, 2, 3]"))),
       "maps/x.json: palette: at most 15 colours, got 16"},
      {"walls missing", with("walls", ""), "maps/x.json: walls: missing"},
      {"walls not an array", with("walls", "{}"), "maps/x.json: walls: expected an array"},
      {"wall not an object", with("walls", array({w, "[0, 1]"})),
       "maps/x.json: walls[1]: expected an object"},
      {"wall end missing", with("walls", array({w, "{\"a\": [0, 0]}"})),
       "maps/x.json: walls[1].b: missing"},
      {"wall end with 3 numbers",
       with("walls", array({w, w, w, "{\"a\": [0, 0], \"b\": [1, 2, 3]}"})),
       "maps/x.json: walls[3].b: expected [x, y]"},
      {"wall point with a string", with("walls", "[{\"a\": [\"NaN\", 0], \"b\": [1, 0]}]"),
       "maps/x.json: walls[0].a: expected [x, y]"},
      {"wall point null", with("walls", "[{\"a\": null, \"b\": [1, 0]}]"),
       "maps/x.json: walls[0].a: expected [x, y]"},
      {"zero-length wall", with("walls", array({w, "{\"a\": [2, 2], \"b\": [2, 2]}"})),
       "maps/x.json: walls[1]: zero-length wall"},
      {"wall colour beyond palette",
       with("walls", "[{\"a\": [0, 0], \"b\": [1, 0], \"color\": 4}]"),
       "maps/x.json: walls[0].color: 4 is not a colour (0 = plain, 1..3 = palette)"},
      {"wall colour negative", with("walls", "[{\"a\": [0, 0], \"b\": [1, 0], \"color\": -1}]"),
       "maps/x.json: walls[0].color: -1 is not a colour (0 = plain, 1..3 = palette)"},
      {"wall colour fraction", with("walls", "[{\"a\": [0, 0], \"b\": [1, 0], \"color\": 1.5}]"),
       "maps/x.json: walls[0].color: expected an integer"},
      {"wall colour huge", with("walls", "[{\"a\": [0, 0], \"b\": [1, 0], \"color\": 1e10}]"),
       "maps/x.json: walls[0].color: expected an integer"},
      {"wall colour out of int range",
       with("walls", "[{\"a\": [0, 0], \"b\": [1, 0], \"color\": 4294967296}]"),
       "maps/x.json: walls[0].color: integer out of range"},
      {"wall unknown key", with("walls", "[{\"a\": [0, 0], \"b\": [1, 0], \"colour\": 1}]"),
       "maps/x.json: walls[0]: unknown key 'colour'"},
      {"landmark duplicate id",
       with("landmarks",
            "[{\"id\": 4, \"pos\": [1, 1], \"color\": 1}, "
            "{\"id\": 5, \"pos\": [1, 2], \"color\": 1}, "
            "{\"id\": 4, \"pos\": [2, 2], \"color\": 2}]"),
       "maps/x.json: landmarks[2].id: duplicate id 4 (also landmarks[0])"},
      {"landmark plain colour", with("landmarks", "[{\"id\": 1, \"pos\": [1, 1], \"color\": 0}]"),
       "maps/x.json: landmarks[0].color: 0 is not a landmark colour (1..3)"},
      {"landmark without position", with("landmarks", "[{\"id\": 1, \"color\": 1}]"),
       "maps/x.json: landmarks[0].pos: missing"},
      {"landmark id fraction", with("landmarks", "[{\"id\": 1.5, \"pos\": [1, 1], \"color\": 1}]"),
       "maps/x.json: landmarks[0].id: expected an integer"},
      {"starts not an array", with("starts", "{\"polygon\": []}"),
       "maps/x.json: starts: expected an array"},
      {"start polygon of 2 points", with("starts", "[{\"polygon\": [[0, 0], [1, 1]]}]"),
       "maps/x.json: starts[0].polygon: at least 3 points required, got 2"},
      {"start polygon self-intersecting",
       with("starts", "[{\"polygon\": [[0, 0], [2, 2], [2, 0], [0, 2]]}]"),
       "maps/x.json: starts[0].polygon: self-intersecting (edges 0 and 2 cross)"},
      {"goal polygon folded back", with("goals", "[{\"polygon\": [[0, 0], [2, 0], [1, 0]]}]"),
       "maps/x.json: goals[0].polygon: self-intersecting (edges 0 and 1 overlap)"},
      {"goal polygon repeated point",
       with("goals", "[{\"polygon\": [[0, 0], [1, 0], [1, 0], [0, 1]]}]"),
       "maps/x.json: goals[0].polygon[2]: repeats the previous point"},
      {"goal polygon closed explicitly",
       with("goals", "[{\"polygon\": [[0, 0], [1, 0], [0, 1], [0, 0]]}]"),
       "maps/x.json: goals[0].polygon[0]: repeats the last point (polygons close implicitly)"},
      {"goal polygon point not a pair", with("goals", "[{\"polygon\": [[0, 0], [1, 0], 5]}]"),
       "maps/x.json: goals[0].polygon[2]: expected [x, y]"},
      {"goals missing", with("goals", ""),
       "maps/x.json: goals: missing (at least one goal is required)"},
      {"no goals", with("goals", "[]"), "maps/x.json: goals: at least one goal is required"},
      {"goal neither polygon nor disc", with("goals", "[{\"circle\": 1}]"),
       "maps/x.json: goals[0]: unknown key 'circle'"},
      {"goal empty object", with("goals", "[{}]"),
       "maps/x.json: goals[0]: expected \"polygon\" or \"disc\""},
      {"goal both polygon and disc",
       with("goals", "[{\"polygon\": [[0, 0], [1, 0], [0, 1]], \"disc\": {}}]"),
       "maps/x.json: goals[0]: expected only one of \"polygon\" and \"disc\""},
      {"disc radius zero", with("goals", "[{\"disc\": {\"center\": [1, 1], \"radius\": 0}}]"),
       "maps/x.json: goals[0].disc.radius: must be a finite number > 0, got 0"},
      {"disc radius negative",
       with("goals", "[{\"disc\": {\"center\": [1, 1], \"radius\": -1.5}}]"),
       "maps/x.json: goals[0].disc.radius: must be a finite number > 0, got -1.5"},
      {"disc without centre", with("goals", "[{\"disc\": {\"radius\": 1}}]"),
       "maps/x.json: goals[0].disc.center: missing"},
      {"disc unknown key", with("goals", "[{\"disc\": {\"center\": [1, 1], \"r\": 1}}]"),
       "maps/x.json: goals[0].disc: unknown key 'r'"},
      {"robot radius zero", with("robot", "{\"radius\": 0}"),
       "maps/x.json: robot.radius: must be a finite number > 0, got 0"},
      {"robot not an object", with("robot", "0.2"), "maps/x.json: robot: expected an object"},
      {"robot unknown key", with("robot", "{\"radius\": 0.2, \"speed\": 1}"),
       "maps/x.json: robot: unknown key 'speed'"},
  };
}

TEST(MapMalformed, EachCaseNamesFileAndPath) {
  const std::vector<Case> all = cases();
  ASSERT_GE(all.size(), 30u);
  for (const Case& c : all) {
    std::string error;
    const std::optional<Map> m = parseMap(c.text, "maps/x.json", error);
    EXPECT_FALSE(m) << c.what;
    EXPECT_EQ(error, c.error) << c.what << "\n" << c.text;
  }
}

TEST(MapMalformed, TheValidBaseParses) {
  std::string error;
  EXPECT_TRUE(parseMap(join(validFields()), "maps/x.json", error)) << error;
}

}  // namespace
}  // namespace engine
