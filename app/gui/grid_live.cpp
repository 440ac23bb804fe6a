#include "app/gui/grid_live.h"

#include "app/lab/views/grid_view.h"

namespace gui {

bool GridLive::start(const engine::Map& map, const std::string& source, lab::GridAlgo algo,
                     std::string& error) {
  stop();
  lab::GridWorld world;
  if (!lab::buildGridWorld(map, source, lab::GridWorldConfig{}, world, error)) return false;
  world_ = std::move(world);
  config_.run.algo = algo;
  restart();
  return true;
}

void GridLive::stop() {
  run_.reset();
  snapshot_ = lab::GridSnapshot();
  playing_ = false;
}

void GridLive::restart() {
  run_ = std::make_unique<lab::GridRun>(world_, config_.run);
  run_->snapshot(snapshot_);
  nextUpdate_ = -1e300;
}

void GridLive::setAlgo(lab::GridAlgo algo) {
  config_.run.algo = algo;
  if (active()) restart();
}

void GridLive::stepUpdate() {
  if (!active()) return;
  run_->stepUpdate();
  run_->snapshot(snapshot_);
}

void GridLive::stepEpisode() {
  if (!active()) return;
  run_->stepEpisode();
  run_->snapshot(snapshot_);
}

void GridLive::reset() {
  if (active()) restart();
}

void GridLive::tick(double now) {
  if (!playing_ || !active() || now < nextUpdate_) return;
  // The updates due since the last frame (a late or first frame starts the schedule anew).
  const double period = config_.playSeconds / static_cast<double>(speed_);
  if (nextUpdate_ < now - 1.0) nextUpdate_ = now;
  for (int k = 0; k < 10000 && now >= nextUpdate_; ++k) {
    if (run_->finished()) {
      playing_ = false;
      break;
    }
    run_->stepUpdate();
    nextUpdate_ += period;
  }
  run_->snapshot(snapshot_);
}

std::string GridLive::title() const { return active() ? lab::views::gridTitle(snapshot_) : ""; }

}  // namespace gui
