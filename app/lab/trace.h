// Traces of greedy evaluation episodes (`rlpr-lab eval --trace FILE`): one CSV row per decision
// with the pose, the action, its Q values split into the task and structure part (TSTC, book
// §5.3), ties, visits and the structure, and a summary of where the policy spends its decisions
// (turns, unseen observations, ties, open space, places visited again). docs/learning.md uses
// it to explain why greedy paths wander.
#pragma once

#include <cstdint>
#include <ostream>
#include <unordered_set>
#include <vector>

#include "app/lab/session.h"

namespace lab {

/// Observations visited fewer times than this in learning count as rare.
inline constexpr uint64_t kRareVisits = 10;
/// Cell side (metres) and heading bin (degrees) of the revisit count.
inline constexpr double kRevisitCell = 0.5;
/// Heading bin of the revisit count, degrees.
inline constexpr double kRevisitHeadingDeg = 30.0;

/// Decision counts of a set of episodes; every field counts decisions.
struct TraceCounts {
  long decisions = 0;      ///< all decisions
  long turns = 0;          ///< the action turned (left or right)
  long unseen = 0;         ///< the observation was never visited in learning (theta_F = Q0)
  long rare = 0;           ///< visited 1..kRareVisits-1 times
  long ties = 0;           ///< more than one action had the maximal Q (the draw decided)
  long open = 0;           ///< no wall within d_near: the RLPR adjacency bits R9-R13 are all 0
  long openTurns = 0;      ///< open and turning
  long taskOverrides = 0;  ///< the action differs from the structure part's best (TSTC)
  long revisits = 0;       ///< decided in a cell and heading bin already decided in this episode

  /// Adds another set's counts.
  void add(const TraceCounts& o);
};

/// part / whole, 0 if whole is 0.
inline double share(long part, long whole) {
  return whole > 0 ? static_cast<double>(part) / static_cast<double>(whole) : 0.0;
}

/// What a trace found over all evaluated episodes.
struct TraceSummary {
  int episodes = 0;         ///< evaluated episodes
  int successes = 0;        ///< of them reached the goal
  TraceCounts all;          ///< every episode
  TraceCounts successful;   ///< the episodes that reached the goal
  /// Path travelled / shortest path of each successful episode (EvalRecord::meanPathRatio is
  /// their mean), in evaluation order.
  std::vector<double> pathRatios;
};

/// The q-quantile (0..1, linear between order statistics) of values; 0 if empty.
double quantile(std::vector<double> values, double q);

/// Collects an evaluation's decisions (and writes them as CSV when given a stream).
class Tracer {
 public:
  /// Traces evaluations of `session`'s agent; csv (may be null) receives the header now and
  /// one row per decision. Both must outlive the tracer.
  Tracer(const Session& session, std::ostream* csv);
  /// The callback for Session::evaluate.
  EvalStepFn callback();
  /// The summary of every decision seen so far.
  const TraceSummary& summary() const { return summary_; }

 private:
  void onStep(const EvalStep& s);

  const Session& session_;
  std::ostream* csv_;
  std::vector<int> nearDims_;          // the schema's adjacency dims R9..R13 (empty: none)
  TraceSummary summary_;
  TraceCounts episode_;                // the running episode's counts
  double shortest_ = 0.0;              // shortest path from the running episode's start, m
  double travelled_ = 0.0;             // path travelled so far in it, m
  std::unordered_set<uint64_t> cells_;  // cells and headings decided in this episode
};

}  // namespace lab
