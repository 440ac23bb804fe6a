#include "rl/agent.h"

#include <cassert>
#include <cmath>
#include <cstdio>

namespace rl {
namespace {

// The JSON name of the tile width of continuous dimension i (x, y, theta in degrees).
std::string widthName(size_t i) {
  static const char* const kNames[] = {"width_x", "width_y", "width_theta_deg"};
  return i < 3 ? kNames[i] : "widths[" + std::to_string(i) + "]";
}

// "[lo, hi]" with the shortest decimals.
std::string closedRange(double lo, double hi) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "[%g, %g]", lo, hi);
  return buf;
}

bool inUnit(double x) { return x >= 0.0 && x <= 1.0; }

std::string validateDims(const std::vector<int>& dims, const Schema& schema, const char* field) {
  for (int d : dims)
    if (d < 0 || d >= static_cast<int>(schema.names.size()))
      return std::string("schema.") + field + ": index " + std::to_string(d) + " out of range";
  return {};
}

}  // namespace

std::string validateAgentConfig(const AgentConfig& c, const Schema& schema, int numActions) {
  const Method m = c.method;
  if (numActions < 1 || numActions > kMaxActions)
    return "agent.numActions: " + std::to_string(numActions) + " not in 1.." +
           std::to_string(kMaxActions);
  if (!(c.alpha > 0.0 && c.alpha <= 1.0)) return "agent.alpha: must lie in (0, 1]";
  if (!inUnit(c.gamma)) return "agent.gamma: must lie in [0, 1]";
  if (!inUnit(c.lambda)) return "agent.lambda: must lie in [0, 1]";
  if (!inUnit(c.epsilon)) return "agent.epsilon: must lie in [0, 1]";
  if (!std::isfinite(c.q0)) return "agent.q0: must be finite";
  if (!(c.traceCutoff >= kMinTraceCutoff && c.traceCutoff <= kMaxTraceCutoff))
    return "agent.trace_cutoff: must lie in " + closedRange(kMinTraceCutoff, kMaxTraceCutoff);
  if (!(c.advantage >= 0.0 && c.advantage < 1.0)) return "agent.advantage: must lie in [0, 1)";
  if (!(c.structureStep > 0.0 && c.structureStep <= 1.0))
    return "agent.structure_step: must lie in (0, 1]";
  if (std::string e = validateSchedule(c.epsilonSchedule); !e.empty()) return "agent." + e;
  if (schema.maxValues.size() != schema.names.size() || schema.names.size() > kMaxDims)
    return "schema: names and maxValues differ in size or exceed " + std::to_string(kMaxDims);
  if (std::string e = validateDims(schema.taskDims, schema, "taskDims"); !e.empty()) return e;
  if (std::string e = validateDims(schema.structureDims, schema, "structureDims"); !e.empty())
    return e;
  if (m == Method::kTstc && schema.structureDims.empty())
    return "agent.method: tstc needs a schema with structure dimensions";
  if (metricMethod(m)) {
    const TileConfig& t = c.tiles;
    if (schema.continuousNames.empty() || schema.continuousNames.size() > kMaxContinuous)
      return std::string("agent.method: ") + methodName(m) + " needs 1.." + std::to_string(kMaxContinuous) +
             " continuous dimensions in the schema";
    if (t.numTilings < 1 || t.numTilings > kMaxActiveFeatures)
      return "agent.tiles.tilings: not in 1.." + std::to_string(kMaxActiveFeatures);
    if (t.log2Size < kMinLog2Size || t.log2Size > kMaxLog2Size)
      return "agent.tiles.log2_size: not in " + std::to_string(kMinLog2Size) + ".." +
             std::to_string(kMaxLog2Size);
    for (size_t i = 0; i < schema.continuousNames.size(); ++i) {
      if (!(t.widths[i] > 0.0)) return "agent.tiles." + widthName(i) + ": must be > 0";
      const double tiles = t.periods[i] / t.widths[i];
      if (t.periods[i] < 0.0 || std::abs(tiles - std::round(tiles)) > 1e-9 * tiles)
        return "agent.tiles.periods[" + std::to_string(i) +
               "]: must be 0 or a whole multiple of the width";
    }
  }
  return {};
}

