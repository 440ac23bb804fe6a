// The live view's training runs as the window sees them: a LiveRun per run (its trainer, the
// latest snapshot, the finished episodes, what was last announced of it), and LiveRuns, the
// primary run and the optional compared one with what they share (configurations, speed, the
// map revision they train on). A run that stops is reset whole, never field by field.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "app/gui/document.h"
#include "app/gui/live_trainer.h"
#include "app/gui/presets.h"
#include "app/lab/config.h"

namespace gui {

/// What a run has to tell since the last poll (empty strings: nothing).
struct LiveEvent {
  std::string notice;   ///< a restart or an event of the run, for the status bar
  std::string failure;  ///< why the run cannot train (a new reason), to show until dismissed
};

/// One run of the live view.
class LiveRun {
 public:
  /// Starts a trainer (paused) on `map` with `config`, `speed` actions per frame (0: full).
  void start(const engine::Map& map, const lab::TrainConfig& config, const LiveConfig& live,
             int speed);
  /// Stops the trainer and forgets the snapshot, the episodes and the announcements.
  void stop() { *this = LiveRun(); }
  /// True while a trainer exists.
  bool active() const { return trainer_ != nullptr; }
  /// True while its session exists, so its scene and field can be shown.
  bool shown() const { return trainer_ != nullptr && snapshot_.ready; }
  /// The trainer, or nullptr.
  LiveTrainer* trainer() const { return trainer_.get(); }
  /// The latest snapshot (a default one while stopped).
  const LiveSnapshot& snapshot() const { return snapshot_; }
  /// The finished episodes of the current generation (the plots' data).
  const std::vector<lab::EpisodeRecord>& episodes() const { return episodes_; }
  /// Takes the trainer's newest snapshot and episodes; what is worth telling.
  LiveEvent poll();

 private:
  std::unique_ptr<LiveTrainer> trainer_;
  LiveSnapshot snapshot_;
  std::vector<lab::EpisodeRecord> episodes_;
  uint64_t generation_ = 0;  // of the last snapshot taken
  std::string notice_;       // of the last snapshot taken
  std::string failure_;      // the reason it cannot train, last told
};

/// The representation and learner of one run, as the live panel chooses them.
struct RunChoice {
  rl::ObserverKind repr = rl::ObserverKind::kLeRlpr;  ///< the observer
  lab::MethodChoice method;                           ///< the method (unset: auto)
};

/// The primary run (0) and the compared one (1).
class LiveRuns {
 public:
  /// `training`: the primary run's configuration; `compared`: the second run's choice.
  LiveRuns(const lab::TrainConfig& training, const RunChoice& compared, int speed,
           const LiveConfig& live);

  /// Starts the primary run on the document's map if none runs, and the compared one if
  /// comparing; true if it started now.
  bool start(const Document& doc);
  /// Stops both runs.
  void stop();
  /// Turns the side-by-side comparison on (starting the second run if the first runs) or off.
  void setCompare(bool on, const Document& doc);
  /// Takes the workers' latest; `tell` receives what is worth telling, run by run.
  void poll(const std::function<void(const LiveEvent&)>& tell);
  /// Once per frame: an edited map restarts the runs (a drag in progress once, on release),
  /// the Q field is sampled only if `field`, and the frame's actions are granted.
  void sync(const Document& doc, bool field);
  /// Applies the live part of a preset: choices, comparison, speed, a fresh start; the pose is
  /// inspected and training started as the preset asks.
  void applyPreset(const Preset& preset, const Document& doc);

  /// Once per frame with the GUI's clock (seconds): in slow motion takes the next action when
  /// it is due.
  void tick(double now);

  /// Training on or off in every run (in slow motion: the slow actions on or off).
  void setRunning(bool on);
  /// Slow motion on or off: the trainers pause and one action is stepped every
  /// LiveConfig::slowMotionSeconds while running, each explained (LiveSnapshot::decision).
  void setSlowMotion(bool on);
  /// True in slow motion.
  bool slowMotion() const { return slow_; }
  /// Takes n actions now in every run.
  void step(int n);
  /// A new agent and statistics in every run.
  void reset();
  /// One hand-driven action (0 forward, 1 left, 2 right) in every run.
  void drive(int action);
  /// Actions per frame in every run (0: as fast as possible).
  void setSpeed(int actionsPerFrame);
  /// Restarts run i with another representation and learner on the document's map.
  void choose(int i, const RunChoice& choice, const Document& doc);

  /// Run 0 or 1.
  const LiveRun& run(int i) const { return runs_[static_cast<size_t>(i)]; }
  /// Both runs, primary first.
  const std::array<LiveRun, 2>& runs() const { return runs_; }
  /// True while the primary run exists.
  bool active() const { return runs_[0].active(); }
  /// True while the primary run trains (in slow motion: while the slow actions go on).
  bool running() const { return slow_ ? slowPlaying_ : runs_[0].snapshot().running; }
  /// True if the comparison is on.
  bool comparing() const { return compare_; }
  /// True if two runs are shown side by side.
  bool sideBySide() const { return compare_ && runs_[1].active(); }
  /// Actions per frame (0: as fast as possible).
  int speed() const { return speed_; }
  /// The choice of run i.
  RunChoice choice(int i) const;
  /// The full configuration of run i on the document's map.
  lab::TrainConfig config(int i, const Document& doc) const;

 private:
  void forEach(const std::function<void(LiveTrainer&)>& f);

  LiveConfig live_;
  lab::TrainConfig training_;
  RunChoice compared_;
  bool compare_ = false;
  int speed_ = 0;
  bool slow_ = false;             // slow motion
  bool slowPlaying_ = false;      // ... and its actions go on
  double nextSlowStep_ = -1e300;  // GUI clock, seconds
  uint64_t revision_ = 0;  // the document revision the runs train on
  std::array<LiveRun, 2> runs_;
};

}  // namespace gui
