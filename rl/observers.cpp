// Observers ψ (book 6.2-6.4, 7.2).
#include "rl/observers.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace rl {
namespace {

// prefix followed by the number i ("c3"). Appended: GCC 12 misreports -Wrestrict on
// "c" + std::to_string(i).
std::string numbered(const char* prefix, int i) {
  std::string s = prefix;
  s += std::to_string(i);
  return s;
}

// Appends the ψ_S dims of a variant (names "R<k>", p^max, all structure space).
void appendRlprSchema(const RlprConfig& config, Schema& schema) {
  std::array<int, kRlprRegions> regions{};
  const int n = rlprKeptRegions(config, regions);
  for (int i = 0; i < n; ++i) {
    schema.structureDims.push_back(static_cast<int>(schema.names.size()));
    schema.names.push_back(rlprRegionLabel(regions[static_cast<size_t>(i)]));
    schema.maxValues.push_back(rlprMaxValue(config));
  }
}

// Appends the colour-view dims c1..cn (values 0..C, all task space).
void appendColorSchema(const ObserverConfig& config, Schema& schema) {
  for (int i = 1; i <= config.views; ++i) {
    schema.taskDims.push_back(static_cast<int>(schema.names.size()));
    schema.names.push_back(numbered("c", i));
    schema.maxValues.push_back(config.colors);
  }
}

// c_1..c_n from the percept into out.v[0..n); missing views read 0.
void writeColors(const ObserverConfig& config, const Percept& percept, Observation& out) {
  const auto have = static_cast<int>(percept.colors.size());
  for (int i = 0; i < config.views; ++i) {
    const int c = i < have ? percept.colors[static_cast<size_t>(i)] : 0;
    assert(c >= 0 && c <= config.colors);
    out.v[static_cast<size_t>(i)] = static_cast<int16_t>(c);
  }
}

// The kept RLPR regions with their occupancy for this percept.
void addRlprGeometry(const RlprConfig& config, const std::vector<std::vector<Vec2>>& polygons,
                     const Percept& percept, ObserverGeometry& out) {
  RlprCounts counts{};
  rlprCounts(config, percept.segments, counts);
  std::array<int, kRlprRegions> regions{};
  const int n = rlprKeptRegions(config, regions);
  out.rlprRange = config.dRlpr;
  for (int i = 0; i < n; ++i) {
    const auto r = static_cast<size_t>(regions[static_cast<size_t>(i)] - 1);
    RegionShape shape;
    shape.polygon = polygons[r];
    shape.count = counts[r];
    shape.occupied = counts[r] > 0;
    shape.label = rlprRegionLabel(regions[static_cast<size_t>(i)]);
    out.regions.push_back(std::move(shape));
  }
}

// The colour views c_i at their angles β_i.
void addColorRays(const ObserverConfig& config, const Percept& percept, ObserverGeometry& out) {
  const auto have = static_cast<int>(percept.colors.size());
  for (int i = 0; i < config.views; ++i) {
    const double angle = config.viewFirst + config.viewStep * static_cast<double>(i);
    out.rays.push_back({angle, i < have ? percept.colors[static_cast<size_t>(i)] : 0});
  }
}

std::string checkRlpr(const std::string& who, const RlprConfig& r) {
  if (!std::isfinite(r.b) || r.b < 0.0) return who + ": rlpr.b must be a finite value >= 0";
  if (!std::isfinite(r.dNear) || r.dNear <= 0.0)
    return who + ": rlpr.d_near must be a finite value > 0";
  if (!std::isfinite(r.dRlpr) || r.dRlpr <= 0.0)
    return who + ": rlpr.d_rlpr must be a finite value > 0";
  return "";
}

std::string checkColors(const std::string& who, const ObserverConfig& c, int otherDims) {
  if (c.colors < 1 || c.colors > kMaxColors)
    return who + ": colors must be in 1.." + std::to_string(kMaxColors) + ", got " +
           std::to_string(c.colors);
  const int maxViews = kMaxDims - otherDims;
  if (c.views < 1 || c.views > maxViews)
    return who + ": sensors.color_views must be in 1.." + std::to_string(maxViews) + ", got " +
           std::to_string(c.views);
  if (!std::isfinite(c.viewFirst) || !std::isfinite(c.viewStep))
    return who + ": sensors.color_first_deg and color_step_deg must be finite";
  return "";
}

}  // namespace

void ObserverGeometry::clear() {
  rlprRange = 0.0;
  regions.clear();
  rays.clear();
  sectors.clear();
  landmarks.clear();
}

Observer::~Observer() = default;

// ---- RLPR ---------------------------------------------------------------------------------

RlprObserver::RlprObserver(const RlprConfig& config)
    : config_(config), grid_(config), polygons_(rlprRegionPolygons(config, config.dRlpr)) {
  appendRlprSchema(config_, schema_);
}

void RlprObserver::observe(const Percept& percept, Observation& out) const {
  out.n = grid_.write(percept.segments, out, 0);
  out.nc = 0;
}

