#include "engine/map/ros_map.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <sstream>

#include "engine/io/atomic_file.h"
#include "engine/map/gray_image.h"
#include "engine/map/number_text.h"
#include "engine/map/raster.h"

namespace engine {

namespace {

namespace fs = std::filesystem;

// map_saver's grey levels.
constexpr uint8_t kFreeGray = 254;
constexpr uint8_t kOccupiedGray = 0;
constexpr uint8_t kUnknownGray = 205;

std::string trim(const std::string& s) {
  const size_t a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  return s.substr(a, s.find_last_not_of(" \t\r") - a + 1);
}

// The line without a trailing comment ('#' outside quotes).
std::string stripComment(const std::string& line) {
  char quote = 0;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quote) {
      if (c == quote) quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '#' && (i == 0 || line[i - 1] == ' ' || line[i - 1] == '\t')) {
      return line.substr(0, i);
    }
  }
  return line;
}

std::string unquote(const std::string& v) {
  if (v.size() >= 2 && (v.front() == '"' || v.front() == '\'') && v.back() == v.front())
    return v.substr(1, v.size() - 2);
  return v;
}

bool parseDouble(const std::string& text, double& out) {
  const std::string t = trim(text);
  if (t.empty()) return false;
  char* end = nullptr;
  out = std::strtod(t.c_str(), &end);
  return end == t.c_str() + t.size() && std::isfinite(out);
}

// "[x, y, yaw]".
bool parseTriple(const std::string& v, double out[3]) {
  if (v.size() < 2 || v.front() != '[' || v.back() != ']') return false;
  std::stringstream ss(v.substr(1, v.size() - 2));
  std::string part;
  int n = 0;
  while (std::getline(ss, part, ',')) {
    if (n == 3 || !parseDouble(part, out[n])) return false;
    ++n;
  }
  return n == 3;
}

// Parses one "key: value" pair into `y`; returns an error message ("" if fine).
std::string readKey(const std::string& key, const std::string& value, RosMapYaml& y) {
  const std::string got = ", got '" + value + "'";
  if (key == "image") {
    y.image = unquote(value);
    if (y.image.empty()) return "expected an image file name";
  } else if (key == "resolution") {
    if (!parseDouble(value, y.resolution) || y.resolution <= 0.0)
      return "expected a positive number" + got;
  } else if (key == "origin") {
    double t[3];
    if (!parseTriple(value, t)) return "expected [x, y, yaw]" + got;
    y.origin = Vec2(t[0], t[1]);
    y.yaw = t[2];
  } else if (key == "negate") {
    const std::string v = unquote(value);
    if (v == "0" || v == "false") {
      y.negate = false;
    } else if (v == "1" || v == "true") {
      y.negate = true;
    } else {
      return "expected 0 or 1" + got;
    }
  } else if (key == "occupied_thresh" || key == "free_thresh") {
    double& t = key == "occupied_thresh" ? y.occupiedThresh : y.freeThresh;
    if (!parseDouble(value, t) || t < 0.0 || t > 1.0) return "expected a number in [0, 1]" + got;
  } else if (key == "mode") {
    const std::string v = unquote(value);
    if (v != "trinary" && v != "scale")
      return "mode '" + v + "' is not supported (trinary or scale)";
  }
  return "";
}

std::string yamlScalar(const std::string& s) {
  if (s.find_first_of(":#'\"") == std::string::npos && trim(s) == s) return s;
  std::string q = "\"";
  for (char c : s) q += (c == '"') ? std::string("\\\"") : std::string(1, c);
  return q + "\"";
}

}  // namespace

std::optional<RosMapYaml> parseRosYaml(const std::string& text, const std::string& name,
                                       std::string& error) {
  RosMapYaml y;
  std::map<std::string, int> lineOf;
  std::stringstream ss(text);
  std::string raw;
  for (int lineNo = 1; std::getline(ss, raw); ++lineNo) {
    const std::string line = stripComment(raw);
    const std::string where = name + ":" + std::to_string(lineNo) + ": ";
    const std::string t = trim(line);
    if (t.empty() || t == "---" || t == "...") continue;
    if (line[0] == ' ' || line[0] == '\t') {
      error = where + "nested YAML is not supported (map_server files are flat)";
      return std::nullopt;
    }
    const size_t colon = t.find(':');
    if (colon == std::string::npos || colon == 0) {
      error = where + "expected 'key: value', got '" + t + "'";
      return std::nullopt;
    }
    const std::string key = trim(t.substr(0, colon)), value = trim(t.substr(colon + 1));
    auto [it, fresh] = lineOf.emplace(key, lineNo);
    if (!fresh) {
      error =
          where + "duplicate key '" + key + "' (first on line " + std::to_string(it->second) + ")";
      return std::nullopt;
    }
    const std::string problem = readKey(key, value, y);
    if (!problem.empty()) {
      error = where + key + ": " + problem;
      return std::nullopt;
    }
  }
  for (const char* key : {"image", "resolution", "origin"}) {
    if (!lineOf.count(key)) {
      error = name + ": missing key '" + key + "'";
      return std::nullopt;
    }
  }
  if (y.freeThresh >= y.occupiedThresh) {
    const char* key = lineOf.count("free_thresh") ? "free_thresh" : "occupied_thresh";
    error = name + ":" + std::to_string(lineOf[key]) + ": " + key +
            ": free_thresh must be below occupied_thresh (" + formatShortest(y.freeThresh) +
            " >= " + formatShortest(y.occupiedThresh) + ")";
    return std::nullopt;
  }
  return y;
}

