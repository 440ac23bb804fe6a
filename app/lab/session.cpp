#include "app/lab/session.h"

#include <chrono>
#include <cmath>

#include <unordered_map>
#include <unordered_set>

#include "base/rng_state.h"
#include "engine/map/free_space.h"
#include "engine/sim/episode.h"
#include "engine/sim/sensors.h"
#include "engine/sim/world.h"
#include "rl/obs_index.h"

namespace lab {

void toRlPercept(const engine::Percept& in, const engine::Pose& pose, rl::Percept& out) {
  out.segments.resize(in.segments.size());
  for (size_t i = 0; i < in.segments.size(); ++i) {
    out.segments[i].a = in.segments[i].a;
    out.segments[i].b = in.segments[i].b;
  }
  out.colors.assign(in.colors.begin(), in.colors.end());
  out.landmarks.resize(in.landmarks.size());
  for (size_t i = 0; i < in.landmarks.size(); ++i) {
    const engine::LandmarkSighting& s = in.landmarks[i];
    out.landmarks[i] = rl::Landmark{s.id, s.color, s.bearing, s.distance};
  }
  out.x = pose.x;
  out.y = pose.y;
  out.theta = pose.theta;
}

// One decision: its action, repeated while extended actions are on and the observation stays
// the same (book §4.5.3), and with the SITSA option followed by the earlier structure policy
// through non-decision states. The rewards are summed with discounting for the SMDP update.
struct Decision {
  int action = 0;
  rl::Observation before;  // the observation the decision was taken in
  engine::EpisodeStep last;
  double reward = 0.0;
  double discount = 1.0;   // gamma^duration
  double travelled = 0.0;  // path length of the robot centre, metres
  int duration = 0;
  int byStructure = 0;     // steps the structure policy took
  bool terminal = false;