Agent::Agent(const Schema& schema, int numActions, const AgentConfig& config)
    : schema_(schema),
      config_(config),
      numActions_(numActions),
      q_(numActions,
         {config.method == Method::kTiles ? config.q0 / config.tiles.numTilings : config.q0,
          0.0}),
      learner_(config.learner,
               LearnerParams{config.alpha, config.gamma, config.lambda, config.traceCutoff,
                             UpdateRule{config.method == Method::kAcmac, config.advantage,
                                        config.structureStep}}),
      encoder_(config.method, schema, config.tiles),
      epsilon_(config.epsilon) {
  assert(validateAgentConfig(config, schema, numActions).empty());
  encoder_.initTable(q_);
}

int Agent::beginEpisode(const Observation& first, std::mt19937_64& rng) {
  learner_.beginEpisode();
  encoder_.encode(first, q_, current_);
  encoder_.countVisit(current_);
  double q[kMaxActions];
  q_.values(current_, q);
  action_ = epsilonGreedy(q, numActions_, epsilon_, rng);
  return action_;
}

int Agent::step(double reward, const Observation& next, bool terminal, std::mt19937_64& rng,
                int duration) {
  if (terminal) {
    learner_.update(q_, current_, action_, reward, nullptr, 0, duration);
    return 0;
  }
  // Choose a' on Q before this update (Sutton & Barto 1998, fig. 7.14), then learn.
  encoder_.encode(next, q_, next_);
  encoder_.countVisit(next_);
  double q[kMaxActions];
  q_.values(next_, q);
  const int nextAction = epsilonGreedy(q, numActions_, epsilon_, rng);
  learner_.update(q_, current_, action_, reward, q, nextAction, duration);
  std::swap(current_, next_);
  action_ = nextAction;
  return action_;
}

void Agent::endEpisode() {
  ++episodes_;
  epsilon_ = scheduledEpsilon(config_.epsilonSchedule, config_.epsilon, episodes_);
}

int Agent::greedyAction(const Observation& o, std::mt19937_64& rng) const {
  double q[kMaxActions];
  qValues(o, q);
  return rl::greedyAction(q, numActions_, rng);
}

void Agent::qValues(const Observation& o, double* out) const {
  FeatureVec f;
  encoder_.lookup(o, q_, f);
  q_.values(f, out);
}

bool Agent::known(const Observation& o) const { return encoder_.known(o); }

size_t Agent::distinctObservations() const { return encoder_.distinct(); }

uint64_t Agent::visits(const Observation& o) const { return encoder_.visits(o); }

void Agent::resetTaskPart() {
  learner_.beginEpisode();
  encoder_.resetExact(q_);
}

bool Agent::seedStructure(const Observation& structure, const double* values) {
  if (metricMethod(method())) return false;
  double* w = q_.row(encoder_.structureRow(structure, q_));
  for (int a = 0; a < numActions_; ++a) w[a] = values[a];
  return true;
}

bool Agent::setQValues(const Observation& o, const double* values, uint64_t visits) {
  if (hashedTiles(method())) return false;
  const uint32_t f = encoder_.restoreExact(encoder_.keyOf(o), visits, q_);
  FeatureVec features;
  encoder_.lookup(o, q_, features);
  double current[kMaxActions];
  q_.values(features, current);
  double* w = q_.row(f);
  for (int a = 0; a < numActions_; ++a) w[a] += values[a] - current[a];
  return true;
}

void Agent::learnedQValues(size_t i, double* out) const {
  FeatureVec f;
  f.push(featureId(0, static_cast<uint32_t>(i)));
  if (method() == Method::kTstc)
    f.push(featureId(1, static_cast<uint32_t>(encoder_.structureOf(i))));
  q_.values(f, out);
}

}  // namespace rl