PerceptNeeds RlprObserver::needs() const { return {config_.dRlpr, false, false}; }

void RlprObserver::geometry(const Percept& percept, ObserverGeometry& out) const {
  out.clear();
  addRlprGeometry(config_, polygons_, percept, out);
}

// ---- Colour views (task space only) ---------------------------------------------------------

ColorViewObserver::ColorViewObserver(const ObserverConfig& config) : config_(config) {
  assert(config.views >= 1 && config.views <= kMaxDims);
  appendColorSchema(config_, schema_);
}

void ColorViewObserver::observe(const Percept& percept, Observation& out) const {
  writeColors(config_, percept, out);
  out.n = config_.views;
  out.nc = 0;
}

PerceptNeeds ColorViewObserver::needs() const { return {0.0, true, false}; }

void ColorViewObserver::geometry(const Percept& percept, ObserverGeometry& out) const {
  out.clear();
  addColorRays(config_, percept, out);
}

// ---- le-RLPR ----------------------------------------------------------------------------------

LeRlprObserver::LeRlprObserver(const ObserverConfig& config)
    : config_(config),
      grid_(config.rlpr),
      polygons_(rlprRegionPolygons(config.rlpr, config.rlpr.dRlpr)) {
  assert(config.views >= 1 && config.views + rlprDims(config.rlpr) <= kMaxDims);
  appendColorSchema(config_, schema_);
  appendRlprSchema(config_.rlpr, schema_);
}

void LeRlprObserver::observe(const Percept& percept, Observation& out) const {
  writeColors(config_, percept, out);
  out.n = config_.views + grid_.write(percept.segments, out, config_.views);
  out.nc = 0;
}

PerceptNeeds LeRlprObserver::needs() const { return {config_.rlpr.dRlpr, true, false}; }

void LeRlprObserver::geometry(const Percept& percept, ObserverGeometry& out) const {
  out.clear();
  addRlprGeometry(config_.rlpr, polygons_, percept, out);
  addColorRays(config_, percept, out);
}

// ---- Point landmarks -------------------------------------------------------------------------

PointLandmarkObserver::PointLandmarkObserver(const ObserverConfig& config)
    : config_(config),
      grid_(config.rlpr),
      polygons_(rlprRegionPolygons(config.rlpr, config.rlpr.dRlpr)) {
  assert(config.sectors >= 1 && config.lMax >= 1 &&
         config.sectors * config.lMax + rlprDims(config.rlpr) <= kMaxDims);
  for (int s = 1; s <= config.sectors; ++s) {
    for (int l = 1; l <= config.lMax; ++l) {
      schema_.taskDims.push_back(static_cast<int>(schema_.names.size()));
      std::string name = numbered("L", s);
      if (config.lMax > 1) name += numbered(".", l);
      schema_.names.push_back(std::move(name));
      schema_.maxValues.push_back(config.colors);
    }
  }
  appendRlprSchema(config_.rlpr, schema_);
}

int PointLandmarkObserver::sectorOf(double bearing) const {
  // Sector k covers [(k - 1/2) w, (k + 1/2) w) with w = 2π / S.
  const double w = 2.0 * std::numbers::pi / static_cast<double>(config_.sectors);
  const auto k = static_cast<long>(std::floor((bearing + 0.5 * w) / w));
  const long s = config_.sectors;
  return static_cast<int>(((k % s) + s) % s);
}

void PointLandmarkObserver::select(const Percept& percept, Selection& sel) const {
  // Per sector an insertion-sorted list of the lMax nearest landmarks (ties: lower id first).
  sel.slot.fill(nullptr);
  const auto lMax = static_cast<size_t>(config_.lMax);
  auto closer = [](const Landmark& a, const Landmark& b) {
    return a.distance < b.distance || (a.distance == b.distance && a.id < b.id);
  };
  for (const Landmark& lm : percept.landmarks) {
    const size_t base = static_cast<size_t>(sectorOf(lm.bearing)) * lMax;
    for (size_t j = 0; j < lMax; ++j) {
      const Landmark* here = sel.slot[base + j];
      if (here != nullptr && !closer(lm, *here)) continue;
      // Shift the farther ones down one slot and insert here.
      for (size_t k = lMax - 1; k > j; --k) sel.slot[base + k] = sel.slot[base + k - 1];
      sel.slot[base + j] = &lm;
      break;
    }
  }
}

void PointLandmarkObserver::observe(const Percept& percept, Observation& out) const {
  Selection sel;
  select(percept, sel);
  const int m = config_.sectors * config_.lMax;
  for (int i = 0; i < m; ++i) {
    const Landmark* lm = sel.slot[static_cast<size_t>(i)];
    assert(lm == nullptr || (lm->color >= 1 && lm->color <= config_.colors));
    out.v[static_cast<size_t>(i)] = static_cast<int16_t>(lm != nullptr ? lm->color : 0);
  }
  out.n = m + grid_.write(percept.segments, out, m);
  out.nc = 0;
}

PerceptNeeds PointLandmarkObserver::needs() const { return {config_.rlpr.dRlpr, false, true}; }

