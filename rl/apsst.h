// APSST, a posteriori structure space transfer (book §5.4; docs/method.md): the structure-space
// policy pi_S distilled from a learned Q, its decision confidence, and its uses: acting on
// ssd(omega) in an unseen map, seeding a new agent, and the hierarchical Q = mu Q_T + (1 - mu) Q_S
// (5.5.2).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "rl/agent.h"
#include "rl/features.h"
#include "rl/obs_index.h"
#include "rl/observation.h"

namespace rl {

/// APSST uses (our choices, docs/learning.md).
struct ApsstConfig {
  /// initFromStructure: seeded values are seedScale * Q_S (Q_S lies in [-1, 1]).
  double seedScale = 10.0;
  /// StructurePolicy for structures never seen: "random" (uniform action) or "nearest" (the
  /// known structure with the fewest differing dimensions, ties to the most visited).
  std::string fallback = "random";
  /// HierarchicalQ: weight mu of the task part.
  double mu = 0.5;
};

/// APSST statistics of one structure descriptor omega_bar.
struct StructureStats {
  Observation structure;                 ///< omega_bar = ssd(omega), n = |ssd|
  std::array<double, kMaxActions> qs{};  ///< Q_S(omega_bar, .) in [-1, 1]
  int action = 0;                        ///< pi_S(omega_bar) = argmax Q_S (lowest action on ties)
  double conf = 0.0;                     ///< share of samples whose greedy set contains pi_S
  uint64_t samples = 0;                  ///< visited omega with ssd(omega) = omega_bar, Q not all 0
  uint64_t visits = 0;                   ///< total visits of those omega
};

/// APSST of one learned agent.
struct ApsstResult {
  std::vector<int> structureDims;          ///< ssd of the source schema
  int numActions = 0;                      ///< actions of the source agent
  std::vector<StructureStats> structures;  ///< by id in `index`
  ObsIndex index;                          ///< omega_bar -> id
  double conf = 0.0;                       ///< Conf: visit-weighted mean of conf(omega_bar)
  size_t skipped = 0;                      ///< omega left out because Q(omega, .) was all 0
  size_t rare = 0;                         ///< omega left out for fewer than minVisits visits

  /// Statistics of descriptor omega_bar (n = |ssd|), nullptr if unseen.
  const StructureStats* find(const Observation& structure) const;
  /// Statistics of ssd(o) for a full observation o, nullptr if unseen.
  const StructureStats* lookup(const Observation& o) const;
};

/// APSST over the agent's learned exact observations (plain, tstc; tiles have none):
/// Q_S(w, a) = mean over omega with ssd(omega) = w of Q(omega, a) / max_b |Q(omega, b)|;
/// omega whose Q is all zero (never updated) carry no preference and are skipped, and so are
/// omega visited fewer than minVisits times (their Q still says little about their context).
ApsstResult computeApsst(const Agent& agent, uint64_t minVisits = 1);

/// Seeds `agent` from APSST (tstc: theta_S = seedScale * Q_S; plain: every new omega starts at
/// q0 + seedScale * Q_S(ssd(omega))). False (agent unchanged) for tiles or a different ssd.
bool initFromStructure(Agent& agent, const ApsstResult& result, const ApsstConfig& config = {});

/// pi_S as a policy on full observations: acts on ssd(omega) only, so it runs in any map.
class StructurePolicy {
 public:
  /// A policy over `result` (copied).
  explicit StructurePolicy(ApsstResult result, const ApsstConfig& config = {});
  /// argmax Q_S(ssd(o), .) with random ties; unseen structures: the configured fallback.
  int act(const Observation& o, std::mt19937_64& rng) const;
  /// True iff ssd(o) has APSST statistics.
  bool knows(const Observation& o) const { return result_.lookup(o) != nullptr; }
  /// The statistics it acts on.
  const ApsstResult& result() const { return result_; }

 private:
  const StructureStats* nearest(const Observation& structure) const;

  ApsstResult result_;
  ApsstConfig config_;
};

/// Q = mu * Q_T + (1 - mu) * Q_S (book 5.5.2). Q_T is the task agent's Q normalised per
/// observation like APSST (Q / max_b |Q|, 0 if all zero), so both parts lie in [-1, 1];
/// Q_S is 0 for unseen structures. Holds references: agent and result must outlive it.
class HierarchicalQ {
 public:
  /// The combination of `task` and `structure` with weight mu of the task part.
  HierarchicalQ(const Agent& task, const ApsstResult& structure, double mu);
  /// Combined values into out[0..numActions).
  void qValues(const Observation& o, double* out) const;
  /// A maximising action, ties at random.
  int greedyAction(const Observation& o, std::mt19937_64& rng) const;

 private:
  const Agent* task_;
  const ApsstResult* structure_;
  double mu_;
};

/// Divides q[0..n) by max |q| in place; returns false (q unchanged) if q is all zero.
bool normalizeByMaxAbs(double* q, int n);

}  // namespace rl
