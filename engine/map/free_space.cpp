#include "engine/map/free_space.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "engine/map/raster.h"

namespace engine {

namespace {

// Maps wider than this (metres) are not rasterised at all: their grid would be meaningless.
constexpr double kMaxExtent = 1.0e6;

// Bounding box of a region; false if it has no finite extent.
bool regionBounds(const Region& r, Vec2& lo, Vec2& hi) {
  if (r.kind == Region::Kind::kDisc) {
    if (!r.center.allFinite() || !std::isfinite(r.radius)) return false;
    const double rad = std::max(0.0, r.radius);
    lo = r.center - Vec2(rad, rad);
    hi = r.center + Vec2(rad, rad);
    return true;
  }
  bool any = false;
  for (const Vec2& p : r.polygon) {
    if (!p.allFinite()) return false;
    lo = any ? Vec2(lo.cwiseMin(p)) : p;
    hi = any ? Vec2(hi.cwiseMax(p)) : p;
    any = true;
  }
  return any;
}

}  // namespace

Vec2 regionAnchor(const Region& r) {
  if (r.kind == Region::Kind::kDisc || r.polygon.empty()) return r.center;
  Vec2 s = Vec2::Zero();
  for (const Vec2& p : r.polygon) s += p;
  return s / static_cast<double>(r.polygon.size());
}

FreeSpace::FreeSpace(const Map& map, double resolution, double radius, std::size_t maxCells) {
  assert(resolution > 0.0 && maxCells > 0);
  cell_ = (std::isfinite(resolution) && resolution > 0.0) ? resolution : 0.05;
  const double r = (std::isfinite(radius) && radius > 0.0) ? radius : 0.0;
  goalComponents_.resize(map.goals.size());

  // Bounds of everything that matters: walls, goals, starts.
  Vec2 lo(0, 0), hi(0, 0);
  bool any = false;
  auto grow = [&](const Vec2& l, const Vec2& h) {
    lo = any ? Vec2(lo.cwiseMin(l)) : l;
    hi = any ? Vec2(hi.cwiseMax(h)) : h;
    any = true;
  };
  for (const Wall& w : map.walls) {
    if (w.a.allFinite() && w.b.allFinite()) grow(w.a.cwiseMin(w.b), w.a.cwiseMax(w.b));
  }
  for (const auto* regions : {&map.goals, &map.starts}) {
    for (const Region& reg : *regions) {
      Vec2 l, h;
      if (regionBounds(reg, l, h)) grow(l, h);
    }
  }
  const Vec2 extent = hi - lo;
  if (!any || extent.maxCoeff() > kMaxExtent) return;

  // A margin of free cells around everything lets an open map be told from an enclosed one.
  for (int attempt = 0; attempt < 4; ++attempt) {
    const double margin = r + 2.0 * cell_;
    origin_ = lo - Vec2(margin, margin);
    const Vec2 size = extent + 2.0 * Vec2(margin, margin);
    const double c = std::ceil(size.x() / cell_), rw = std::ceil(size.y() / cell_);
    if (c * rw <= static_cast<double>(maxCells)) {
      cols_ = static_cast<int>(c);
      rows_ = static_cast<int>(rw);
      break;
    }
    cell_ = std::sqrt(size.x() * size.y() / static_cast<double>(maxCells)) * 1.01;
  }
  if (cols_ == 0) return;
  rasterise(map, r);
  label();
  markGoals(map);
}

void FreeSpace::rasterise(const Map& map, double radius) {
  component_.assign(static_cast<size_t>(cols_) * static_cast<size_t>(rows_), 0);
  for (const Wall& w : map.walls) {
    forEachCellNearSegment(w.a, w.b, radius, origin_, cell_, cols_, rows_,
                           [&](int i, int j) { component_[i + j * cols_] = -1; });
  }
}

void FreeSpace::label() {
  // Every free cell starts unlabelled (0 after rasterise); flood fill gives ids 0, 1, ...
  for (int& c : component_) c = (c == -1) ? -1 : -2;
  std::vector<int> queue;
  const int n = cols_ * rows_;
  for (int start = 0; start < n; ++start) {
    if (component_[start] != -2) continue;
    const int id = static_cast<int>(components_.size());
    FreeComponent comp;
    comp.firstCell = start;
    queue.assign(1, start);
    component_[start] = id;
    for (size_t q = 0; q < queue.size(); ++q) {
      const int c = queue[q];
      const int i = c % cols_, j = c / cols_;
      ++comp.cells;
      if (i == 0 || j == 0 || i == cols_ - 1 || j == rows_ - 1) comp.touchesBorder = true;
      const int next[4] = {i > 0 ? c - 1 : -1, i < cols_ - 1 ? c + 1 : -1, j > 0 ? c - cols_ : -1,
                           j < rows_ - 1 ? c + cols_ : -1};
      for (int nb : next) {
        if (nb >= 0 && component_[nb] == -2) {
          component_[nb] = id;
          queue.push_back(nb);
        }
      }
    }
    comp.area = comp.cells * cell_ * cell_;
    components_.push_back(comp);
  }
}

void FreeSpace::markGoals(const Map& map) {
  for (size_t g = 0; g < map.goals.size(); ++g) {
    std::vector<int>& comps = goalComponents_[g];
    for (int c : allFreeCellsIn(map.goals[g])) {
      const int id = component_[c];
      if (std::find(comps.begin(), comps.end(), id) == comps.end()) comps.push_back(id);
    }
    std::sort(comps.begin(), comps.end());
    for (int id : comps) components_[id].hasGoal = true;
  }
  for (int c = 0; c < cols_ * rows_; ++c) {
    const int id = component_[c];
    if (id >= 0 && components_[id].hasGoal) freeCells_.push_back(c);
  }
  for (const FreeComponent& comp : components_) {
    if (comp.hasGoal && comp.touchesBorder) enclosed_ = false;
  }
}

std::vector<int> FreeSpace::allFreeCellsIn(const Region& region) const {
  std::vector<int> out;
  Vec2 lo, hi;
  if (cols_ == 0 || !regionBounds(region, lo, hi)) return out;
  auto index = [&](double v, double o, int n) {
    return static_cast<int>(std::clamp(std::floor((v - o) / cell_), 0.0, n - 1.0));
  };
  const int i0 = index(lo.x(), origin_.x(), cols_), i1 = index(hi.x(), origin_.x(), cols_);
  const int j0 = index(lo.y(), origin_.y(), rows_), j1 = index(hi.y(), origin_.y(), rows_);
  for (int j = j0; j <= j1; ++j) {
    for (int i = i0; i <= i1; ++i) {
      const int c = i + j * cols_;
      if (component_[c] >= 0 && region.contains(cellCenter(c))) out.push_back(c);
    }
  }
  // A region smaller than a cell still owns the free cell under its anchor point.
  if (out.empty()) {
    const int c = cellAt(regionAnchor(region));
    if (c >= 0 && component_[c] >= 0) out.push_back(c);
  }
  return out;
}

bool FreeSpace::isFree(const Vec2& p) const {
  const int id = componentOf(cellAt(p));
  return id >= 0 && components_[id].hasGoal;
}

Vec2 FreeSpace::cellCenter(int cell) const {
  assert(cell >= 0 && cell < cols_ * rows_);
  const int i = cell % cols_, j = cell / cols_;
  return origin_ + Vec2((i + 0.5) * cell_, (j + 0.5) * cell_);
}

double FreeSpace::area() const { return static_cast<double>(freeCells_.size()) * cell_ * cell_; }

int FreeSpace::cellAt(const Vec2& p) const {
  if (cols_ == 0 || !p.allFinite()) return -1;
  const double fi = std::floor((p.x() - origin_.x()) / cell_);
  const double fj = std::floor((p.y() - origin_.y()) / cell_);
  if (fi < 0 || fj < 0 || fi >= cols_ || fj >= rows_) return -1;
  return static_cast<int>(fi) + static_cast<int>(fj) * cols_;
}

int FreeSpace::componentOf(int cell) const {
  if (cell < 0 || cell >= cols_ * rows_) return -1;
  return component_[cell];
}

const std::vector<int>& FreeSpace::goalComponents(int goal) const {
  if (goal < 0 || goal >= static_cast<int>(goalComponents_.size())) return noComponents_;
  return goalComponents_[goal];
}

std::vector<int> FreeSpace::cellsIn(const Region& region) const {
  std::vector<int> out = allFreeCellsIn(region);
  std::erase_if(out, [&](int c) { return !components_[component_[c]].hasGoal; });
  return out;
}

std::vector<int> FreeSpace::startCells(const std::vector<Region>& starts) const {
  if (starts.empty()) return freeCells_;
  std::vector<int> out;
  for (const Region& s : starts) {
    for (int c : cellsIn(s)) out.push_back(c);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

bool FreeSpace::goalReachable(int goal, const std::vector<Region>& starts) const {
  const std::vector<int>& comps = goalComponents(goal);
  if (comps.empty()) return false;
  if (starts.empty()) return true;
  for (const Region& s : starts) {
    for (int c : allFreeCellsIn(s)) {
      if (std::binary_search(comps.begin(), comps.end(), component_[c])) return true;
    }
  }
  return false;
}

}  // namespace engine
