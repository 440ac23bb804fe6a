// Action selection over Q-values: greedy with uniformly random tie-breaking and epsilon-greedy
// (Sutton & Barto 1998 sec. 2.2), and epsilon schedules over episodes. All randomness comes
// from the generator passed in, through the project's own mapping (base/random.h).
#pragma once

#include <cstdint>
#include <random>
#include <string>

#include "base/random.h"
#include "rl/names.h"

namespace rl {

// The project's draws (base/random.h), for rl/ code that names them unqualified.
using base::uniform01;
using base::uniformIndex;

/// The shape of an epsilon schedule.
enum class EpsilonKind { kConstant, kLinear, kExponential };
/// The schedule names (constant, linear, exponential).
const std::vector<Named<EpsilonKind>>& epsilonKindNames();

/// How epsilon changes over episodes (our choices; docs/learning.md).
struct EpsilonSchedule {
  EpsilonKind kind = EpsilonKind::kConstant;  ///< constant | linear | exponential
  double floor = 0.01;            ///< linear / exponential never go below this
  int episodes = 20000;           ///< linear: episodes to decay from epsilon to floor
  double rate = 0.9997;           ///< exponential: factor per episode
};

/// Epsilon after `episode` finished episodes, starting from `start`.
double scheduledEpsilon(const EpsilonSchedule& schedule, double start, int episode);
/// Empty if the schedule is valid, else a message naming the offending field by its JSON path
/// below agent (e.g. "epsilon_schedule.floor").
std::string validateSchedule(const EpsilonSchedule& schedule);

/// True iff q[a] is a maximum of q[0..n).
bool isGreedy(const double* q, int n, int a);
/// An action of maximal value; ties broken uniformly at random (no draw without a tie).
int greedyAction(const double* q, int n, std::mt19937_64& rng);
/// With probability epsilon a uniformly random action, else greedyAction.
int epsilonGreedy(const double* q, int n, double epsilon, std::mt19937_64& rng);

}  // namespace rl
