#include "engine/map/map_io.h"

#include <climits>
#include <cmath>
#include <filesystem>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <string_view>

#include "engine/io/atomic_file.h"
#include "engine/map/map_check.h"
#include "engine/map/number_text.h"

namespace engine {

namespace {

using Json = nlohmann::json;

// Builds the JSON document from SAX events, rejecting duplicate keys (nlohmann's own parser keeps
// the last one silently) and keeping the byte position of syntax errors.
class DomBuilder final : public nlohmann::json_sax<Json> {
 public:
  Json root;
  std::string duplicatePath;  ///< object holding a duplicate key, when one aborted the parse
  std::string duplicateKey;
  std::size_t errorPosition = 0;  ///< syntax error: 1-based count of characters read
  std::string errorWhat;

  bool null() override { return add(Json(nullptr)); }
  bool boolean(bool v) override { return add(Json(v)); }
  bool number_integer(number_integer_t v) override { return add(Json(v)); }
  bool number_unsigned(number_unsigned_t v) override { return add(Json(v)); }
  bool number_float(number_float_t v, const string_t&) override { return add(Json(v)); }
  bool string(string_t& v) override { return add(Json(std::move(v))); }
  bool binary(binary_t& v) override { return add(Json::binary(std::move(v))); }
  bool start_object(std::size_t) override { return open(Json::object()); }
  bool start_array(std::size_t) override { return open(Json::array()); }
  bool end_object() override { return close(); }
  bool end_array() override { return close(); }
  bool key(string_t& k) override {
    Frame& f = frames_.back();
    if (f.node->contains(k)) {
      duplicatePath = currentPath();
      duplicateKey = k;
      return false;
    }
    f.key = k;
    return true;
  }
  bool parse_error(std::size_t position, const std::string&,
                   const nlohmann::detail::exception& ex) override {
    errorPosition = position;
    errorWhat = ex.what();
    return false;
  }

 private:
  struct Frame {
    Json* node;
    std::string key;  ///< objects: key of the value being read
  };

  // Where the next value goes: the root, the end of the open array, or the open object's key.
  Json* slot() {
    if (frames_.empty()) return &root;
    Frame& f = frames_.back();
    if (f.node->is_array()) {
      f.node->push_back(nullptr);
      return &f.node->back();
    }
    return &(*f.node)[f.key];
  }
  bool add(Json&& v) {
    *slot() = std::move(v);
    return true;
  }
  bool open(Json&& v) {
    Json* s = slot();
    *s = std::move(v);
    frames_.push_back({s, {}});
    return true;
  }
  bool close() {
    frames_.pop_back();
    return true;
  }
  // JSON path of the innermost open container ("walls[3]").
  std::string currentPath() const {
    std::string path;
    for (size_t i = 0; i + 1 < frames_.size(); ++i) {
      const Frame& p = frames_[i];
      if (p.node->is_array())
        path += "[" + std::to_string(p.node->size() - 1) + "]";
      else
        path += (path.empty() ? "" : ".") + p.key;
    }
    return path;
  }

