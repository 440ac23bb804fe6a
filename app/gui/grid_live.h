// The grid world (book Example 1.1) in the editor: the open map read as a grid world and one
// algorithm on it (value iteration, Q-learning, Q(λ)), stepped in the GUI thread one update
// or one episode at a time, or playing one update every few tenths of a second. The grid views
// draw its snapshot (docs/grid-world.md); a grid of 36 cells costs microseconds per update.
#pragma once

#include <memory>
#include <string>

#include "app/lab/grid_world.h"
#include "engine/map/map.h"

namespace gui {

/// Grid world settings of the editor (our choices).
struct GridLiveConfig {
  double playSeconds = 0.4;  ///< playing: one update every this many seconds at speed 1
  lab::GridRunConfig run;    ///< the algorithm's parameters (docs/grid-world.md defaults)
};

/// One grid world run of the editor.
class GridLive {
 public:
  explicit GridLive(const GridLiveConfig& config = {}) : config_(config) {}

  /// Reads `map` (named `source` in messages) as a grid world and starts `algo` on it
  /// (paused, nothing computed); false with the reason, and nothing runs.
  bool start(const engine::Map& map, const std::string& source, lab::GridAlgo algo,
             std::string& error);
  /// Stops the run.
  void stop();
  /// True while a run exists.
  bool active() const { return run_ != nullptr; }
  /// Restarts with another algorithm on the same grid.
  void setAlgo(lab::GridAlgo algo);
  /// The algorithm.
  lab::GridAlgo algo() const { return config_.run.algo; }
  /// One update: a sweep of value iteration, or one move of a learner.
  void stepUpdate();
  /// The rest of the learner's episode (value iteration: one sweep).
  void stepEpisode();
  /// The same algorithm from the start.
  void reset();
  /// Playing (an update every playSeconds / speed) on or off.
  void setPlaying(bool on) { playing_ = on && active(); }
  /// True while playing.
  bool playing() const { return playing_; }
  /// Updates per playSeconds while playing (≥ 1).
  void setSpeed(int updates) { speed_ = updates < 1 ? 1 : updates; }
  /// Updates per playSeconds.
  int speed() const { return speed_; }
  /// Once per frame with the GUI's clock (seconds): plays the updates that are due.
  void tick(double now);
  /// The run as the views draw it.
  const lab::GridSnapshot& snapshot() const { return snapshot_; }
  /// Where the run is ("value iteration: sweep 4 (last change 8.1)", "Q(λ): episode 3, move 40").
  std::string title() const;

 private:
  void restart();

  GridLiveConfig config_;
  lab::GridWorld world_;
  std::unique_ptr<lab::GridRun> run_;
  lab::GridSnapshot snapshot_;
  bool playing_ = false;
  int speed_ = 1;
  double nextUpdate_ = -1e300;  // GUI clock, seconds
};

}  // namespace gui
