// TD learners over sparse binary features (Sutton & Barto 1998): Watkins's Q(lambda) with
// replacing traces (sec. 7.6, 7.8, 8.4), one-step Q-learning (sec. 6.5), SARSA(lambda)
// (sec. 7.5) and TD(0) state values (sec. 6.1). Step size per feature is alpha divided by the
// number of active features of the updated state (the tile-coding convention), so one update
// moves Q(s, a) by alpha * delta whatever the number of features. The averager CMAC (A-CMAC;
// Timmer & Riedmiller 2007) instead moves each active tile of s towards the target,
// w_i += alpha (target - w_i), and Q is the mean of the tiles (FeatureVec::scale = 1 / count);
// see LearnerParams::averager.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "rl/features.h"
#include "rl/linear_q.h"
#include "rl/names.h"

namespace rl {

/// Which TD control algorithm a Learner runs.
enum class LearnerKind { kQLambda, kQ, kSarsaLambda };
/// The learner names (q-lambda, q, sarsa-lambda).
const std::vector<Named<LearnerKind>>& learnerNames();

/// How an update shapes its TD error and shares it among the active features.
struct UpdateRule {
  /// A-CMAC: each active tile of s moves towards the target by alpha (Q is their mean), and
  /// traced earlier features by alpha * e * delta; false: the shared step alpha / count.
  bool averager = false;
  /// Advantage learning (Baird 1999; Bellemare et al. 2016), [0, 1): the TD error of (s, a) is
  /// lowered by advantage * (max_b Q(s, b) - Q(s, a)), widening the action gap; 0 = Bellman.
  double advantage = 0.0;
  /// Step of the structure block's features (block 1, TSTC's theta_S) relative to the others,
  /// (0, 1]: 1 = the same alpha / (active features). Not used by the averager.
  double structureStep = 1.0;
};

/// Learning parameters (defaults of docs/method.md).
struct LearnerParams {
  double alpha = 0.1;         ///< step size, (0, 1]
  double gamma = 0.98;        ///< discount, [0, 1]
  double lambda = 0.9;        ///< trace decay, [0, 1]
  double traceCutoff = 0.01;  ///< traces below this are dropped
  UpdateRule rule{};          ///< how the TD error is shaped and shared (defaults: plain)
};

/// Sparse replacing eligibility traces over (feature, action). Replacing clears the other
/// actions' traces of an active feature, so each feature holds at most one entry.
class TraceList {
 public:
  /// One nonzero trace e(feature, action).
  struct Entry {
    uint32_t feature = 0;
    int action = 0;
    double e = 0.0;
  };
  /// Drops every trace (keeps capacity).
  void clear();
  /// Replacing traces for taking a in s: e(f, a) = 1 and e(f, b) = 0 (b != a) for f in s.
  void replace(const FeatureVec& s, int a);
  /// e <- factor * e; entries that fall below cutoff are dropped.
  void decay(double factor, double cutoff);
  /// The nonzero traces, in no particular order.
  const std::vector<Entry>& entries() const { return entries_; }
  /// e(f, a), 0 if absent.
  double trace(uint32_t f, int a) const;

 private:
  int32_t& slot(uint32_t f);
  void remove(size_t i);

  std::vector<Entry> entries_;
  std::array<std::vector<int32_t>, 2> slot_;  // per block: row -> index in entries_, -1 = none
};

/// A TD control learner: owns the traces, updates a LinearQ it is handed.
class Learner {
 public:
  /// A learner of the given kind (kQ ignores lambda).
  explicit Learner(LearnerKind kind = LearnerKind::kQLambda, const LearnerParams& params = {});
  /// Starts an episode: clears the traces.
  void beginEpisode() { traces_.clear(); }
  /// Learns from taking a in s (features) and receiving r. nextQ: Q(s', .) before this update,
  /// nullptr if s' is terminal; nextAction: the action chosen in s' (SARSA's target; for
  /// Q(lambda) a non-greedy nextAction cuts the traces). duration k >= 1: an SMDP step of k
  /// primitive steps (temporally extended actions, book §4.5.3) with r the discounted reward sum;
  /// it bootstraps with gamma^k and decays traces by gamma^k lambda. Returns the TD error.
  double update(LinearQ& q, const FeatureVec& s, int a, double r, const double* nextQ,
                int nextAction, int duration = 1);
  /// The current eligibility traces.
  const TraceList& traces() const { return traces_; }
  /// The learner's kind.
  LearnerKind kind() const { return kind_; }
  /// The learner's parameters.
  const LearnerParams& params() const { return params_; }

 private:
  LearnerKind kind_;
  LearnerParams params_;
  TraceList traces_;
};

/// Advantage learning's correction of the TD error of (s, a): advantage * (max_b Q(s, b) -
/// Q(s, a)), >= 0; 0 without reading Q when advantage is 0.
double advantageCorrection(const LinearQ& q, const FeatureVec& s, int a, double advantage);

/// One-step Q-learning: Q(s,a) += alpha (r + gamma max_b Q(s',b) - Q(s,a)); nextQ nullptr if
/// terminal. rule: the averager moves each active weight by alpha (target - w) instead;
/// advantage lowers the TD error by its correction; block-1 features take structureStep times
/// the step. Returns delta (with the correction).
double qLearningUpdate(LinearQ& q, const FeatureVec& s, int a, double r, const double* nextQ,
                       double alpha, double gamma, const UpdateRule& rule = {});

/// TD(0) state values in column 0 of v: V(s) += alpha (r + gamma V(s') - V(s)); next nullptr if
/// terminal. Returns delta.
double tdZeroUpdate(LinearQ& v, const FeatureVec& s, double r, const FeatureVec* next, double alpha,
                    double gamma);

}  // namespace rl
