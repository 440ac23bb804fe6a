#include "app/lab/decision.h"

#include <cmath>

namespace lab {

namespace {

// Goal states, and collisions when they end the episode, are terminal states of the MDP.
bool isTerminal(const engine::EpisodeStep& st, const engine::EpisodeConfig& c) {
  return st.goal || (st.collision && c.collisionTerminal);
}

}  // namespace

void observe(const Perception& perception, const rl::SitsaTransform* theta, EpisodeState& state,
             std::mt19937_64& rng) {
  perception.senseObserve(state.world, rng, state.percept, state.rlPercept, state.obs, theta);
}

void stepDecision(const Perception& perception, const rl::SitsaTransform* theta, Decision& d,
                  EpisodeState& state, std::mt19937_64& rng) {
  const TrainConfig& config = perception.config();
  d.last = state.episode.step(d.action, rng);
  d.reward += d.discount * d.last.reward;
  const engine::Pose& from = d.last.move.before;
  const engine::Pose& to = d.last.move.after;
  d.travelled += std::hypot(to.x - from.x, to.y - from.y);
  d.discount *= config.agent.gamma;
  ++d.duration;
  d.terminal = isTerminal(d.last, config.episode);
  if (!d.terminal) observe(perception, theta, state, rng);
}

bool continues(const Perception& perception, const rl::SitsaTransform* theta, Decision& d,
               const rl::Observation& obs) {
  if (d.last.done) return false;
  const TrainConfig& config = perception.config();
  if (theta && config.sitsa.structureActs && d.byStructure < config.sitsa.maxStructureSteps) {
    const int a = theta->structureAction(obs);
    if (a >= 0) {
      d.action = a;
      ++d.byStructure;
      return true;
    }
  }
  const int repeats = config.extended.enabled ? config.extended.maxRepeat : 1;
  return d.byStructure == 0 && d.duration < repeats && obs == d.before;
}

Decision decide(const Perception& perception, const rl::SitsaTransform* theta, int action,
                EpisodeState& state, std::mt19937_64& rng) {
  Decision d(action, state.obs);
  do {
    stepDecision(perception, theta, d, state, rng);
  } while (continues(perception, theta, d, state.obs));
  return d;
}

}  // namespace lab