  Decision() = default;
  Decision(int a, const rl::Observation& o) : action(a), before(o) {}
};

// The simulation state of a session: the world, the episode rules and reusable buffers.
struct Session::Impl {
  Impl(const engine::Map& map, const TrainConfig& c, engine::StartSampler s)
      : world(map, c.motion), sampler(std::move(s)), episode(world, c.episode), rng(c.seed) {}
  engine::World world;
  engine::StartSampler sampler;
  engine::Episode episode;
  std::mt19937_64 rng;
  engine::Percept percept;
  rl::Percept rlPercept;
  rl::Observation obs;
  std::chrono::steady_clock::time_point started = std::chrono::steady_clock::now();
  // Step-wise episode state.
  bool learn = false;
  Decision decision;  // the decision being carried out
};

Session::Session(const engine::Map& map, const TrainConfig& config)
    : map_(map), config_(config) {}

Session::~Session() = default;

std::unique_ptr<Session> Session::create(const engine::Map& map, const TrainConfig& config,
                                         std::string& error) {
  std::unique_ptr<Session> s(new Session(map, config));
  if (!resolveConfig(s->config_, error)) return nullptr;
  s->observer_ = rl::makeObserver(s->config_.repr, s->config_.observer, error);
  if (!s->observer_) return nullptr;
  std::string agentError = rl::validateAgentConfig(s->config_.agent, s->observer_->schema(),
                                                   engine::kNumActions);
  if (!agentError.empty()) {
    error = agentError;
    return nullptr;
  }
  if (static_cast<int>(map.palette.size()) > s->config_.observer.colors) {
    error = "map " + map.name + " has " + std::to_string(map.palette.size()) +
            " colours but observer.colors is " + std::to_string(s->config_.observer.colors);
    return nullptr;
  }
  // Sense only what the observer reads. Walls no farther than it looks (occluders of a point are
  // always nearer than it, so clipping the perception there changes nothing it sees); no colour
  // views or point landmarks unless it reads them (the views then draw none either).
  const rl::PerceptNeeds needs = s->observer_->needs();
  s->sensing_ = s->config_.sensors;
  s->sensing_.segmentRange = std::min(s->sensing_.segmentRange, needs.segmentRange);
  if (!needs.colors) s->sensing_.numColorRays = 0;
  s->sensing_.pointLandmarks = needs.landmarks;
  auto sampler = engine::StartSampler::create(map, error);
  if (!sampler) return nullptr;
  // The test set comes from the unrestricted sampler (so it depends on eval.* only); training
  // then never starts within eval.holdout_radius of a test start's position.
  s->testStarts_ = engine::makeTestStarts(*sampler, s->config_.eval.starts, s->config_.eval.seed);
  if (s->config_.eval.holdoutRadius > 0.0)
    sampler->exclude(s->testStarts_, s->config_.eval.holdoutRadius);
  s->paths_ = std::make_unique<const engine::ShortestPaths>(map, map.robot.radius);
  s->impl_ = std::make_unique<Impl>(map, s->config_, std::move(*sampler));
  s->agent_ = std::make_unique<rl::Agent>(s->observer_->schema(), engine::kNumActions,
                                          s->config_.agent);
  return s;
}

void Session::setAgent(std::unique_ptr<rl::Agent> agent) { agent_ = std::move(agent); }

void Session::setObservationTransform(std::shared_ptr<const rl::SitsaTransform> transform) {
  transform_ = std::move(transform);
}

engine::Pose Session::pose() const { return impl_->world.pose(); }

bool Session::trainingMayStartAt(const engine::Pose& pose) const {
  return !impl_->sampler.excluded(pose);
}

double Session::heldOutShare() const { return impl_->sampler.excludedShare(); }

void Session::observeAt(const engine::Pose& pose, engine::Percept& percept,
                        rl::Observation& obs) const {
  std::mt19937_64 rng(config_.seed ^ 0x0b5e7e);
  engine::senseAt(impl_->world, pose, sensing_, rng, percept);
  rl::Percept p;
  toRlPercept(percept, pose, p);
  observer_->observe(p, obs);
}

namespace {

// Goal states, and collisions when they end the episode, are terminal states of the MDP.
bool isTerminal(const engine::EpisodeStep& st, const engine::EpisodeConfig& c) {
  return st.goal || (st.collision && c.collisionTerminal);
}

// Senses at the world's pose and observes into obs (through Theta when one is set).
void senseObserve(const engine::World& world, const engine::SensorConfig& sensing,
                  const rl::Observer& observer, std::mt19937_64& rng, engine::Percept& percept,
                  rl::Percept& rp, rl::Observation& obs, const rl::SitsaTransform* theta) {
  engine::sense(world, sensing, rng, percept);
  toRlPercept(percept, world.pose(), rp);
  observer.observe(rp, obs);
  if (theta) obs = theta->apply(obs);
}

}  // namespace

void Session::stepDecision(Decision& d, std::mt19937_64& rng, engine::World& world,
                           engine::Episode& episode, engine::Percept& percept, rl::Percept& rp,
                           rl::Observation& obs) const {
  d.last = episode.step(d.action, rng);
  d.reward += d.discount * d.last.reward;
  const engine::Pose& from = d.last.move.before;
  const engine::Pose& to = d.last.move.after;
  d.travelled += std::hypot(to.x - from.x, to.y - from.y);
  d.discount *= config_.agent.gamma;
  ++d.duration;
  d.terminal = isTerminal(d.last, config_.episode);
  if (!d.terminal)
    senseObserve(world, sensing_, *observer_, rng, percept, rp, obs, transform_.get());
}

bool Session::continues(Decision& d, const rl::Observation& obs) const {
  if (d.last.done) return false;
  if (transform_ && config_.sitsa.structureActs &&
      d.byStructure < config_.sitsa.maxStructureSteps) {
    const int a = transform_->structureAction(obs);
    if (a >= 0) {
      d.action = a;
      ++d.byStructure;
      return true;
    }
  }
  const int repeats = config_.extended.enabled ? config_.extended.maxRepeat : 1;
  return d.byStructure == 0 && d.duration < repeats && obs == d.before;
}

Decision Session::decide(int action, std::mt19937_64& rng, engine::World& world,
                         engine::Episode& episode, engine::Percept& percept, rl::Percept& rp,
                         rl::Observation& obs) const {
  Decision d(action, obs);
  do {
    stepDecision(d, rng, world, episode, percept, rp, obs);
  } while (continues(d, obs));
  return d;
}

EpisodeRecord Session::trainEpisode() {
  Impl& m = *impl_;
  EpisodeRecord r;
  r.episode = ++episodesDone_;
  r.epsilon = agent_->epsilon();
  m.episode.begin(m.sampler.sample(m.rng));
  senseObserve(m.world, sensing_, *observer_, m.rng, m.percept, m.rlPercept, m.obs,
               transform_.get());
  int action = agent_->beginEpisode(m.obs, m.rng);
  for (;;) {
    Decision d = decide(action, m.rng, m.world, m.episode, m.percept, m.rlPercept, m.obs);
    // A timeout is not a terminal state of the MDP: it bootstraps from the last observation.
    action = agent_->step(d.reward, m.obs, d.terminal, m.rng, d.duration);
    if (d.last.done) {
      r.success = d.last.goal;
      r.collision = d.last.collision;
      break;
    }
  }
  r.steps = m.episode.steps();
  r.ret = m.episode.totalReward();
  agent_->endEpisode();
  r.statesSeen = agent_->distinctObservations();
  r.wallSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - m.started).count();
  return r;
}

