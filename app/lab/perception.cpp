#include "app/lab/perception.h"

#include <algorithm>
#include <unordered_map>
#include <unordered_set>

#include "engine/map/free_space.h"
#include "engine/sim/sensors.h"
#include "engine/sim/world.h"
#include "rl/obs_index.h"

namespace lab {

void toRlPercept(const engine::Percept& in, const engine::Pose& pose, rl::Percept& out) {
  out.segments.resize(in.segments.size());
  for (size_t i = 0; i < in.segments.size(); ++i) {
    out.segments[i].a = in.segments[i].a;
    out.segments[i].b = in.segments[i].b;
  }
  out.colors.assign(in.colors.begin(), in.colors.end());
  out.landmarks.resize(in.landmarks.size());
  for (size_t i = 0; i < in.landmarks.size(); ++i) {
    const engine::LandmarkSighting& s = in.landmarks[i];
    out.landmarks[i] = rl::Landmark{s.id, s.color, s.bearing, s.distance};
  }
  out.x = pose.x;
  out.y = pose.y;
  out.theta = pose.theta;
}

Perception::Perception(const engine::Map& map, const TrainConfig& config)
    : map_(map), config_(config) {}

Perception::~Perception() = default;

std::unique_ptr<Perception> Perception::create(const engine::Map& map, const TrainConfig& config,
                                               std::string& error) {
  std::unique_ptr<Perception> p(new Perception(map, config));
  if (!resolveConfig(p->config_, error)) return nullptr;
  p->observer_ = rl::makeObserver(p->config_.repr, p->config_.observer, error);
  if (!p->observer_) return nullptr;
  if (static_cast<int>(map.palette.size()) > p->config_.observer.colors) {
    error = "map " + map.name + " has " + std::to_string(map.palette.size()) +
            " colours but observer.colors is " + std::to_string(p->config_.observer.colors);
    return nullptr;
  }
  // Sense only what the observer reads. Walls no farther than it looks (occluders of a point are
  // always nearer than it, so clipping the perception there changes nothing it sees); no colour
  // views or point landmarks unless it reads them (the views then draw none either).
  const rl::PerceptNeeds needs = p->observer_->needs();
  p->sensing_ = p->config_.sensors;
  p->sensing_.segmentRange = std::min(p->sensing_.segmentRange, needs.segmentRange);
  if (!needs.colors) p->sensing_.numColorRays = 0;
  p->sensing_.pointLandmarks = needs.landmarks;
  p->world_ = std::make_unique<engine::World>(map, p->config_.motion);
  return p;
}

void Perception::observeAt(const engine::Pose& pose, engine::Percept& percept,
                           rl::Observation& obs) const {
  std::mt19937_64 rng(config_.seed ^ 0x0b5e7e);
  engine::senseAt(*world_, pose, sensing_, rng, percept);
  rl::Percept p;
  toRlPercept(percept, pose, p);
  observer_->observe(p, obs);
}

void Perception::senseObserve(const engine::World& world, std::mt19937_64& rng,
                              engine::Percept& percept, rl::Percept& rp, rl::Observation& obs,
                              const rl::SitsaTransform* theta) const {
  engine::sense(world, sensing_, rng, percept);
  toRlPercept(percept, world.pose(), rp);
  observer_->observe(rp, obs);
  if (theta) obs = theta->apply(obs);
}

bool observationCensus(const Perception& perception, double cell, int headings,
                       ObservationCensus& out, std::string& error) {
  out = ObservationCensus{};
  const rl::Schema& schema = perception.observer().schema();
  if (schema.names.empty()) {
    error = std::string("census: representation ") + rl::observerName(perception.config().repr) +
            " has no discrete observations to count";
    return false;
  }
  if (!(cell > 0.0) || headings < 1) {
    error = "census: cell must be > 0 m and headings >= 1";
    return false;
  }
  const engine::Map& map = perception.map();
  engine::FreeSpace free(map, cell, map.robot.radius);
  std::unordered_map<uint64_t, uint32_t> counts;
  std::unordered_set<uint64_t> task, structure;
  engine::Percept percept;
  rl::Observation obs;
  for (int c : free.freeCells()) {
    const engine::Vec2 p = free.cellCenter(c);
    for (int h = 0; h < headings; ++h) {
      perception.observeAt(engine::Pose{p.x(), p.y(), 2.0 * engine::kPi * h / headings}, percept,
                           obs);
      ++out.poses;
      ++counts[obs.key()];
      task.insert(rl::projectDims(obs, schema.taskDims).key());
      structure.insert(rl::projectDims(obs, schema.structureDims).key());
    }
  }
  out.distinct = counts.size();
  for (const auto& kv : counts) out.singletons += kv.second == 1 ? 1 : 0;
  out.distinctTask = task.size();
  out.distinctStructure = structure.size();
  return true;
}

}  // namespace lab
