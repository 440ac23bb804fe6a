#include "engine/sim/episode.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "base/random.h"
#include "engine/map/free_space.h"

namespace engine {

namespace {

double regionArea(const Region& r) {
  if (r.kind == Region::Kind::kDisc) return kPi * r.radius * r.radius;
  return r.polygon.size() >= 3 ? std::abs(polygonArea(r.polygon)) : 0.0;
}

// SplitMix64 finaliser: decorrelates the test-start stream from a training seed of equal value.
uint64_t mixSeed(uint64_t x) {
  x += 0x9E3779B97F4A7C15ull ^ 0x7e57'57a7'75e7'0000ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

}  // namespace

bool inGoal(const Map& map, const Vec2& p) {
  for (const Region& g : map.goals)
    if (g.contains(p)) return true;
  return false;
}

StartSampler::StartSampler(const Map& map, const StartConfig& config)
    : map_(map), config_(config) {
  std::vector<Box> boxes;
  boxes.reserve(map.walls.size());
  for (const Wall& w : map.walls) boxes.push_back({w.a.cwiseMin(w.b), w.a.cwiseMax(w.b)});
  walls_ = SpatialGrid(boxes);
  free_ = std::make_unique<FreeSpace>(map, config.cell, map.robot.radius);
  double total = 0.0;
  for (const Region& r : map.starts) {
    total += regionArea(r);
    regionCdf_.push_back(total);
  }
}

StartSampler::~StartSampler() = default;
StartSampler::StartSampler(StartSampler&&) noexcept = default;
StartSampler& StartSampler::operator=(StartSampler&&) noexcept = default;

std::optional<StartSampler> StartSampler::create(const Map& map, std::string& error,
                                                 const StartConfig& config) {
  StartSampler s(map, config);
  if (!map.starts.empty() && !(s.regionCdf_.back() > 0.0)) {
    error = "map '" + map.name + "': the start regions have no area";
    return std::nullopt;
  }
  // Candidate cells, and a deterministic fallback: the first one whose centre is a valid start.
  std::vector<int> cells = s.free_->startCells(map.starts);
  bool found = false;
  for (int c : cells) {
    Vec2 p = s.free_->cellCenter(c);
    if (s.valid({p.x(), p.y(), 0.0})) {
      s.fallback_ = {p.x(), p.y(), 0.0};
      found = true;
      break;
    }
  }
  if (!found) {
    error = "map '" + map.name + "': no collision-free start " +
            (map.starts.empty() ? std::string("connected to a goal")
                                : std::string("in the start regions connected to a goal"));
    return std::nullopt;
  }
  if (map.starts.empty()) s.cells_ = std::move(cells);
  return s;
}

bool StartSampler::collides(const Vec2& p) const {
  const double r = map_.robot.radius;
  bool hit = false;
  walls_.forEachNear(p - Vec2(r, r), p + Vec2(r, r), [&](int i) {
    const Wall& w = map_.walls[static_cast<size_t>(i)];
    if (!hit && distancePointSegment(p, w.a, w.b) < r) hit = true;
  });
  return hit;
}

bool StartSampler::valid(const Pose& pose) const {
  Vec2 p(pose.x, pose.y);
  if (!p.allFinite() || collides(p) || inGoal(map_, p) || !free_->isFree(p)) return false;
  if (map_.starts.empty()) return true;
  for (const Region& r : map_.starts)
    if (r.contains(p)) return true;
  return false;
}

bool StartSampler::excluded(const Pose& pose) const {
  const Vec2 p(pose.x, pose.y);
  const double r2 = excludeRadius_ * excludeRadius_;
  bool near = false;
  excludedGrid_.forEachNear(p, p, [&](int i) {
    if (!near && (excluded_[static_cast<size_t>(i)] - p).squaredNorm() < r2) near = true;
  });
  return near;
}

void StartSampler::exclude(const std::vector<Pose>& poses, double radius) {
  assert(radius > 0.0 && excluded_.empty());
  excludeRadius_ = radius;
  std::vector<Box> boxes;
  boxes.reserve(poses.size());
  for (const Pose& q : poses) {
    excluded_.emplace_back(q.x, q.y);
    boxes.push_back({excluded_.back() - Vec2(radius, radius),
                     excluded_.back() + Vec2(radius, radius)});
  }
  // Cells about the disc size: a query meets a handful of candidates at most.
  excludedGrid_ = SpatialGrid(boxes, GridConfig{std::max(2.0 * radius, 0.05)});
}

double StartSampler::excludedShare() const {
  const std::vector<int> cells = free_->startCells(map_.starts);
  if (cells.empty() || excluded_.empty()) return 0.0;
  size_t held = 0;
  for (int c : cells) {
    const Vec2 p = free_->cellCenter(c);
    held += excluded({p.x(), p.y(), 0.0}) ? 1 : 0;
  }
  return static_cast<double>(held) / static_cast<double>(cells.size());
}

// A uniform point of the sampling domain (before the validity test). Each draw is a statement
// of its own: the order of two draws in one expression would be up to the compiler.
bool StartSampler::candidate(std::mt19937_64& rng, Vec2& p) const {
  auto u = [&rng] { return base::uniform01(rng); };
  if (map_.starts.empty()) {
    // Uniform over the free cells: a cell, then a point in it.
    Vec2 c = free_->cellCenter(cells_[base::uniformIndex(rng, cells_.size())]);
    double h = free_->cellSize();
    const double dx = u() - 0.5;
    const double dy = u() - 0.5;
    p = c + Vec2(dx * h, dy * h);
    return true;
  }
  // A region by area, then a uniform point in it.
  double a = u() * regionCdf_.back();
  size_t k = static_cast<size_t>(std::upper_bound(regionCdf_.begin(), regionCdf_.end(), a) -
                                 regionCdf_.begin());
  const Region& r = map_.starts[std::min(k, map_.starts.size() - 1)];
  if (r.kind == Region::Kind::kDisc) {
    const double rad = r.radius * std::sqrt(u());
    const double ang = 2.0 * kPi * u();
    p = r.center + rad * Vec2(std::cos(ang), std::sin(ang));
    return true;
  }
  Vec2 lo = r.polygon[0], hi = r.polygon[0];
  for (const Vec2& v : r.polygon) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const double fx = u();
  const double fy = u();
  p = lo + Vec2(fx * (hi.x() - lo.x()), fy * (hi.y() - lo.y()));
  return r.contains(p);
}

Pose StartSampler::sample(std::mt19937_64& rng) const {
  for (int t = 0; t < config_.maxTries; ++t) {
    Vec2 p;
    if (!candidate(rng, p)) continue;
    Pose pose{p.x(), p.y(), wrapAngle(base::uniformReal(rng, -kPi, kPi))};
    if (valid(pose) && !excluded(pose)) return pose;
  }
  return fallback_;
}

std::vector<Pose> makeTestStarts(const StartSampler& sampler, int count, uint64_t seed) {
  std::mt19937_64 rng(mixSeed(seed));
  std::vector<Pose> starts;
  starts.reserve(static_cast<size_t>(std::max(count, 0)));
  for (int i = 0; i < count; ++i) starts.push_back(sampler.sample(rng));
  return starts;
}

Episode::Episode(World& world, const EpisodeConfig& config) : world_(&world), config_(config) {}

void Episode::begin(const Pose& start) {
  world_->setPose(start);
  steps_ = 0;
  return_ = 0.0;
  done_ = false;
}

EpisodeStep Episode::step(int action, std::mt19937_64& rng) {
  assert(!done_);
  EpisodeStep s;
  s.move = world_->step(action, rng);
  ++steps_;
  s.collision = s.move.collision;
  if (s.collision) {
    // A touch: terminal, or undo the move and carry on (the reward is given either way).
    s.reward = config_.rewardCollision;
    if (config_.collisionTerminal) {
      s.done = true;
    } else {
      world_->setPose(s.move.before);
      s.move.after = s.move.before;
    }
  } else if (inGoal(world_->map(), {s.move.after.x, s.move.after.y})) {
    s.goal = true;
    s.reward = config_.rewardGoal;
    s.done = true;
  } else {
    s.reward = config_.rewardStep;
  }
  if (!s.done && steps_ >= config_.maxSteps) {
    s.timeout = true;
    s.done = true;
  }
  return_ += s.reward;
  done_ = s.done;
  return s;
}

}  // namespace engine
