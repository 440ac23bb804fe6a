#include "app/gui/live_trainer.h"

#include <cerrno>
#include <chrono>
#include <random>
#include <utility>

#ifdef __linux__
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>
#endif

#include "app/lab/training.h"
#include "engine/sim/world.h"

namespace gui {

using Clock = std::chrono::steady_clock;

namespace {

double secondsSince(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

}  // namespace

// State only the worker thread touches.
struct LiveTrainer::Work {
  engine::Map map;
  lab::TrainConfig config;
  std::unique_ptr<lab::Session> session;
  std::string from;  // the run folder the session started from ("" = from nothing)
  std::unique_ptr<engine::World> handWorld;  // moves the robot for hand driving
  std::mt19937_64 handRng{1};
  uint64_t generation = 0;
  std::string error;
  std::string notice;
  std::string videoPath;
  bool busy = false;
  bool needBegin = true;  // the next training action starts a new learning episode
  // The shown pose when inspecting or driving by hand.
  bool probe = false;
  engine::Pose probePose;
  bool probeCollision = false;
  lab::views::Trail trail;
  // Statistics.
  long actions = 0;
  int episodeSteps = 0;
  double episodeReturn = 0.0;
  double episodeEpsilon = 0.0;
  int lastAction = -1;
  std::vector<lab::EpisodeRecord> finished;
  LiveDecision decision;  // the last stepped action, explained
  Clock::time_point started = Clock::now();
  Clock::time_point lastPublish;
  Clock::time_point rateStart = Clock::now();
  long rateActions = 0;
  double rate = 0.0;
  bool running = false;
  bool publishedRunning = false;  // `running` as last published
  // The Q field and what it was sampled from.
  std::shared_ptr<const lab::views::QField> field;
  uint64_t fieldSerial = 0;
  int fieldEpisodes = -1;
  size_t fieldStates = 0;
  bool fieldProbe = false;
  Clock::time_point fieldTime;
};

LiveTrainer::LiveTrainer(const engine::Map& map, const lab::TrainConfig& config,
                         const LiveConfig& live)
    : live_(live), map_(map), config_(config) {
  thread_ = std::thread([this] { run(); });
}

LiveTrainer::~LiveTrainer() {
  {
    std::lock_guard<std::mutex> lk(mutex_);
    quit_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void LiveTrainer::setRunning(bool on) {
  std::lock_guard<std::mutex> lk(mutex_);
  running_ = on;
  credits_ = 0;
  wake_.notify_all();
}

void LiveTrainer::setSpeed(int actionsPerFrame) {
  std::lock_guard<std::mutex> lk(mutex_);
  speed_ = std::max(0, actionsPerFrame);
  credits_ = 0;
  wake_.notify_all();
}

void LiveTrainer::frameTick() {
  std::lock_guard<std::mutex> lk(mutex_);
  if (!running_ || speed_ == 0) return;
  credits_ = std::min<long>(credits_ + speed_, static_cast<long>(speed_) * live_.maxCreditFrames);
  wake_.notify_all();
}

void LiveTrainer::step(int n) {
  std::lock_guard<std::mutex> lk(mutex_);
  steps_ += std::max(0, n);
  wake_.notify_all();
}

void LiveTrainer::reset() {
  std::lock_guard<std::mutex> lk(mutex_);
  rebuild_ = true;
  rebuildNotice_ = "reset: a new agent";
  wake_.notify_all();
}

void LiveTrainer::setMap(const engine::Map& map) {
  std::lock_guard<std::mutex> lk(mutex_);
  map_ = map;
  rebuild_ = true;
  rebuildNotice_ = "the map was edited: training restarted";
  wake_.notify_all();
}

void LiveTrainer::setConfig(const lab::TrainConfig& config) {
  std::lock_guard<std::mutex> lk(mutex_);
  config_ = config;
  rebuild_ = true;
  rebuildNotice_ = "new settings: training restarted";
  wake_.notify_all();
}

void LiveTrainer::drive(int action) {
  std::lock_guard<std::mutex> lk(mutex_);
  running_ = false;
  drives_.push_back(action);
  wake_.notify_all();
}

void LiveTrainer::inspect(const engine::Pose& pose) {
  std::lock_guard<std::mutex> lk(mutex_);
  running_ = false;
  drives_.clear();
  inspect_ = pose;
  wake_.notify_all();
}

void LiveTrainer::setNice(int nice) {
  nice_ = nice;
#ifdef __linux__
  // Linux applies niceness per thread id: only the worker's changes.
  if (tid_ != 0)
    setpriority(PRIO_PROCESS, static_cast<id_t>(tid_.load()), getpriority(PRIO_PROCESS, 0) + nice);
#endif
}

std::optional<int> LiveTrainer::workerNice() const {
#ifdef __linux__
  if (tid_ == 0) return std::nullopt;
  errno = 0;
  const int n = getpriority(PRIO_PROCESS, static_cast<id_t>(tid_.load()));
  if (errno != 0) return std::nullopt;
  return n;
#else
  return std::nullopt;
#endif
}

void LiveTrainer::wantField(bool on) {
  std::lock_guard<std::mutex> lk(mutex_);
  if (wantField_ == on) return;
  wantField_ = on;
  wake_.notify_all();
}

void LiveTrainer::recordVideo(const std::string& path, const lab::VideoExportConfig& config) {
  std::lock_guard<std::mutex> lk(mutex_);
  video_ = std::make_pair(path, config);
  wake_.notify_all();
}

bool LiveTrainer::snapshot(LiveSnapshot& out) const {
  std::shared_ptr<const LiveSnapshot> latest;
  {
    // Under the lock only a pointer is copied: the worker never waits for the GUI's copy.
    std::lock_guard<std::mutex> lk(mutex_);
    latest = published_;
  }
  if (latest->serial == out.serial) return false;
  out = *latest;
  return true;
}

void LiveTrainer::takeEpisodes(std::vector<lab::EpisodeRecord>& out) {
  std::lock_guard<std::mutex> lk(mutex_);
  out.insert(out.end(), pending_.begin(), pending_.end());
  pending_.clear();
}

bool LiveTrainer::update(LiveSnapshot& out, std::vector<lab::EpisodeRecord>& history) {
  std::shared_ptr<const LiveSnapshot> latest;
  std::vector<lab::EpisodeRecord> records;
  {
    // The snapshot and the records that go with it, taken together; copied after unlocking.
    std::lock_guard<std::mutex> lk(mutex_);
    latest = published_;
    records.swap(pending_);
  }
  if (latest->generation != out.generation) history.clear();
  history.insert(history.end(), records.begin(), records.end());
  if (latest->serial == out.serial) return false;
  out = *latest;
  return true;
}

lab::TrainConfig LiveTrainer::config() const {
  std::lock_guard<std::mutex> lk(mutex_);
  return config_;
}

// The commands the worker took at once from the GUI.
struct LiveTrainer::Commands {
  std::vector<int> drives;
  std::optional<engine::Pose> inspect;
  std::optional<std::pair<std::string, lab::VideoExportConfig>> video;
  long budget = 0;     // actions to take (-1: as many as fit before the next publication)
  bool explain = false;  // the budget holds step() actions: explain the last one
  bool field = false;  // sample the Q field
  bool idle() const { return drives.empty() && !inspect && !video && budget == 0 && !field; }
};

void LiveTrainer::run() {
#ifdef __linux__
  tid_ = static_cast<long>(syscall(SYS_gettid));
  if (nice_ != 0) setNice(nice_);
#endif
  Work w;
  std::unique_lock<std::mutex> lk(mutex_);
  while (!quit_) {
    if (rebuild_) {
      rebuild_ = false;
      w.map = map_;
      w.config = config_;
      w.notice = rebuildNotice_;
      pending_.clear();  // records of the old run must not reach the new one's plots
      lk.unlock();
      rebuild(w);
      publish(w, true);
      lk.lock();
      continue;
    }
    Commands c = takeCommands(w);
    if (c.idle()) {
      // Publish once more when stopping (running off, rate 0), then sleep until a command.
      if (w.rate != 0.0 || w.publishedRunning != w.running) {
        lk.unlock();
        publish(w, true);
        lk.lock();
        continue;
      }
      wake_.wait(lk);
      continue;
    }
    lk.unlock();
    execute(w, c);
    publish(w, c.budget >= 0);
    lk.lock();
  }
}

LiveTrainer::Commands LiveTrainer::takeCommands(Work& w) {
  Commands c;
  c.drives.swap(drives_);
  c.inspect = std::exchange(inspect_, std::nullopt);
  c.video = std::exchange(video_, std::nullopt);
  c.budget = std::exchange(steps_, 0L);
  c.explain = c.budget > 0;
  w.running = running_ && w.session;
  if (w.running) {
    if (speed_ == 0) {
      c.budget = -1;
    } else {
      c.budget += std::exchange(credits_, 0L);
    }
  }
  // A new field when asked for one and none fits what is shown, or when learning moved on and
  // the last one is old enough.
  c.field = wantField_ && w.session &&
            (!w.field || w.fieldProbe != w.probe ||
             ((w.fieldEpisodes != w.session->episodesDone() ||
               w.fieldStates != w.session->agent().distinctObservations()) &&
              secondsSince(w.fieldTime) >= live_.qFieldSeconds));
  return c;
}

void LiveTrainer::execute(Work& w, Commands& c) {
  if (c.inspect && w.session) {
    w.probe = true;
    w.probePose = *c.inspect;
    w.probeCollision = false;
    w.trail.beginEpisode(engine::Vec2(c.inspect->x, c.inspect->y));
  }
  for (int a : c.drives) probeAction(w, a);
  if (c.video && w.session) exportVideo(w, c.video->first, c.video->second);
  if (c.budget != 0 && w.session) trainSome(w, c.budget, c.explain);
  if (c.field) sampleField(w);
}

void LiveTrainer::exportVideo(Work& w, const std::string& path,
                              const lab::VideoExportConfig& config) {
  w.busy = true;
  publish(w, true);
  lab::VideoExportResult result;
  std::string error;
  if (lab::exportVideo(*w.session, config, path, result, error)) {
    w.videoPath = path;
    w.notice = "video written: " + path + " (" + std::to_string(result.frames) + " frames)";
  } else {
    w.notice = "video failed: " + error;
  }
  w.busy = false;
  w.needBegin = true;
}

void LiveTrainer::sampleField(Work& w) {
  auto f = std::make_shared<lab::views::QField>();
  lab::views::sampleQField(*w.session, live_.field, *f);
  w.field = std::move(f);
  ++w.fieldSerial;
  w.fieldEpisodes = w.session->episodesDone();
  w.fieldStates = w.session->agent().distinctObservations();
  w.fieldProbe = w.probe;
  w.fieldTime = Clock::now();
}

void LiveTrainer::startFromRun(Work& w) {
  // The run's configuration and learned table on the map being edited; this run's seed.
  lab::LoadedRun run;
  if (!lab::loadRunFolder(live_.fromRun, run, w.error)) {
    w.error = "--from " + live_.fromRun + ": " + w.error;
    return;
  }
  const uint64_t seed = w.config.seed;
  const std::string map = w.config.map;
  w.config = run.config;
  w.config.seed = seed;
  w.config.map = map;
  w.session = lab::startRun(w.map, w.config, w.error, std::move(run.agent));
  if (!w.session) return;
  w.from = live_.fromRun;
}

void LiveTrainer::rebuild(Work& w) {
  w.session.reset();
  w.from.clear();
  w.error.clear();
  if (live_.fromRun.empty()) {
    w.session = lab::startRun(w.map, w.config, w.error);
  } else {
    startFromRun(w);
  }
  w.handWorld = std::make_unique<engine::World>(w.map, w.config.motion);
  w.handRng.seed(w.config.seed ^ 0x4a9d);
  ++w.generation;
  w.needBegin = true;
  w.probe = false;
  w.probeCollision = false;
  w.trail = lab::views::Trail(live_.trail);
  w.actions = 0;
  w.episodeSteps = 0;
  w.episodeReturn = 0.0;
  w.lastAction = -1;
  w.decision = LiveDecision();
  w.finished.clear();
  w.started = Clock::now();
  w.rateStart = w.started;
  w.rateActions = 0;
  w.rate = 0.0;
  w.field.reset();
  ++w.fieldSerial;
  w.fieldEpisodes = -1;
}

void LiveTrainer::explainNext(Work& w) {
  // The scene and Q-values where the next action is chosen (Session::pose() is that state).
  const lab::Session& s = *w.session;
  LiveDecision& d = w.decision;
  lab::views::captureScene(s.perception(), s.pose(), d.scene);
  s.agent().qValues(d.scene.observation, d.q.data());
  d.known = s.agent().known(d.scene.observation);
  d.greedy = 0;
  for (int a = 1; a < engine::kNumActions; ++a)
    if (d.q[static_cast<size_t>(a)] > d.q[static_cast<size_t>(d.greedy)]) d.greedy = a;
}

void LiveTrainer::trainSome(Work& w, long budget, bool explain) {
  lab::Session& s = *w.session;
  w.probe = false;
  const Clock::time_point deadline =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(
                         std::chrono::duration<double>(live_.publishSeconds));
  for (long done = 0; budget < 0 || done < budget; ++done) {
    if (w.needBegin || !s.inEpisode()) {
      w.episodeEpsilon = s.agent().epsilon();
      s.beginEpisode(true);
      w.needBegin = false;
      w.episodeSteps = 0;
      w.episodeReturn = 0.0;
      engine::Pose p = s.pose();
      w.trail.beginEpisode(engine::Vec2(p.x, p.y));
    }
    // Of stepped actions the last one is explained (capturing a scene is not free).
    const bool explained = explain && done == budget - 1;
    if (explained) explainNext(w);
    lab::StepInfo info = s.stepEpisode();
    ++w.actions;
    if (explained) {
      LiveDecision& d = w.decision;
      d.valid = true;
      d.serial = w.actions;
      d.action = info.action;
      d.explored = d.q[static_cast<size_t>(info.action)] < d.q[static_cast<size_t>(d.greedy)];
      d.reward = info.reward;
      d.goal = info.goal;
      d.collision = info.collision;
    }
    ++w.episodeSteps;
    w.episodeReturn += info.reward;
    w.lastAction = info.action;
    w.trail.add(engine::Vec2(info.after.x, info.after.y));
    if (info.done()) {
      lab::EpisodeRecord r;
      r.episode = s.episodesDone();
      r.ret = w.episodeReturn;
      r.steps = w.episodeSteps;
      r.success = info.goal;
      r.collision = info.collision;
      r.epsilon = w.episodeEpsilon;
      r.statesSeen = s.agent().distinctObservations();
      r.wallSeconds = secondsSince(w.started);
      w.finished.push_back(r);
    }
    // At full speed look at the clock every 64 actions only: it is not free.
    if (budget < 0 && (done & 63) == 63 && Clock::now() >= deadline) break;
  }
}

void LiveTrainer::probeAction(Work& w, int action) {
  if (!w.session || action < 0 || action >= engine::kNumActions) return;
  if (!w.probe) {
    w.probe = true;
    w.probePose = w.session->pose();
    w.trail.beginEpisode(engine::Vec2(w.probePose.x, w.probePose.y));
  }
  w.handWorld->setPose(w.probePose);
  engine::StepResult r = w.handWorld->step(action, w.handRng);
  w.probePose = r.after;
  w.probeCollision = r.collision;
  w.lastAction = action;
  ++w.actions;
  w.trail.add(engine::Vec2(r.after.x, r.after.y));
}

void LiveTrainer::measureRate(Work& w, Clock::time_point now) const {
  const double windowSeconds = std::chrono::duration<double>(now - w.rateStart).count();
  if (!w.running) {
    w.rate = 0.0;
    w.rateStart = now;
    w.rateActions = w.actions;
  } else if (windowSeconds >= live_.rateWindowSeconds) {
    w.rate = static_cast<double>(w.actions - w.rateActions) / windowSeconds;
    w.rateStart = now;
    w.rateActions = w.actions;
  }
}

void LiveTrainer::describeSession(const Work& w, LiveSnapshot& s) {
  const lab::Session& ses = *w.session;
  s.method = rl::methodName(ses.config().agent.method);
  s.from = w.from;
  s.episodes = ses.episodesDone();
  s.statesSeen = ses.agent().distinctObservations();
  s.epsilon = ses.agent().epsilon();
  s.schema = ses.observer().schema();
  lab::views::captureScene(ses.perception(), w.probe ? w.probePose : ses.pose(), s.scene);
  ses.agent().qValues(s.scene.observation, s.q.data());
  s.known = ses.agent().known(s.scene.observation);
  s.greedyAction = 0;
  for (int a = 1; a < engine::kNumActions; ++a)
    if (s.q[static_cast<size_t>(a)] > s.q[static_cast<size_t>(s.greedyAction)]) s.greedyAction = a;
}

void LiveTrainer::publish(Work& w, bool force) {
  const Clock::time_point now = Clock::now();
  const double since = std::chrono::duration<double>(now - w.lastPublish).count();
  if (!force && since < live_.publishSeconds) return;
  w.lastPublish = now;
  measureRate(w, now);
  w.publishedRunning = w.running;
  LiveSnapshot s;
  s.ready = w.session != nullptr;
  s.error = w.error;
  s.notice = w.notice;
  s.running = w.running;
  s.busy = w.busy;
  s.actions = w.actions;
  s.actionsPerSecond = w.rate;
  s.episodeSteps = w.episodeSteps;
  s.episodeReturn = w.episodeReturn;
  s.probe = w.probe;
  s.probeCollision = w.probeCollision;
  s.trail = w.trail;
  s.lastAction = w.lastAction;
  s.field = w.field;
  s.fieldSerial = w.fieldSerial;
  s.videoPath = w.videoPath;
  s.decision = w.decision;
  s.repr = rl::observerName(w.config.repr);
  s.generation = w.generation;
  if (w.session) describeSession(w, s);
  // Publishing swaps a pointer; the replaced snapshot is freed after unlocking (old outlives lk).
  auto next = std::make_shared<LiveSnapshot>(std::move(s));
  std::shared_ptr<const LiveSnapshot> old;
  std::lock_guard<std::mutex> lk(mutex_);
  next->serial = published_->serial + 1;
  old = std::exchange(published_, std::move(next));
  pending_.insert(pending_.end(), w.finished.begin(), w.finished.end());
  w.finished.clear();
}

}  // namespace gui
