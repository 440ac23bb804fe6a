// SITSA, structure-induced task space aspectualization (book §5.6; docs/method.md): structures
// where a previous task's APSST policy is certain are non-decision structures O_NDesc; there the
// task part of an observation is dropped, Theta(omega) = (bottom, ..., bottom, ssd(omega)), so a
// new task is learned on Theta(O) with fewer distinct states.
#pragma once

#include <cstddef>
#include <vector>

#include "rl/apsst.h"
#include "rl/obs_index.h"
#include "rl/observation.h"

namespace rl {

/// SITSA thresholds (defaults of docs/method.md).
struct SitsaConfig {
  double certThreshold = 0.9;  ///< theta_cert: omega_bar is non-decision iff cert >= this
  int minSamples = 5;          ///< n_min: fewer samples give cert 0
  int minVisits = 1;           ///< n_visit: only omega visited this often are samples (our choice)
  /// In non-decision states act by the earlier pi_S instead of learning there (our option):
  /// the learner then decides only in decision states, one SMDP step from one to the next.
  bool structureActs = true;
  int maxStructureSteps = 100;  ///< ... for at most this many steps in a row

  bool operator==(const SitsaConfig&) const = default;
};

/// The APSST statistics SITSA's certainty is measured on: omega visited at least minVisits times.
ApsstResult sitsaStatistics(const Agent& agent, const SitsaConfig& config);

/// cert(omega_bar): conf(omega_bar) if it has at least minSamples samples, else 0.
double certainty(const StructureStats& s, const SitsaConfig& config);

/// The observation transform Theta of one previous task.
class SitsaTransform {
 public:
  /// O_NDesc from `previous` (APSST of the earlier task) for observations of `schema`.
  SitsaTransform(const Schema& schema, const ApsstResult& previous, const SitsaConfig& config = {});
  /// Theta(o): for ssd(o) in O_NDesc every dimension outside ssd becomes kBottom; else o.
  Observation apply(const Observation& o) const;
  /// True iff o is a decision state: ssd(o) is not in O_NDesc (Theta keeps its task part).
  bool isDecisionState(const Observation& o) const;
  /// pi_S of the earlier task in o's structure if that is non-decision, else -1.
  int structureAction(const Observation& o) const;
  /// The non-decision structures O_NDesc (n = |ssd|).
  const ObsIndex& nonDecision() const { return nonDecision_; }

 private:
  std::vector<int> ssd_;
  std::vector<int> dropped_;  // dimensions outside ssd
  ObsIndex nonDecision_;
  std::vector<int> actions_;  // pi_S by id in nonDecision_
};

}  // namespace rl
