#include "app/gui/live_run.h"

namespace gui {

void LiveRun::start(const engine::Map& map, const lab::TrainConfig& config, const LiveConfig& live,
                    int speed) {
  stop();
  trainer_ = std::make_unique<LiveTrainer>(map, config, live);
  trainer_->setSpeed(speed);
}

LiveEvent LiveRun::poll() {
  LiveEvent e;
  if (!trainer_ || !trainer_->update(snapshot_, episodes_)) return e;
  // A restart is announced from the second generation on (the first is the start itself); an
  // event within a generation when its text changes.
  if (snapshot_.generation != generation_) {
    generation_ = snapshot_.generation;
    if (snapshot_.generation > 1) e.notice = snapshot_.notice;
  } else if (snapshot_.notice != notice_) {
    e.notice = snapshot_.notice;
  }
  notice_ = snapshot_.notice;
  // A session that cannot be built (a map without a goal, a method the representation cannot
  // learn with) is told once per reason.
  const std::string failure = snapshot_.ready ? "" : snapshot_.error;
  if (!failure.empty() && failure != failure_)
    e.failure = "the live run (" + snapshot_.repr + ") cannot train: " + failure;
  failure_ = failure;
  return e;
}

LiveRuns::LiveRuns(const lab::TrainConfig& training, const RunChoice& compared, int speed,
                   const LiveConfig& live)
    : live_(live), training_(training), compared_(compared), speed_(speed) {}

RunChoice LiveRuns::choice(int i) const {
  return i == 0 ? RunChoice{training_.repr, training_.method} : compared_;
}

lab::TrainConfig LiveRuns::config(int i, const Document& doc) const {
  lab::TrainConfig c = training_;
  if (i == 1) {
    c.repr = compared_.repr;
    c.method = compared_.method;
  }
  c.map = doc.path();
  return c;
}

bool LiveRuns::start(const Document& doc) {
  if (runs_[0].active()) return false;
  runs_[0].start(doc.map(), config(0, doc), live_, speed_);
  revision_ = doc.revision();
  if (compare_) setCompare(true, doc);
  return true;
}

void LiveRuns::stop() {
  for (LiveRun& r : runs_) r.stop();
}

void LiveRuns::setCompare(bool on, const Document& doc) {
  compare_ = on;
  if (!on) {
    if (runs_[0].active()) runs_[0].trainer()->setNice(0);
    runs_[1].stop();
    return;
  }
  if (!runs_[0].active() || runs_[1].active()) return;
  LiveConfig compared = live_;
  compared.fromRun.clear();  // the compared run learns from nothing
  runs_[1].start(doc.map(), config(1, doc), compared, speed_);
  // Two busy workers and the window share the machine: the window's frames come first.
  forEach([this](LiveTrainer& t) { t.setNice(live_.compareNice); });
  if (!slow_ && running()) runs_[1].trainer()->setRunning(true);
}

void LiveRuns::poll(const std::function<void(const LiveEvent&)>& tell) {
  for (LiveRun& r : runs_) tell(r.poll());
}

void LiveRuns::sync(const Document& doc, bool field) {
  if (!active()) return;
  if (!doc.previewing() && doc.revision() != revision_) {
    revision_ = doc.revision();
    forEach([&](LiveTrainer& t) { t.setMap(doc.map()); });
  }
  forEach([field](LiveTrainer& t) {
    t.wantField(field);
    t.frameTick();
  });
}

void LiveRuns::applyPreset(const Preset& p, const Document& doc) {
  stop();
  training_.repr = p.repr;
  training_.method = p.method;
  if (p.compareRepr) compared_.repr = *p.compareRepr;
  compared_.method = p.compareMethod;
  compare_ = p.compare;
  speed_ = p.speed;
  slow_ = p.slowMotion;
  slowPlaying_ = p.slowMotion && p.train;
  nextSlowStep_ = -1e300;
  start(doc);
  forEach([&p](LiveTrainer& t) {
    if (p.inspect) t.inspect(p.pose);
    if (p.train && !p.slowMotion) t.setRunning(true);
  });
}

void LiveRuns::tick(double now) {
  if (!slow_ || !slowPlaying_ || !active() || now < nextSlowStep_) return;
  step(1);
  nextSlowStep_ = now + live_.slowMotionSeconds;
}

void LiveRuns::setRunning(bool on) {
  if (slow_) {
    slowPlaying_ = on;
    nextSlowStep_ = -1e300;  // the first slow action at once
    return;
  }
  forEach([on](LiveTrainer& t) { t.setRunning(on); });
}

void LiveRuns::setSlowMotion(bool on) {
  if (on == slow_) return;
  const bool wasRunning = running();
  slow_ = on;
  slowPlaying_ = on && wasRunning;
  nextSlowStep_ = -1e300;
  forEach([&](LiveTrainer& t) { t.setRunning(!on && wasRunning); });
}

void LiveRuns::step(int n) {
  forEach([n](LiveTrainer& t) { t.step(n); });
}

void LiveRuns::reset() {
  forEach([](LiveTrainer& t) { t.reset(); });
}

void LiveRuns::drive(int action) {
  forEach([action](LiveTrainer& t) { t.drive(action); });
}

void LiveRuns::setSpeed(int actionsPerFrame) {
  speed_ = actionsPerFrame;
  forEach([this](LiveTrainer& t) { t.setSpeed(speed_); });
}

void LiveRuns::choose(int i, const RunChoice& c, const Document& doc) {
  if (i == 0) {
    training_.repr = c.repr;
    training_.method = c.method;
  } else {
    compared_ = c;
  }
  if (LiveTrainer* t = runs_[static_cast<size_t>(i)].trainer()) t->setConfig(config(i, doc));
}

void LiveRuns::forEach(const std::function<void(LiveTrainer&)>& f) {
  for (LiveRun& r : runs_)
    if (r.active()) f(*r.trainer());
}

}  // namespace gui