  std::vector<Frame> frames_;
};

// nlohmann's message without its "[json.exception...]" tag and its own position prefix.
std::string syntaxMessage(std::string what) {
  if (!what.empty() && what[0] == '[') {
    const size_t end = what.find("] ");
    if (end != std::string::npos) what.erase(0, end + 2);
  }
  if (what.rfind("parse error", 0) == 0) {
    const size_t colon = what.find(": ");
    if (colon != std::string::npos) what.erase(0, colon + 2);
  }
  return what;
}

// "line:column" (1-based) of the last character read, the one nlohmann stopped at; `pos` is
// its 1-based position (past the end for errors at the end of the input).
std::string lineColumn(const std::string& text, size_t pos) {
  const size_t before = pos > 0 ? pos - 1 : 0;
  size_t line = 1, col = 0;
  for (size_t i = 0; i < std::min(before, text.size()); ++i) {
    if (text[i] == '\n') {
      ++line;
      col = 0;
    } else {
      ++col;
    }
  }
  if (before > text.size()) col += before - text.size();
  return std::to_string(line) + ":" + std::to_string(col + 1);
}

// Reading fails by throwing this inside the reader; parseMap turns it into the error message.
struct ReadFailure {
  std::string path;
  std::string message;
};

[[noreturn]] void fail(const std::string& path, const std::string& message) {
  throw ReadFailure{path, message};
}

std::string member(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

std::string item(const std::string& path, size_t i) { return path + "[" + std::to_string(i) + "]"; }

void expectObject(const Json& v, const std::string& path) {
  if (!v.is_object()) fail(path, "expected an object");
}

void expectArray(const Json& v, const std::string& path) {
  if (!v.is_array()) fail(path, "expected an array");
}

void allowOnly(const Json& obj, const std::string& path,
               std::initializer_list<std::string_view> keys) {
  for (auto it = obj.begin(); it != obj.end(); ++it) {
    if (std::find(keys.begin(), keys.end(), it.key()) == keys.end())
      fail(path, "unknown key '" + it.key() + "'");
  }
}

const Json* find(const Json& obj, const char* key) {
  auto it = obj.find(key);
  return it == obj.end() ? nullptr : &*it;
}

const Json& need(const Json& obj, const std::string& path, const char* key) {
  const Json* v = find(obj, key);
  if (!v) fail(member(path, key), "missing");
  return *v;
}

double readNumber(const Json& v, const std::string& path) {
  if (!v.is_number()) fail(path, "expected a number");
  return v.get<double>();
}

int readInt(const Json& v, const std::string& path) {
  if (!v.is_number_integer()) fail(path, "expected an integer");
  if (v.is_number_unsigned()) {
    if (v.get<uint64_t>() > static_cast<uint64_t>(INT_MAX)) fail(path, "integer out of range");
  } else {
    const int64_t i = v.get<int64_t>();
    if (i < INT_MIN || i > INT_MAX) fail(path, "integer out of range");
  }
  return v.get<int>();
}

Vec2 readPoint(const Json& v, const std::string& path) {
  if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number())
    fail(path, "expected [x, y]");
  return Vec2(v[0].get<double>(), v[1].get<double>());
}

Rgb readRgb(const Json& v, const std::string& path) {
  Rgb c{};
  bool ok = v.is_array() && v.size() == 3;
  for (size_t k = 0; ok && k < 3; ++k) {
    ok = v[k].is_number_integer() && v[k].get<int64_t>() >= 0 && v[k].get<int64_t>() <= 255 &&
         !(v[k].is_number_unsigned() && v[k].get<uint64_t>() > 255);
    if (ok) c[k] = static_cast<uint8_t>(v[k].get<int64_t>());
  }
  if (!ok) fail(path, "expected [r, g, b] with integers 0..255");
  return c;
}

Region readRegion(const Json& v, const std::string& path) {
  expectObject(v, path);
  allowOnly(v, path, {"polygon", "disc"});
  const Json* poly = find(v, "polygon");
  const Json* disc = find(v, "disc");
  if (poly && disc) fail(path, "expected only one of \"polygon\" and \"disc\"");
  if (!poly && !disc) fail(path, "expected \"polygon\" or \"disc\"");
  Region r;
  if (poly) {
    const std::string pp = member(path, "polygon");
    if (!poly->is_array()) fail(pp, "expected an array of [x, y] points");
    r.kind = Region::Kind::kPolygon;
    for (size_t i = 0; i < poly->size(); ++i)
      r.polygon.push_back(readPoint((*poly)[i], item(pp, i)));
    return r;
  }
  const std::string dp = member(path, "disc");
  expectObject(*disc, dp);
  allowOnly(*disc, dp, {"center", "radius"});
  r.kind = Region::Kind::kDisc;
  r.center = readPoint(need(*disc, dp, "center"), member(dp, "center"));
  r.radius = readNumber(need(*disc, dp, "radius"), member(dp, "radius"));
  return r;
}

std::vector<Region> readRegions(const Json& v, const std::string& path) {
  expectArray(v, path);
  std::vector<Region> out;
  for (size_t i = 0; i < v.size(); ++i) out.push_back(readRegion(v[i], item(path, i)));
  return out;
}

Wall readWall(const Json& v, const std::string& path) {
  expectObject(v, path);
  allowOnly(v, path, {"a", "b", "color"});
  Wall w;
  w.a = readPoint(need(v, path, "a"), member(path, "a"));
  w.b = readPoint(need(v, path, "b"), member(path, "b"));
  if (const Json* c = find(v, "color")) w.color = readInt(*c, member(path, "color"));
  return w;
}

PointLandmark readLandmark(const Json& v, const std::string& path) {
  expectObject(v, path);
  allowOnly(v, path, {"id", "pos", "color"});
  PointLandmark l;
  l.id = readInt(need(v, path, "id"), member(path, "id"));
  l.pos = readPoint(need(v, path, "pos"), member(path, "pos"));
  l.color = readInt(need(v, path, "color"), member(path, "color"));
  return l;
}

// The header keys, checked before anything else so a foreign file gets a clear message.
void readHeader(const Json& root) {
  if (!root.is_object()) fail("", "expected a JSON object at the top level");
  const Json* format = find(root, "format");
  if (!format) fail("format", "missing (expected \"rlpr-map\")");
  if (!format->is_string() || format->get<std::string>() != "rlpr-map")
    fail("format", "expected \"rlpr-map\"");
  const Json* version = find(root, "version");
  if (!version) fail("version", "missing (expected 1)");
  const int v = readInt(*version, "version");
  if (v != 1)
    fail("version", "unsupported version " + std::to_string(v) + " (this reader reads 1)");
  allowOnly(root, "",
            {"format", "version", "name", "units", "palette", "walls", "landmarks", "starts",
             "goals", "robot"});
}

Map readMap(const Json& root, const MapReadOptions& options) {
  readHeader(root);
  Map m;
  if (const Json* name = find(root, "name")) {
    if (!name->is_string()) fail("name", "expected a string");
    m.name = name->get<std::string>();
  }
  if (const Json* units = find(root, "units")) {
    if (!units->is_string() || units->get<std::string>() != "m")
      fail("units", "expected \"m\" (metres)");
  }
  if (const Json* palette = find(root, "palette")) {
    expectArray(*palette, "palette");
    m.palette.clear();
    for (size_t i = 0; i < palette->size(); ++i)
      m.palette.push_back(readRgb((*palette)[i], item("palette", i)));
  }
  const Json& walls = need(root, "", "walls");
  expectArray(walls, "walls");
  for (size_t i = 0; i < walls.size(); ++i) m.walls.push_back(readWall(walls[i], item("walls", i)));
  if (const Json* lms = find(root, "landmarks")) {
    expectArray(*lms, "landmarks");
    for (size_t i = 0; i < lms->size(); ++i)
      m.landmarks.push_back(readLandmark((*lms)[i], item("landmarks", i)));
  }
  if (const Json* starts = find(root, "starts")) m.starts = readRegions(*starts, "starts");
  const Json* goals = find(root, "goals");
  if (!goals && options.requireGoal) fail("goals", "missing (at least one goal is required)");
  if (goals) m.goals = readRegions(*goals, "goals");
  if (const Json* robot = find(root, "robot")) {
    expectObject(*robot, "robot");
    allowOnly(*robot, "robot", {"radius"});
    if (const Json* r = find(*robot, "radius")) m.robot.radius = readNumber(*r, "robot.radius");
  }
  return m;
}

// ---- writing ----

std::string num(double v) { return std::isfinite(v) ? formatFloat(v) : "null"; }

std::string point(const Vec2& p) { return "[" + num(p.x()) + ", " + num(p.y()) + "]"; }

std::string regionJson(const Region& r) {
  if (r.kind == Region::Kind::kDisc) {
    return "{\"disc\": {\"center\": " + point(r.center) + ", \"radius\": " + num(r.radius) + "}}";
  }
  std::string s = "{\"polygon\": [";
  for (size_t i = 0; i < r.polygon.size(); ++i) s += (i ? ", " : "") + point(r.polygon[i]);
  return s + "]}";
}

// Appends `"key": [` one item per line `]` (or `[]`), with a trailing comma unless last.
template <class T, class F>
void appendList(std::string& out, const char* key, const std::vector<T>& items, F&& line,
                bool last = false) {
  out += std::string("  \"") + key + "\": [";
  for (size_t i = 0; i < items.size(); ++i) out += (i ? ",\n    " : "\n    ") + line(items[i]);
  out += items.empty() ? "]" : "\n  ]";
  out += last ? "\n" : ",\n";
}

// JSON path of the first non-finite number, "" if none.
std::string firstNonFinite(const Map& m) {
  auto regionBad = [](const Region& r) {
    if (r.kind == Region::Kind::kDisc) return !r.center.allFinite() || !std::isfinite(r.radius);
    for (const Vec2& p : r.polygon) {
      if (!p.allFinite()) return true;
    }
    return false;
  };
  for (size_t i = 0; i < m.walls.size(); ++i) {
    if (!m.walls[i].a.allFinite() || !m.walls[i].b.allFinite()) return item("walls", i);
  }
  for (size_t i = 0; i < m.landmarks.size(); ++i) {
    if (!m.landmarks[i].pos.allFinite()) return item("landmarks", i);
  }
  for (size_t i = 0; i < m.starts.size(); ++i) {
    if (regionBad(m.starts[i])) return item("starts", i);
  }
  for (size_t i = 0; i < m.goals.size(); ++i) {
    if (regionBad(m.goals[i])) return item("goals", i);
  }
  if (!std::isfinite(m.robot.radius)) return "robot.radius";
  return "";
}

}  // namespace

std::optional<Map> parseMap(const std::string& text, const std::string& sourceName,
                            std::string& error, const MapReadOptions& options) {
  DomBuilder dom;
  if (!Json::sax_parse(text, &dom)) {
    if (!dom.duplicateKey.empty() || !dom.duplicatePath.empty()) {
      error = sourceName + ": " + (dom.duplicatePath.empty() ? "" : dom.duplicatePath + ": ") +
              "duplicate key '" + dom.duplicateKey + "'";
    } else {
      error = sourceName + ":" + lineColumn(text, dom.errorPosition) + ": " +
              syntaxMessage(dom.errorWhat);
    }
    return std::nullopt;
  }
  Map map;
  try {
    map = readMap(dom.root, options);
  } catch (const ReadFailure& f) {
    error = sourceName + ": " + (f.path.empty() ? "" : f.path + ": ") + f.message;
    return std::nullopt;
  }
  const std::vector<MapProblem> problems = checkMapStructure(map, options.requireGoal);
  if (!problems.empty()) {
    error = sourceName + ": " + formatProblem(problems.front());
    return std::nullopt;
  }
  return map;
}

std::optional<Map> loadMap(const std::string& path, std::string& error,
                           const MapReadOptions& options) {
  std::optional<std::string> text = readFile(path, error);
  if (!text) return std::nullopt;
  std::optional<Map> map = parseMap(*text, path, error, options);
  if (map && map->name.empty()) map->name = std::filesystem::path(path).stem().string();
  return map;
}

std::string mapToJson(const Map& map) {
  std::string out = "{\n";
  out += "  \"format\": \"rlpr-map\",\n";
  out += "  \"version\": 1,\n";
  out +=
      "  \"name\": " + Json(map.name).dump(-1, ' ', false, Json::error_handler_t::replace) + ",\n";
  out += "  \"units\": \"m\",\n";
  appendList(out, "palette", map.palette, [](const Rgb& c) {
    std::string s = "[";  // appended piecewise: GCC 12 -Wrestrict false positive on "[" + ...
    s += std::to_string(c[0]);
    s += ", ";
    s += std::to_string(c[1]);
    s += ", ";
    s += std::to_string(c[2]);
    return s += "]";
  });
  appendList(out, "walls", map.walls, [](const Wall& w) {
    return "{\"a\": " + point(w.a) + ", \"b\": " + point(w.b) +
           ", \"color\": " + std::to_string(w.color) + "}";
  });
  appendList(out, "landmarks", map.landmarks, [](const PointLandmark& l) {
    return "{\"id\": " + std::to_string(l.id) + ", \"pos\": " + point(l.pos) +
           ", \"color\": " + std::to_string(l.color) + "}";
  });
  appendList(out, "starts", map.starts, regionJson);
  appendList(out, "goals", map.goals, regionJson);
  out += "  \"robot\": {\"radius\": " + num(map.robot.radius) + "}\n";
  return out + "}\n";
}

bool saveMap(const Map& map, const std::string& path, std::string& error) {
  const std::string bad = firstNonFinite(map);
  if (!bad.empty()) {
    error = "cannot save '" + path + "': " + bad + " holds a non-finite number";
    return false;
  }
  return writeFileAtomic(path, mapToJson(map), error);
}

}  // namespace engine