Vec2 OccupancyGrid::toWorld(double col, double row) const {
  const Vec2 local((col + 0.5) * resolution, (height - 1 - row + 0.5) * resolution);
  const double c = std::cos(yaw), s = std::sin(yaw);
  return origin + Vec2(c * local.x() - s * local.y(), s * local.x() + c * local.y());
}

OccupancyGrid rasteriseMap(const Map& map, const RosExportOptions& options) {
  OccupancyGrid g;
  g.resolution = options.resolution;
  Vec2 lo(0, 0), hi(0, 0);
  bool any = false;
  for (const Wall& w : map.walls) {
    if (!w.a.allFinite() || !w.b.allFinite()) continue;
    lo = any ? Vec2(lo.cwiseMin(w.a.cwiseMin(w.b))) : Vec2(w.a.cwiseMin(w.b));
    hi = any ? Vec2(hi.cwiseMax(w.a.cwiseMax(w.b))) : Vec2(w.a.cwiseMax(w.b));
    any = true;
  }
  if (!any || !(options.resolution > 0.0)) return g;
  const double margin = std::max(options.margin, 0.0) + options.resolution;
  g.origin = lo - Vec2(margin, margin);
  const Vec2 size = hi - lo + 2.0 * Vec2(margin, margin);
  const double cols = std::ceil(size.x() / options.resolution);
  const double rows = std::ceil(size.y() / options.resolution);
  if (cols * rows > static_cast<double>(kMaxImagePixels)) return g;
  g.width = static_cast<int>(cols);
  g.height = static_cast<int>(rows);
  const int w = g.width, h = g.height;
  // Grid rows count up from the bottom; image rows down from the top.
  g.cells.assign(static_cast<size_t>(w) * static_cast<size_t>(h), Occupancy::kFree);
  for (const Wall& wall : map.walls) {
    forEachCellNearSegment(wall.a, wall.b, 0.0, g.origin, g.resolution, w, h, [&](int i, int j) {
      g.cells[i + (h - 1 - j) * w] = Occupancy::kOccupied;
    });
  }
  if (!options.outsideUnknown) return g;
  std::vector<int> queue;
  auto seed = [&](int c) {
    if (g.cells[c] == Occupancy::kFree) {
      g.cells[c] = Occupancy::kUnknown;
      queue.push_back(c);
    }
  };
  for (int i = 0; i < w; ++i) {
    seed(i);
    seed(i + (h - 1) * w);
  }
  for (int j = 0; j < h; ++j) {
    seed(j * w);
    seed(w - 1 + j * w);
  }
  for (size_t q = 0; q < queue.size(); ++q) {
    const int c = queue[q], i = c % w, j = c / w;
    if (i > 0) seed(c - 1);
    if (i < w - 1) seed(c + 1);
    if (j > 0) seed(c - w);
    if (j < h - 1) seed(c + w);
  }
  return g;
}

bool exportRosMap(const Map& map, const std::string& yamlPath, double resolution,
                  std::string& error) {
  RosExportOptions options;
  options.resolution = resolution;
  return exportRosMap(map, yamlPath, options, error);
}

