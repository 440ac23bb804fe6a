// The configuration of one training run: every parameter of docs/method.md with its default, read
// from and written to JSON (config.json of a run folder, or --config FILE) by one field
// description.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "engine/sim/episode.h"
#include "engine/sim/sensors.h"
#include "engine/sim/world.h"
#include "rl/agent.h"
#include "rl/names.h"
#include "rl/observers.h"
#include "rl/sitsa.h"

namespace lab {

/// Periodic greedy evaluation from a fixed set of test starts, held out from training.
struct EvalConfig {
  int every = 500;            ///< episodes between evaluations (0: only at the end)
  int starts = 100;           ///< size of the fixed test set of start poses
  uint64_t seed = 0x7e57;     ///< seed of the test set (separate stream from training)
  /// Training never starts closer than this to a test start's position, metres (0: no hold-out;
  /// the default is the robot radius of the shipped maps).
  double holdoutRadius = 0.2;
};

/// Temporally extended actions (book §4.5.3, an option): the chosen action is repeated
/// until the observation changes or maxRepeat actions were taken; learning sees one SMDP step.
struct ExtendedActionConfig {
  bool enabled = false;  ///< off: every action is a decision
  int maxRepeat = 8;     ///< most repetitions of one decision
};

/// The method a configuration asks for, unset for auto: resolveConfig then picks tstc for le-rlpr
/// and point-landmarks, plain for rlpr and task-space, tiles for metric.
using MethodChoice = std::optional<rl::Method>;

/// Name table of the method choices: auto (unset), then rl::methodNames().
const std::vector<rl::Named<MethodChoice>>& methodChoiceNames();

/// The name of a method choice: "auto" or the method's name.
inline const char* methodChoiceName(MethodChoice method) {
  return rl::nameOf(methodChoiceNames(), method);
}

/// Everything needed to reproduce one training run.
struct TrainConfig {
  std::string map = "maps/office.json";  ///< map file (recorded as given)
  /// observer: le-rlpr, rlpr, task-space, point-landmarks, metric
  rl::ObserverKind repr = rl::ObserverKind::kLeRlpr;
  MethodChoice method;  ///< auto (unset), tstc, plain; on metric: tiles, acmac, grid
  uint64_t seed = 1;                     ///< seed of the run's generator
  int episodes = 20000;                  ///< training episodes
  EvalConfig eval;
  ExtendedActionConfig extended;
  engine::MotionConfig motion;
  engine::EpisodeConfig episode;
  engine::SensorConfig sensors;
  rl::ObserverConfig observer;
  rl::AgentConfig agent;
  rl::SitsaConfig sitsa;  ///< SITSA thresholds (used by train --method sitsa)
};

/// Fills derived values (agent.method from method, observer views from the sensors) and checks
/// that the pieces fit together (e.g. tstc needs a structure space); false with a message if not.
bool resolveConfig(TrainConfig& config, std::string& error);

/// Visits every field of a TrainConfig with its JSON name, range and meaning.
class ConfigVisitor {
 public:
  virtual ~ConfigVisitor() = default;
  virtual void section(const char* name, const std::function<void()>& body) = 0;
  virtual void number(const char* name, double& v, double lo, double hi) = 0;
  virtual void integer(const char* name, int& v, int lo, int hi) = 0;
  virtual void seed(const char* name, uint64_t& v) = 0;
  virtual void flag(const char* name, bool& v) = 0;
  virtual void choice(const char* name, std::string& v, const std::vector<std::string>& allowed) = 0;
};

/// Describes the whole configuration to a visitor.
void visitConfig(TrainConfig& config, ConfigVisitor& visitor);

/// The configuration as JSON text (stable order, 2-space indentation).
std::string configToJson(const TrainConfig& config);

/// Reads a configuration; unknown keys, wrong types and out-of-range values are errors naming
/// `source` and the field path (e.g. "run/config.json: agent.alpha: 1.5 is outside [0, 1]").
/// Fields missing from the JSON keep the values already in `config`.
bool configFromJson(const std::string& text, const std::string& source, TrainConfig& config,
                    std::string& error);

/// Sets the field at `path` from its text (e.g. "repr", "metric"); errors name the path.
bool setConfigValue(TrainConfig& config, const std::string& path, const std::string& value,
                    std::string& error);

/// Sets one field from "path=value" (e.g. "agent.alpha=0.2"); errors name the path.
bool setConfigField(TrainConfig& config, const std::string& assignment, std::string& error);

/// All field paths with their current values, one "path = value" per line (for --help-config).
std::string describeConfig(const TrainConfig& config);

}  // namespace lab
