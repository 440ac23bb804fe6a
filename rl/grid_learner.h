// Tabular Q-learning and Watkins's Q(lambda) on a GridMdp (Sutton & Barto 1998, sec. 6.5 and
// 7.6), stepping one update or one episode at a time. A cell is one feature of a LinearQ, so the
// update and the replacing traces are rl::Learner's; actions are epsilon-greedy.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include "rl/features.h"
#include "rl/grid_mdp.h"
#include "rl/learners.h"
#include "rl/linear_q.h"

namespace rl {

/// Learning parameters of a grid learner (our defaults, docs/grid-world.md: a large step and
/// much exploration, so that a thousand episodes find the optimal policy in nearly every cell of
/// a 6 x 6 grid); the discount is the MDP's.
struct GridLearnerParams {
  double alpha = 0.5;         ///< step size, (0, 1]
  double lambda = 0.9;        ///< trace decay of Q(lambda), [0, 1]
  double epsilon = 0.3;       ///< exploration rate of epsilon-greedy, [0, 1]
  double traceCutoff = 0.01;  ///< traces below this are dropped
  int maxSteps = 200;         ///< an episode ends after this many moves (>= 1)
  double initialQ = 0.0;      ///< Q(s, a) before learning
};

/// What one step of a grid learner did.
struct GridStep {
  int cell = 0;              ///< where the move started
  int action = 0;            ///< the move taken
  int next = 0;              ///< where it ended
  double reward = 0.0;       ///< reward received
  double delta = 0.0;        ///< TD error of the update
  bool exploratory = false;  ///< the action was not greedy
  bool goal = false;         ///< the move entered a goal: the episode ended
  bool timeout = false;      ///< the episode ended at the step cap
};

/// A tabular TD control learner walking a GridMdp (kQ or kQLambda; not SARSA).
class GridLearner {
 public:
  /// A learner on mdp (which must outlive it); kind is LearnerKind::kQ or kQLambda.
  GridLearner(const GridMdp& mdp, LearnerKind kind, const GridLearnerParams& params = {});

  /// One move and its update; starts an episode first (uniformly random start among the
  /// non-goal cells that reach a goal) if none is under way. All draws come from rng.
  GridStep step(std::mt19937_64& rng);
  /// Steps until the current (or a new) episode ends; returns its number of moves.
  int runEpisode(std::mt19937_64& rng);

  /// Q(cell, .) into out[0..kGridActions).
  void qValues(int cell, double* out) const;
  /// All Q-values, q[cell * kGridActions + a].
  const std::vector<double>& table() const { return q_.block(0); }
  /// The eligibility trace e(cell, a) (0 for one-step Q-learning).
  double trace(int cell, int action) const;
  /// The nonzero traces after the last update, already decayed by gamma lambda (feature row =
  /// cell); cleared when an episode ends or an exploratory move cuts them.
  const TraceList& traces() const { return learner_.traces(); }
  /// The traces the last update applied: Q(cell, a) moved by alpha * delta * e for each entry
  /// (one-step Q-learning: the updated pair alone, e = 1).
  const std::vector<TraceList::Entry>& lastUpdateTraces() const { return used_; }

  /// True while an episode is under way.
  bool inEpisode() const { return cell_ >= 0; }
  /// The agent's cell, -1 between episodes.
  int cell() const { return cell_; }
  /// Episodes finished so far.
  int episodes() const { return episodes_; }
  /// Moves of the current episode so far.
  int stepsInEpisode() const { return steps_; }
  /// Moves made in all episodes.
  long long totalSteps() const { return totalSteps_; }
  /// The learner's kind.
  LearnerKind kind() const { return learner_.kind(); }
  /// The parameters.
  const GridLearnerParams& params() const { return params_; }

 private:
  void beginEpisode(std::mt19937_64& rng);
  int choose(int cell, std::mt19937_64& rng, bool& exploratory) const;
  void recordUsedTraces(int cell, int action);

  const GridMdp* mdp_;
  GridLearnerParams params_;
  LinearQ q_;
  Learner learner_;
  std::vector<int> starts_;
  std::vector<TraceList::Entry> used_;
  int cell_ = -1;
  int action_ = 0;            // the move chosen for cell_ (Q(lambda) picks it one step ahead)
  bool exploratory_ = false;  // whether action_ was an exploratory choice
  int steps_ = 0;
  int episodes_ = 0;
  long long totalSteps_ = 0;
};

}  // namespace rl