void PointLandmarkObserver::geometry(const Percept& percept, ObserverGeometry& out) const {
  out.clear();
  addRlprGeometry(config_.rlpr, polygons_, percept, out);
  const double w = 2.0 * std::numbers::pi / static_cast<double>(config_.sectors);
  for (int s = 0; s < config_.sectors; ++s)
    out.sectors.push_back({(static_cast<double>(s) - 0.5) * w, (static_cast<double>(s) + 0.5) * w});
  Selection sel;
  select(percept, sel);
  for (int i = 0; i < config_.sectors * config_.lMax; ++i) {
    const Landmark* lm = sel.slot[static_cast<size_t>(i)];
    if (lm != nullptr) out.landmarks.push_back({i / config_.lMax, i % config_.lMax, *lm});
  }
}

// ---- Metric (x, y, θ) ------------------------------------------------------------------------

MetricObserver::MetricObserver() { schema_.continuousNames = {"x", "y", "theta"}; }

void MetricObserver::observe(const Percept& percept, Observation& out) const {
  out.n = 0;
  out.nc = 3;
  out.c[0] = percept.x;
  out.c[1] = percept.y;
  out.c[2] = percept.theta;
}

PerceptNeeds MetricObserver::needs() const { return {}; }

void MetricObserver::geometry(const Percept& /*percept*/, ObserverGeometry& out) const {
  out.clear();
}

// ---- Factory ----------------------------------------------------------------------------------

const std::vector<Named<ObserverKind>>& observerKindNames() {
  static const std::vector<Named<ObserverKind>> kNames = {
      {ObserverKind::kLeRlpr, "le-rlpr"},
      {ObserverKind::kRlpr, "rlpr"},
      {ObserverKind::kTaskSpace, "task-space"},
      {ObserverKind::kPointLandmarks, "point-landmarks"},
      {ObserverKind::kMetric, "metric"}};
  return kNames;
}

const std::vector<std::string>& observerNames() {
  static const std::vector<std::string> names = namesOf(observerKindNames());
  return names;
}

namespace {

std::string checkLandmarks(const std::string& who, const ObserverConfig& config, int structure) {
  if (config.colors < 1 || config.colors > kMaxColors)
    return who + ": colors must be in 1.." + std::to_string(kMaxColors) + ", got " +
           std::to_string(config.colors);
  if (config.sectors < 1 || config.sectors > kMaxDims)
    return who + ": landmarks.sectors must be in 1.." + std::to_string(kMaxDims) + ", got " +
           std::to_string(config.sectors);
  if (config.lMax < 1 || config.lMax > kMaxDims)
    return who + ": landmarks.l_max must be in 1.." + std::to_string(kMaxDims) + ", got " +
           std::to_string(config.lMax);
  if (config.sectors * config.lMax + structure > kMaxDims)
    return who + ": landmarks.sectors * landmarks.l_max = " +
           std::to_string(config.sectors * config.lMax) + " plus " + std::to_string(structure) +
           " RLPR dims exceeds " + std::to_string(kMaxDims) + " dims";
  return "";
}

}  // namespace

std::string validateObserverConfig(ObserverKind kind, const ObserverConfig& config) {
  const std::string who = std::string("observer '") + observerName(kind) + "'";
  if (kind == ObserverKind::kMetric) return "";
  if (kind == ObserverKind::kTaskSpace) return checkColors(who, config, 0);
  if (std::string e = checkRlpr(who, config.rlpr); !e.empty()) return e;
  const int structure = rlprDims(config.rlpr);
  if (kind == ObserverKind::kLeRlpr) return checkColors(who, config, structure);
  if (kind == ObserverKind::kPointLandmarks) return checkLandmarks(who, config, structure);
  return "";  // rlpr
}

std::unique_ptr<Observer> makeObserver(ObserverKind kind, const ObserverConfig& config,
                                       std::string& error) {
  error = validateObserverConfig(kind, config);
  if (!error.empty()) return nullptr;
  switch (kind) {
    case ObserverKind::kLeRlpr:
      return std::make_unique<LeRlprObserver>(config);
    case ObserverKind::kRlpr:
      return std::make_unique<RlprObserver>(config.rlpr);
    case ObserverKind::kTaskSpace:
      return std::make_unique<ColorViewObserver>(config);
    case ObserverKind::kPointLandmarks:
      return std::make_unique<PointLandmarkObserver>(config);
    case ObserverKind::kMetric:
      break;
  }
  return std::make_unique<MetricObserver>();
}

std::unique_ptr<Observer> makeObserver(const std::string& name, const ObserverConfig& config,
                                       std::string& error) {
  ObserverKind kind;
  if (!parseNamed(observerKindNames(), name, kind)) {
    std::string valid;
    for (const std::string& n : observerNames()) valid += (valid.empty() ? "" : ", ") + n;
    error = "unknown observer '" + name + "' (valid: " + valid + ")";
    return nullptr;
  }
  return makeObserver(kind, config, error);
}

}  // namespace rl
