#include "app/lab/session.h"

#include "app/lab/decision.h"
#include "base/rng_state.h"
#include "rl/table_io.h"

namespace lab {

Session::Session(std::shared_ptr<const Perception> perception, engine::StartSampler sampler)
    : perception_(std::move(perception)),
      sampler_(std::move(sampler)),
      state_(std::make_unique<EpisodeState>(perception_->map(), perception_->config())),
      decision_(std::make_unique<Decision>()),
      rng_(perception_->config().seed) {}

Session::~Session() = default;

namespace {

// Empty if `table` can act for `perception`'s observer under its agent configuration, else what
// does not fit.
std::string tableMismatch(const rl::Agent& table, const Perception& perception) {
  const rl::Schema& schema = perception.observer().schema();
  std::string error =
      rl::validateAgentConfig(perception.config().agent, schema, engine::kNumActions);
  if (!error.empty()) return error;
  if (table.numActions() != engine::kNumActions)
    return "the table has " + std::to_string(table.numActions()) + " actions, the robot " +
           std::to_string(engine::kNumActions);
  const std::string diff = rl::schemaDifference(table.schema(), schema);
  return diff.empty() ? diff : "the table's observation schema differs: " + diff;
}

}  // namespace

std::unique_ptr<rl::Agent> freshAgent(const Perception& perception, std::string& error) {
  const rl::Schema& schema = perception.observer().schema();
  const rl::AgentConfig& agent = perception.config().agent;
  std::string agentError = rl::validateAgentConfig(agent, schema, engine::kNumActions);
  if (!agentError.empty()) {
    error = agentError;
    return nullptr;
  }
  return std::make_unique<rl::Agent>(schema, engine::kNumActions, agent);
}

std::unique_ptr<Session> startRun(const engine::Map& map, const TrainConfig& config,
                                  std::string& error, std::unique_ptr<rl::Agent> table) {
  std::shared_ptr<const Perception> perception = Perception::create(map, config, error);
  if (!perception) return nullptr;
  if (!table) {
    table = freshAgent(*perception, error);
    if (!table) return nullptr;
  } else if (std::string mismatch = tableMismatch(*table, *perception); !mismatch.empty()) {
    error = mismatch;
    return nullptr;
  }
  auto sampler = engine::StartSampler::create(map, error);
  if (!sampler) return nullptr;
  // The test set comes from the unrestricted sampler (so it depends on eval.* only); training
  // then never starts within eval.holdout_radius of a test start's position.
  const EvalConfig& eval = perception->config().eval;
  std::vector<engine::Pose> starts = engine::makeTestStarts(*sampler, eval.starts, eval.seed);
  if (eval.holdoutRadius > 0.0) sampler->exclude(starts, eval.holdoutRadius);
  std::unique_ptr<Session> s(new Session(perception, std::move(*sampler)));
  s->evaluator_ = std::make_unique<Evaluator>(perception, std::move(starts));
  s->agent_ = std::move(table);
  return s;
}

void Session::setAgent(std::unique_ptr<rl::Agent> agent) { agent_ = std::move(agent); }

void Session::setObservationTransform(std::shared_ptr<const rl::SitsaTransform> transform) {
  transform_ = std::move(transform);
}

engine::Pose Session::pose() const { return state_->world.pose(); }

bool Session::trainingMayStartAt(const engine::Pose& pose) const {
  return !sampler_.excluded(pose);
}

double Session::heldOutShare() const { return sampler_.excludedShare(); }

EpisodeRecord Session::trainEpisode() {
  const Perception& p = *perception_;
  EpisodeState& m = *state_;
  EpisodeRecord r;
  r.episode = ++episodesDone_;
  r.epsilon = agent_->epsilon();
  m.episode.begin(sampler_.sample(rng_));
  observe(p, transform_.get(), m, rng_);
  int action = agent_->beginEpisode(m.obs, rng_);
  for (;;) {
    Decision d = decide(p, transform_.get(), action, m, rng_);
    // A timeout is not a terminal state of the MDP: it bootstraps from the last observation.
    action = agent_->step(d.reward, m.obs, d.terminal, rng_, d.duration);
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
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
  return r;
}

std::string Session::trainingRngState() const { return base::saveState(rng_); }

bool Session::restoreTraining(const std::string& rngState, int episodesDone) {
  if (episodesDone < 0 || !base::restoreState(rng_, rngState)) return false;
  episodesDone_ = episodesDone;
  return true;
}

EvalRecord Session::evaluate(const std::vector<engine::Pose>& starts, const PolicyFn& policy,
                             const EvalStepFn& onStep) const {
  EvalRecord e =
      evaluator_->evaluate(EvaluatedPolicy{agent_.get(), policy, transform_.get()}, starts, onStep);
  e.episode = episodesDone_;
  return e;
}

void Session::beginEpisode(bool learn, const engine::Pose* start) {
  EpisodeState& m = *state_;
  learn_ = learn;
  m.episode.begin(start ? *start : sampler_.sample(rng_));
  observe(*perception_, transform_.get(), m, rng_);
  const int action = learn ? agent_->beginEpisode(m.obs, rng_) : agent_->greedyAction(m.obs, rng_);
  *decision_ = Decision(action, m.obs);
  inEpisode_ = true;
}

StepInfo Session::stepEpisode() {
  EpisodeState& m = *state_;
  const Perception& p = *perception_;
  StepInfo info;
  if (!inEpisode_) beginEpisode(false);
  Decision& d = *decision_;
  info.action = d.action;
  info.before = m.world.pose();
  stepDecision(p, transform_.get(), d, m, rng_);
  const engine::EpisodeStep st = d.last;  // a copy: d is replaced by the next decision below
  info.after = m.world.pose();
  info.reward = st.reward;
  info.collision = st.collision;
  info.goal = st.goal;
  info.timeout = st.timeout;
  // The same decisions as trainEpisode and evaluate, taken one step at a time.
  if (!continues(p, transform_.get(), d, m.obs)) {
    if (learn_) {
      const int next = agent_->step(d.reward, m.obs, d.terminal, rng_, d.duration);
      if (st.done) {
        agent_->endEpisode();
        ++episodesDone_;
      }
      d = Decision(next, m.obs);
    } else if (!st.done) {
      d = Decision(agent_->greedyAction(m.obs, rng_), m.obs);
    }
  }
  if (st.done) inEpisode_ = false;
  return info;
}

}  // namespace lab