bool exportRosMap(const Map& map, const std::string& yamlPath, const RosExportOptions& options,
                  std::string& error) {
  if (!std::isfinite(options.resolution) || options.resolution <= 0.0) {
    error = "resolution must be a finite number > 0, got " + formatShortest(options.resolution);
    return false;
  }
  const OccupancyGrid g = rasteriseMap(map, options);
  if (g.width == 0) {
    const bool anyWall = std::any_of(map.walls.begin(), map.walls.end(), [](const Wall& w) {
      return w.a.allFinite() && w.b.allFinite();
    });
    error = !anyWall ? "nothing to export: the map has no walls"
                     : "the image would exceed " + std::to_string(kMaxImagePixels) + " pixels at " +
                           formatShortest(options.resolution) + " m per pixel";
    return false;
  }
  GrayImage im;
  im.width = g.width;
  im.height = g.height;
  im.pixels.reserve(g.cells.size());
  for (Occupancy o : g.cells) {
    im.pixels.push_back(o == Occupancy::kFree       ? kFreeGray
                        : o == Occupancy::kOccupied ? kOccupiedGray
                                                    : kUnknownGray);
  }
  const fs::path yaml(yamlPath);
  const std::string imageName =
      options.imageName.empty() ? yaml.stem().string() + ".pgm" : options.imageName;
  const fs::path imagePath = yaml.parent_path() / imageName;
  std::string bytes;
  if (imagePath.extension() == ".png") {
    std::optional<std::string> png = encodePng(im, error);
    if (!png) return false;
    bytes = std::move(*png);
  } else {
    bytes = encodePgm(im);
  }
  if (!writeFileAtomic(imagePath.string(), bytes, error)) return false;
  std::string text = "image: " + yamlScalar(imageName) + "\n";
  text += "mode: trinary\n";
  text += "resolution: " + formatShortest(g.resolution) + "\n";
  text += "origin: [" + formatFloat(g.origin.x()) + ", " + formatFloat(g.origin.y()) + ", 0.0]\n";
  text += "negate: 0\n";
  text += "occupied_thresh: " + formatShortest(options.occupiedThresh) + "\n";
  text += "free_thresh: " + formatShortest(options.freeThresh) + "\n";
  return writeFileAtomic(yamlPath, text, error);
}

std::optional<OccupancyGrid> loadRosMap(const std::string& yamlPath, std::string& error) {
  std::optional<std::string> text = readFile(yamlPath, error);
  if (!text) return std::nullopt;
  std::optional<RosMapYaml> y = parseRosYaml(*text, yamlPath, error);
  if (!y) return std::nullopt;
  fs::path imagePath(y->image);
  if (imagePath.is_relative()) imagePath = fs::path(yamlPath).parent_path() / imagePath;
  std::optional<std::string> bytes = readFile(imagePath.string(), error);
  if (!bytes) return std::nullopt;
  std::optional<GrayImage> im = decodeImage(*bytes, imagePath.string(), error);
  if (!im) return std::nullopt;
  return classifyOccupancy(*y, *im);
}

OccupancyGrid classifyOccupancy(const RosMapYaml& yaml, const GrayImage& image) {
  OccupancyGrid g;
  g.width = image.width;
  g.height = image.height;
  g.resolution = yaml.resolution;
  g.origin = yaml.origin;
  g.yaw = yaml.yaw;
  g.cells.resize(image.pixels.size());
  for (size_t i = 0; i < image.pixels.size(); ++i) {
    const double v = image.pixels[i];
    const double p = yaml.negate ? v / 255.0 : (255.0 - v) / 255.0;
    Occupancy o = Occupancy::kUnknown;
    if (p > yaml.occupiedThresh) o = Occupancy::kOccupied;
    if (p < yaml.freeThresh) o = Occupancy::kFree;
    if (!image.alpha.empty() && image.alpha[i] == 0) o = Occupancy::kUnknown;
    g.cells[i] = o;
  }
  return g;
}

Map occupancyToMap(const OccupancyGrid& grid, const std::string& name,
                   const RosImportOptions& options) {
  BinaryImage occupied;
  occupied.width = grid.width;
  occupied.height = grid.height;
  occupied.cells.resize(grid.cells.size());
  for (size_t i = 0; i < grid.cells.size(); ++i)
    occupied.cells[i] = grid.cells[i] == Occupancy::kOccupied ? 1 : 0;
  Map map;
  map.name = name;
  for (const CellSegment& s : extractWallSegments(occupied, options.extraction)) {
    Wall w;
    w.a = grid.toWorld(s.first.x(), s.first.y());
    w.b = grid.toWorld(s.second.x(), s.second.y());
    map.walls.push_back(w);
  }
  return map;
}

std::optional<Map> importRosMap(const std::string& yamlPath, std::string& error,
                                const RosImportOptions& options) {
  std::optional<OccupancyGrid> grid = loadRosMap(yamlPath, error);
  if (!grid) return std::nullopt;
  return occupancyToMap(*grid, fs::path(yamlPath).stem().string(), options);
}

}  // namespace engine
