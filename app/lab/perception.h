// What the robot perceives on a map under one configuration: the sensors and the observer
// (docs/training.md). No learner and no episodes: views, censuses, evaluation and training all
// observe through it.
#pragma once

#include <memory>
#include <random>
#include <string>

#include "app/lab/config.h"
#include "engine/map/map.h"
#include "engine/sim/percept.h"
#include "rl/observers.h"
#include "rl/percept.h"
#include "rl/sitsa.h"

namespace engine {
class World;
}  // namespace engine

namespace lab {

/// Converts an engine percept (plus the pose) into the plain rl percept.
void toRlPercept(const engine::Percept& in, const engine::Pose& pose, rl::Percept& out);

/// The sensors and observer of a resolved configuration on a map.
class Perception {
 public:
  /// Resolves `config` (resolveConfig), builds its observer and the sensor configuration that
  /// observer needs; fails with a message on a bad config or a map with more colours than
  /// observer.colors.
  static std::unique_ptr<Perception> create(const engine::Map& map, const TrainConfig& config,
                                            std::string& error);
  ~Perception();
  Perception(const Perception&) = delete;
  Perception& operator=(const Perception&) = delete;

  /// Senses and observes at a pose (no robot moves; sensor noise from a generator of the seed).
  void observeAt(const engine::Pose& pose, engine::Percept& percept, rl::Observation& obs) const;
  /// Senses at `world`'s robot pose and observes into `obs` (through `theta` when not null).
  void senseObserve(const engine::World& world, std::mt19937_64& rng, engine::Percept& percept,
                    rl::Percept& rp, rl::Observation& obs, const rl::SitsaTransform* theta) const;

  /// The map perceived.
  const engine::Map& map() const { return map_; }
  /// The resolved configuration (agent.method and the observer's views filled in).
  const TrainConfig& config() const { return config_; }
  /// The observer of config().repr.
  const rl::Observer& observer() const { return *observer_; }
  /// The sensor configuration actually used (segment range reduced to what the observer needs).
  const engine::SensorConfig& sensing() const { return sensing_; }

 private:
  Perception(const engine::Map& map, const TrainConfig& config);
  engine::Map map_;
  TrainConfig config_;
  engine::SensorConfig sensing_;
  std::unique_ptr<rl::Observer> observer_;
  std::unique_ptr<engine::World> world_;  // the walls observeAt senses
};

/// How finely an observer partitions a map's free space: observations at every free cell centre
/// of a grid (the free space connected to a goal) and evenly spaced headings.
struct ObservationCensus {
  size_t poses = 0;              ///< poses sampled
  size_t distinct = 0;           ///< distinct observations omega
  size_t singletons = 0;         ///< observations seen at exactly one sampled pose
  size_t distinctTask = 0;       ///< distinct task-space parts tsd(omega)
  size_t distinctStructure = 0;  ///< distinct structure-space parts ssd(omega)
};

/// The census of `perception`'s observer on its map: cells of `cell` metres, `headings`
/// headings per cell. Fails (false, message) for a representation without discrete
/// observations or non-positive sizes.
bool observationCensus(const Perception& perception, double cell, int headings,
                       ObservationCensus& out, std::string& error);

}  // namespace lab