std::string Session::trainingRngState() const { return base::saveState(impl_->rng); }

bool Session::restoreTraining(const std::string& rngState, int episodesDone) {
  if (episodesDone < 0 || !base::restoreState(impl_->rng, rngState)) return false;
  episodesDone_ = episodesDone;
  return true;
}

double Session::shortestPathToGoal(const engine::Pose& start) const {
  return paths_->toGoal(engine::Vec2(start.x, start.y));
}

EvalRecord Session::evaluate(const std::vector<engine::Pose>& starts, const PolicyFn& policy,
                             const EvalStepFn& onStep) const {
  // A separate world so evaluation never disturbs a running episode.
  engine::World world(map_, config_.motion);
  engine::Episode episode(world, config_.episode);
  engine::Percept percept;
  rl::Percept rp;
  rl::Observation obs;
  EvalRecord e;
  e.episode = episodesDone_;
  int collisions = 0, rated = 0;
  double stepsSum = 0.0, retSum = 0.0, ratioSum = 0.0;
  for (size_t i = 0; i < starts.size(); ++i) {
    // Each test start has its own generator: results do not depend on the order or count.
    std::mt19937_64 rng(config_.eval.seed * 0x9E3779B97F4A7C15ull + i);
    episode.begin(starts[i]);
    senseObserve(world, sensing_, *observer_, rng, percept, rp, obs, transform_.get());
    double travelled = 0.0;
    for (;;) {
      const int action = policy ? policy(obs, rng) : agent_->greedyAction(obs, rng);
      EvalStep traced;
      rl::Observation decidedIn;
      if (onStep) {
        decidedIn = obs;
        traced.before = world.pose();
        traced.step = episode.steps();
      }
      Decision d = decide(action, rng, world, episode, percept, rp, obs);
      travelled += d.travelled;
      const engine::EpisodeStep& st = d.last;
      if (onStep) {
        traced.start = i;
        traced.after = world.pose();
        traced.observation = &decidedIn;
        traced.action = action;
        traced.duration = d.duration;
        traced.travelled = d.travelled;
        traced.goal = st.goal;
        traced.collision = st.collision && st.done;
        traced.timeout = st.timeout && !st.goal && !st.collision;
        onStep(traced);
      }
      if (!st.done) continue;
      if (st.goal) {
        ++e.successes;
        stepsSum += episode.steps();
        // Tens of microseconds per query (office): far below the episode it rates, so no cache.
        const double shortest = shortestPathToGoal(starts[i]);
        // A start inside the goal region succeeds on its first step: no ratio to speak of.
        if (shortest > 0.0 && std::isfinite(shortest)) {
          ratioSum += travelled / shortest;
          ++rated;
        }
      }
      if (st.collision) ++collisions;
      retSum += episode.totalReward();
      e.actions += episode.steps();
      break;
    }
  }
  e.starts = static_cast<int>(starts.size());
  double n = starts.empty() ? 1.0 : static_cast<double>(starts.size());
  e.successRate = e.successes / n;
  e.collisionRate = collisions / n;
  if (e.successes > 0) e.meanSteps = stepsSum / e.successes;
  e.meanReturn = retSum / n;
  if (rated > 0) e.meanPathRatio = ratioSum / rated;
  e.statesSeen = agent_->distinctObservations();
  return e;
}

