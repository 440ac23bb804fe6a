#include "engine/map/map_check.h"

#include <cmath>
#include <unordered_map>

#include "engine/map/free_space.h"
#include "engine/map/number_text.h"

namespace engine {

namespace {

// Walls shorter than this (metres) count as zero-length.
constexpr double kMinWallLength = 1e-9;

using Problems = std::vector<MapProblem>;

void addError(Problems& out, std::string path, std::string message) {
  out.push_back({Severity::kError, std::move(path), std::move(message), false, Vec2::Zero()});
}

void addAt(Problems& out, Severity sev, std::string path, std::string message, const Vec2& at) {
  out.push_back({sev, std::move(path), std::move(message), at.allFinite(), at});
}

std::string idx(const std::string& base, size_t i) { return base + "[" + std::to_string(i) + "]"; }

std::string colourRange(int n, bool allowPlain) {
  std::string s = allowPlain ? "0 = plain" : "";
  if (n == 0) return allowPlain ? "0 = plain; the palette is empty" : "the palette is empty";
  if (allowPlain) s += ", ";
  s += n == 1 ? "1" : "1.." + std::to_string(n);
  return s + (allowPlain ? " = palette" : "");
}

bool positiveFinite(double v) { return std::isfinite(v) && v > 0.0; }

std::string positiveMessage(double v) {
  return "must be a finite number > 0, got " + formatShortest(v);
}

// Simple-polygon test: no repeated consecutive points, no crossing or overlapping edges.
void checkPolygon(Problems& out, const std::vector<Vec2>& poly, const std::string& path) {
  const size_t n = poly.size();
  if (n < 3) {
    addError(out, path, "at least 3 points required, got " + std::to_string(n));
    return;
  }
  for (size_t i = 0; i < n; ++i) {
    if (!poly[i].allFinite()) {
      addError(out, idx(path, i), "not a finite point");
      return;
    }
  }
  for (size_t i = 0; i < n; ++i) {
    const size_t prev = (i + n - 1) % n;
    if (poly[i] == poly[prev]) {
      addError(out, idx(path, i),
               i == 0 ? "repeats the last point (polygons close implicitly)"
                      : "repeats the previous point");
      return;
    }
  }
  auto edge = [&](size_t k) { return std::pair<Vec2, Vec2>(poly[k], poly[(k + 1) % n]); };
  for (size_t i = 0; i < n; ++i) {
    // Adjacent edges share a vertex; they only fail if they fold back onto each other.
    const size_t j = (i + 1) % n;
    const Vec2 d1 = poly[j] - poly[i], d2 = poly[(j + 1) % n] - poly[j];
    if (cross(d1, d2) == 0.0 && d1.dot(d2) < 0.0) {
      const auto [lo, hi] = std::minmax(i, j);
      addError(out, path,
               "self-intersecting (edges " + std::to_string(lo) + " and " + std::to_string(hi) +
                   " overlap)");
      return;
    }
    for (size_t k = i + 2; k < n; ++k) {
      if (i == 0 && k == n - 1) continue;  // edges 0 and n-1 are adjacent
      const auto [a, b] = edge(i);
      const auto [c, d] = edge(k);
      if (segmentsIntersect(a, b, c, d)) {
        addError(out, path,
                 "self-intersecting (edges " + std::to_string(i) + " and " + std::to_string(k) +
                     " cross)");
        return;
      }
    }
  }
  if (polygonArea(poly) == 0.0) addError(out, path, "zero area");
}

void checkRegion(Problems& out, const Region& r, const std::string& path) {
  if (r.kind == Region::Kind::kPolygon) {
    checkPolygon(out, r.polygon, path + ".polygon");
    return;
  }
  if (!r.center.allFinite()) addError(out, path + ".disc.center", "not a finite point");
  if (!positiveFinite(r.radius)) addError(out, path + ".disc.radius", positiveMessage(r.radius));
}

bool regionTouchesWall(const Region& r, const Wall& w) {
  if (r.kind == Region::Kind::kDisc) return distancePointSegment(r.center, w.a, w.b) < r.radius;
  const size_t n = r.polygon.size();
  for (size_t i = 0; i < n; ++i) {
    if (segmentsIntersect(r.polygon[i], r.polygon[(i + 1) % n], w.a, w.b)) return true;
  }
  return n >= 3 && pointInPolygon(w.a, r.polygon);
}

// Spatial checks on the free space of the map's robot.
void checkSpace(Problems& out, const Map& map, const MapCheckConfig& config) {
  const double radius = positiveFinite(map.robot.radius) ? map.robot.radius : RobotParams{}.radius;
  const FreeSpace fs(map, config.resolution, radius, config.maxCells);
  for (size_t g = 0; g < map.goals.size(); ++g) {
    const Vec2 at = regionAnchor(map.goals[g]);
    const std::string path = idx("goals", g);
    const int gi = static_cast<int>(g);
    if (fs.goalComponents(gi).empty()) {
      addAt(out, Severity::kError, path,
            "no collision-free position for the robot in this goal region (inside or too close "
            "to walls)",
            at);
    } else if (!fs.goalReachable(gi, map.starts)) {
      addAt(out, Severity::kError, path, "not reachable from any start region", at);
    }
    for (int id : fs.goalComponents(gi)) {
      if (fs.components()[id].touchesBorder) {
        addAt(out, Severity::kError, "walls",
              "map is not enclosed: the free space around " + path + " reaches beyond the walls",
              at);
        break;
      }
    }
  }
  for (size_t s = 0; s < map.starts.size(); ++s) {
    const Region& start = map.starts[s];
    const std::string path = idx("starts", s);
    if (fs.allFreeCellsIn(start).empty()) {
      addAt(out, Severity::kError, path,
            "no collision-free position for the robot in this start region", regionAnchor(start));
    } else if (!map.goals.empty() && fs.cellsIn(start).empty()) {
      addAt(out, Severity::kError, path, "cut off from every goal", regionAnchor(start));
    }
    for (size_t w = 0; w < map.walls.size(); ++w) {
      if (regionTouchesWall(start, map.walls[w])) {
        addAt(out, Severity::kWarning, path, "overlaps " + idx("walls", w), regionAnchor(start));
        break;
      }
    }
  }
  if (map.goals.empty()) return;
  for (const FreeComponent& comp : fs.components()) {
    if (comp.hasGoal || comp.touchesBorder || comp.area < config.minIsolatedArea) continue;
    const Vec2 at = fs.cellCenter(comp.firstCell);
    addAt(out, Severity::kWarning, "",
          "a free area of " + formatFixed(comp.area, 1) + " m² near (" + formatFixed(at.x(), 2) +
              ", " + formatFixed(at.y(), 2) + ") is cut off from every goal",
          at);
  }
}

}  // namespace

std::string formatProblem(const MapProblem& p) {
  std::string s = p.severity == Severity::kWarning ? "warning: " : "";
  if (!p.path.empty()) s += p.path + ": ";
  return s + p.message;
}

std::vector<MapProblem> checkMapStructure(const Map& map, bool requireGoal) {
  Problems out;
  const int colours = static_cast<int>(map.palette.size());
  if (colours > kMaxPaletteColors) {
    addError(out, "palette",
             "at most " + std::to_string(kMaxPaletteColors) + " colours, got " +
                 std::to_string(colours));
  }
  for (size_t i = 0; i < map.walls.size(); ++i) {
    const Wall& w = map.walls[i];
    const std::string path = idx("walls", i);
    if (!w.a.allFinite()) addError(out, path + ".a", "not a finite point");
    if (!w.b.allFinite()) addError(out, path + ".b", "not a finite point");
    if (w.a.allFinite() && w.b.allFinite() && (w.b - w.a).norm() < kMinWallLength)
      addError(out, path, "zero-length wall");
    if (w.color < 0 || w.color > colours) {
      addError(out, path + ".color",
               std::to_string(w.color) + " is not a colour (" + colourRange(colours, true) + ")");
    }
  }
  std::unordered_map<int, size_t> firstWithId;
  for (size_t i = 0; i < map.landmarks.size(); ++i) {
    const PointLandmark& l = map.landmarks[i];
    const std::string path = idx("landmarks", i);
    auto [it, fresh] = firstWithId.emplace(l.id, i);
    if (!fresh) {
      addError(
          out, path + ".id",
          "duplicate id " + std::to_string(l.id) + " (also " + idx("landmarks", it->second) + ")");
    }
    if (!l.pos.allFinite()) addError(out, path + ".pos", "not a finite point");
    if (l.color < 1 || l.color > colours) {
      addError(out, path + ".color",
               std::to_string(l.color) + " is not a landmark colour (" +
                   colourRange(colours, false) + ")");
    }
  }
  for (size_t i = 0; i < map.starts.size(); ++i) checkRegion(out, map.starts[i], idx("starts", i));
  if (requireGoal && map.goals.empty()) addError(out, "goals", "at least one goal is required");
  for (size_t i = 0; i < map.goals.size(); ++i) checkRegion(out, map.goals[i], idx("goals", i));
  if (!positiveFinite(map.robot.radius))
    addError(out, "robot.radius", positiveMessage(map.robot.radius));
  return out;
}

std::vector<MapProblem> checkMap(const Map& map, const MapCheckConfig& config) {
  Problems out = checkMapStructure(map, true);
  checkSpace(out, map, config);
  return out;
}

bool noErrors(const std::vector<MapProblem>& problems) {
  for (const MapProblem& p : problems) {
    if (p.severity == Severity::kError) return false;
  }
  return true;
}

}  // namespace engine
