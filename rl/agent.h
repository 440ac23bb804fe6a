// The learning agent the training session drives: an encoder (plain / TSTC / tiles / A-CMAC /
// grid), a linear Q
// over its features, a TD learner (Q(lambda), Q, SARSA(lambda)) and an epsilon-greedy policy
// with a schedule. Book ch. 2 and §5.3; docs/method.md.
#pragma once

#include <cstddef>
#include <cstdint>
#include <random>
#include <string>

#include "rl/encoder.h"
#include "rl/features.h"
#include "rl/learners.h"
#include "rl/linear_q.h"
#include "rl/observation.h"
#include "rl/policy.h"
#include "rl/tile_coding.h"

namespace rl {

/// Range of AgentConfig::traceCutoff: 0 would keep every trace for ever, 1 would drop them all.
inline constexpr double kMinTraceCutoff = 1e-9;
/// Upper end of the range of AgentConfig::traceCutoff.
inline constexpr double kMaxTraceCutoff = 0.999;

/// Everything that defines an agent (defaults of docs/method.md).
struct AgentConfig {
  Method method = Method::kTstc;                ///< tstc | plain | tiles | acmac | grid
  LearnerKind learner = LearnerKind::kQLambda;  ///< q-lambda | q | sarsa-lambda
  double alpha = 0.1;                ///< step size, (0, 1]
  double gamma = 0.98;               ///< discount, [0, 1]
  double lambda = 0.9;               ///< trace decay, [0, 1]
  double epsilon = 0.15;             ///< exploration rate at episode 0, [0, 1]
  double q0 = 0.0;                   ///< initial Q value of unseen observations
  double traceCutoff = 0.01;         ///< eligibility traces below this are dropped
  double advantage = 0.0;            ///< advantage learning's gap factor, [0, 1); 0 = off
  double structureStep = 1.0;        ///< step of theta_S relative to theta_F, (0, 1]
  EpsilonSchedule epsilonSchedule;   ///< how epsilon changes over episodes
  TileConfig tiles;                  ///< tile coding (tiles, acmac); cell sizes (grid)
};

/// Empty if config is usable with schema and numActions, else a message naming the field by
/// its JSON path (e.g. "agent.trace_cutoff: ...").
std::string validateAgentConfig(const AgentConfig& config, const Schema& schema, int numActions);

/// A Q-learning agent over observations of one schema.
class Agent {
 public:
  /// An empty agent; config must pass validateAgentConfig (asserted).
  Agent(const Schema& schema, int numActions, const AgentConfig& config);

  /// Clears traces and returns the first action (epsilon-greedy) in `first`.
  int beginEpisode(const Observation& first, std::mt19937_64& rng);
  /// Learns from (s, a, r, s') and returns the next action (0 and ignored if terminal).
  /// duration k > 1: a's effect took k primitive steps (temporally extended action, book §4.5.3),
  /// reward = sum_i gamma^i r_i over them; the update bootstraps with gamma^k.
  int step(double reward, const Observation& next, bool terminal, std::mt19937_64& rng,
           int duration = 1);
  /// Ends the episode: advances the epsilon schedule.
  void endEpisode();

  /// A greedy action in o, ties broken at random; no learning.
  int greedyAction(const Observation& o, std::mt19937_64& rng) const;
  /// Q(o, .) into out[0..numActions); unseen observations give their initial values.
  void qValues(const Observation& o, double* out) const;
  /// Has this exact observation been seen in learning (tiles: every tile of it).
  bool known(const Observation& o) const;
  /// Number of distinct exact observations seen (tiles: distinct tiles touched).
  size_t distinctObservations() const;
  /// Visit count of o (tiles: fewest visits among its tiles).
  uint64_t visits(const Observation& o) const;
  /// Exploration rate of the current episode.
  double epsilon() const { return epsilon_; }
  /// Finished episodes (drives the epsilon schedule).
  int episodes() const { return episodes_; }
  /// TSTC ad hoc transfer (book 5.3.4): keep theta_S, reset theta_F and forget the exact
  /// observations. plain and the metric methods have no structure part: their whole table is
  /// reset (plain keeps seeded structure values). Call between episodes.
  void resetTaskPart();
  /// Seeds structure knowledge for descriptor `structure` (ssd-projected, n = |ssd|):
  /// tstc sets theta_S[structure] = values; plain makes every later new exact observation with
  /// that descriptor start at q0 + values. Returns false for tiles, acmac, grid (no structure).
  bool seedStructure(const Observation& structure, const double* values);

  /// Sets Q(o, .) = values for exact observation o, inserting it if new, and its visit count,
  /// by adjusting theta_F (tstc keeps theta_S); grid: o's cell. False for tiles and acmac.
  /// For tests, editors, imports.
  bool setQValues(const Observation& o, const double* values, uint64_t visits);

  /// Number of stored exact observations (grid: cells; 0 for tiles, acmac); ids
  /// 0..learnedCount()-1.
  size_t learnedCount() const { return encoder_.exact().size(); }
  /// The exact observation with id i (grid: the cell, gridCell).
  const Observation& learnedObservation(size_t i) const { return encoder_.exact().at(i); }
  /// Q values of exact observation i into out[0..numActions).
  void learnedQValues(size_t i, double* out) const;
  /// Visit count of exact observation i.
  uint64_t learnedVisits(size_t i) const { return encoder_.visitsAt(i); }

  /// The observation schema.
  const Schema& schema() const { return schema_; }
  /// The configuration.
  const AgentConfig& config() const { return config_; }
  /// Number of actions.
  int numActions() const { return numActions_; }
  /// The representation.
  Method method() const { return encoder_.method(); }
  /// The weights (read-only; views, export).
  const LinearQ& table() const { return q_; }
  /// The encoder (read-only; observation indices, visit counts).
  const Encoder& encoder() const { return encoder_; }

 private:
  friend struct AgentFileAccess;  // rl/table_io.cpp restores tables

  Schema schema_;
  AgentConfig config_;
  int numActions_;
  LinearQ q_;
  Learner learner_;
  Encoder encoder_;
  FeatureVec current_;  // features of s
  FeatureVec next_;     // scratch for s'
  int action_ = 0;      // a
  int episodes_ = 0;
  double epsilon_ = 0.0;
};

/// The name of a method (methodNames()).
inline const char* methodName(Method m) { return nameOf(methodNames(), m); }
/// The name of a learner (learnerNames()).
inline const char* learnerName(LearnerKind k) { return nameOf(learnerNames(), k); }

}  // namespace rl
