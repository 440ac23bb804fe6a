// One decision of an episode, shared by training, evaluation and step-wise driving: its action,
// repeated while extended actions are on and the observation stays the same (book §4.5.3), and
// with the SITSA option followed by the earlier structure policy through non-decision states.
#pragma once

#include <random>

#include "app/lab/perception.h"
#include "engine/sim/episode.h"
#include "engine/sim/world.h"
#include "rl/observation.h"

namespace lab {

/// A world with its episode rules and the buffers of sensing and observing in it.
struct EpisodeState {
  /// A world of `map` moving by config.motion, episodes by config.episode.
  EpisodeState(const engine::Map& map, const TrainConfig& config)
      : world(map, config.motion), episode(world, config.episode) {}
  EpisodeState(const EpisodeState&) = delete;
  EpisodeState& operator=(const EpisodeState&) = delete;
  engine::World world;
  engine::Episode episode;  ///< runs in `world`
  engine::Percept percept;
  rl::Percept rlPercept;
  rl::Observation obs;  ///< the current observation
};

/// One decision as it went: the rewards are summed with discounting for the SMDP update.
struct Decision {
  int action = 0;
  rl::Observation before;    ///< the observation the decision was taken in
  engine::EpisodeStep last;  ///< the decision's last primitive step
  double reward = 0.0;       ///< discounted sum of the steps' rewards
  double discount = 1.0;     ///< gamma^duration
  double travelled = 0.0;    ///< path length of the robot centre, metres
  int duration = 0;          ///< primitive actions taken
  int byStructure = 0;       ///< steps the structure policy took
  bool terminal = false;     ///< the last step reached a terminal state of the MDP

  Decision() = default;
  /// A decision to take `a` in observation `o`.
  Decision(int a, const rl::Observation& o) : action(a), before(o) {}
};

/// Senses and observes at the robot pose of `state` into state.obs (through `theta` when set).
void observe(const Perception& perception, const rl::SitsaTransform* theta, EpisodeState& state,
             std::mt19937_64& rng);
/// Takes one primitive step of `d` and observes after it unless it was terminal.
void stepDecision(const Perception& perception, const rl::SitsaTransform* theta, Decision& d,
                  EpisodeState& state, std::mt19937_64& rng);
/// True iff `d` goes on after its last step (then d.action is the action to continue with).
bool continues(const Perception& perception, const rl::SitsaTransform* theta, Decision& d,
               const rl::Observation& obs);
/// One whole decision taking `action` from the current observation of `state`.
Decision decide(const Perception& perception, const rl::SitsaTransform* theta, int action,
                EpisodeState& state, std::mt19937_64& rng);

}  // namespace lab
