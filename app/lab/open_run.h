// Opening a run folder (docs/training.md): its config.json, map copy and learned table into a
// ready session, with the few settings a caller may change for a look at it (another map,
// another seed, another test set).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "app/lab/session.h"
#include "app/lab/training.h"

namespace lab {

/// What a caller changes of a run folder's configuration when opening it.
struct RunOverrides {
  std::string map;                   ///< another map file to run on (empty: the folder's copy)
  std::optional<uint64_t> seed;      ///< seed of the run's generator (sensor and motion noise)
  std::optional<int> evalStarts;     ///< size of the test set, >= 1
  std::optional<uint64_t> evalSeed;  ///< seed of the test set
};

/// The run's configuration with `overrides` applied (config.map names the map run on).
TrainConfig overriddenConfig(const TrainConfig& config, const RunOverrides& overrides);

/// Opens a complete run folder (loadRunFolder's checks) into a session (startRun) on the
/// folder's own map copy, or on overrides.map, with the learned table as its agent; nullptr with a
/// message if the folder, the map or the overridden configuration is bad.
std::unique_ptr<Session> openRun(const std::string& dir, const RunOverrides& overrides,
                                 std::string& error);

/// Opens an interrupted run folder (config.json and map.json; train --resume) into a session
/// restored from its checkpoint when it has one: `done` receives the episodes and evaluations so
/// far (empty without a checkpoint). nullptr with a message on a bad folder or checkpoint.
std::unique_ptr<Session> openInterruptedRun(const std::string& dir, TrainResult& done,
                                            std::string& error);

}  // namespace lab