void Session::beginEpisode(bool learn, const engine::Pose* start) {
  Impl& m = *impl_;
  m.learn = learn;
  m.episode.begin(start ? *start : m.sampler.sample(m.rng));
  senseObserve(m.world, sensing_, *observer_, m.rng, m.percept, m.rlPercept, m.obs,
               transform_.get());
  const int action =
      learn ? agent_->beginEpisode(m.obs, m.rng) : agent_->greedyAction(m.obs, m.rng);
  m.decision = Decision(action, m.obs);
  inEpisode_ = true;
}

StepInfo Session::stepEpisode() {
  Impl& m = *impl_;
  StepInfo info;
  if (!inEpisode_) beginEpisode(false);
  Decision& d = m.decision;
  info.action = d.action;
  info.before = m.world.pose();
  stepDecision(d, m.rng, m.world, m.episode, m.percept, m.rlPercept, m.obs);
  const engine::EpisodeStep st = d.last;  // a copy: d is replaced by the next decision below
  info.after = m.world.pose();
  info.reward = st.reward;
  info.collision = st.collision;
  info.goal = st.goal;
  info.timeout = st.timeout;
  // The same decisions as trainEpisode and evaluate, taken one step at a time.
  if (!continues(d, m.obs)) {
    if (m.learn) {
      const int next = agent_->step(d.reward, m.obs, d.terminal, m.rng, d.duration);
      if (st.done) {
        agent_->endEpisode();
        ++episodesDone_;
      }
      d = Decision(next, m.obs);
    } else if (!st.done) {
      d = Decision(agent_->greedyAction(m.obs, m.rng), m.obs);
    }
  }
  if (st.done) inEpisode_ = false;
  return info;
}

bool observationCensus(const Session& session, double cell, int headings, ObservationCensus& out,
                       std::string& error) {
  out = ObservationCensus{};
  const rl::Schema& schema = session.observer().schema();
  if (schema.names.empty()) {
    error = "census: representation " + session.config().repr +
            " has no discrete observations to count";
    return false;
  }
  if (!(cell > 0.0) || headings < 1) {
    error = "census: cell must be > 0 m and headings >= 1";
    return false;
  }
  const engine::Map& map = session.map();
  engine::FreeSpace free(map, cell, map.robot.radius);
  std::unordered_map<uint64_t, uint32_t> counts;
  std::unordered_set<uint64_t> task, structure;
  engine::Percept percept;
  rl::Observation obs;
  for (int c : free.freeCells()) {
    const engine::Vec2 p = free.cellCenter(c);
    for (int h = 0; h < headings; ++h) {
      session.observeAt(engine::Pose{p.x(), p.y(), 2.0 * engine::kPi * h / headings}, percept,
                        obs);
      ++out.poses;
      ++counts[obs.key()];
      task.insert(rl::projectDims(obs, schema.taskDims).key());
      structure.insert(rl::projectDims(obs, schema.structureDims).key());
    }
  }
  out.distinct = counts.size();
  for (const auto& kv : counts) out.singletons += kv.second == 1 ? 1 : 0;
  out.distinctTask = task.size();
  out.distinctStructure = structure.size();
  return true;
}

}  // namespace lab
