// Live training for the window: a worker thread owns one lab::Session and trains it step by
// step; it publishes snapshots (pose, trail, the current scene and Q-values, statistics and
// periodically the Q field) under a mutex. The GUI only sends commands and copies the latest
// snapshot, so it never blocks on training and never reads half-updated state.
#pragma once

#include <array>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "app/lab/config.h"
#include "app/lab/session.h"
#include "app/lab/video_export.h"
#include "app/lab/views/qfield.h"
#include "app/lab/views/robot_view.h"
#include "app/lab/views/scene.h"
#include "engine/map/map.h"

namespace gui {

/// Worker settings (our choices).
struct LiveConfig {
  double publishSeconds = 1.0 / 60.0;  ///< snapshots while training at full speed, seconds apart
  double qFieldSeconds = 2.0;          ///< the Q field is resampled at most this often, seconds
  double rateWindowSeconds = 0.5;      ///< actions/s is measured over windows this long
  int maxCreditFrames = 4;             ///< at N actions per frame, at most this many frames queue
  double slowMotionSeconds = 1.5;      ///< slow motion: one action every this many seconds
  /// Niceness of the workers while two runs train side by side (Linux; see setNice): two
  /// busy workers and the window on two cores would otherwise starve the window.
  int compareNice = 19;
  /// A run folder whose configuration and learned table the primary run starts from, on the
  /// map being edited (transfer: docs/lecture.md); "" = from nothing.
  std::string fromRun;
  lab::views::TrailConfig trail;
  lab::views::QFieldConfig field;
};

/// One learning action explained: what the robot observed where it decided, the Q-values it
/// decided on and what it did (published for actions taken by step(), not at full speed).
struct LiveDecision {
  bool valid = false;         ///< a stepped action was explained since the last restart
  long serial = 0;            ///< the `actions` count after it (which action this was)
  lab::views::Scene scene;    ///< perception and observation where the action was chosen
  std::array<double, 3> q{};  ///< Q(ω, a) there: forward, left, right
  bool known = false;         ///< the observation was visited in learning before
  int action = -1;            ///< the action taken (engine::kAction*)
  int greedy = 0;             ///< argmax_a Q (the lowest on ties)
  bool explored = false;      ///< the action was not greedy (an ε-exploration)
  double reward = 0.0;        ///< reward received for it
  bool goal = false;          ///< it reached the goal
  bool collision = false;     ///< it hit a wall
};

/// What the worker last published. Copied whole by the GUI.
struct LiveSnapshot {
  uint64_t serial = 0;         ///< increases with every publication
  uint64_t generation = 0;     ///< increases with every restart (new session, fresh statistics)
  bool ready = false;          ///< a session exists (else `error` says why)
  std::string error;
  std::string notice;          ///< the latest event worth telling ("map changed: restarted", …)
  bool running = false;
  bool busy = false;           ///< recording a video (training waits)
  int episodes = 0;            ///< learning episodes finished
  long actions = 0;            ///< actions taken (learning and by hand)
  double actionsPerSecond = 0.0;
  size_t statesSeen = 0;       ///< distinct observations of the agent
  double epsilon = 0.0;
  int episodeSteps = 0;        ///< of the current episode
  double episodeReturn = 0.0;
  bool probe = false;          ///< the pose is inspected or driven by hand, not the learner's
  bool probeCollision = false; ///< the last hand-driven action hit a wall
  lab::views::Scene scene;     ///< perception and observation at the shown pose
  lab::views::Trail trail;
  std::array<double, 3> q{};   ///< Q(ω, a) of the scene's observation: forward, left, right
  bool known = false;          ///< the observation was visited in learning
  int lastAction = -1;         ///< the action that led here (-1: none yet)
  int greedyAction = 0;        ///< argmax_a Q (the lowest on ties)
  rl::Schema schema;           ///< names of the observation dimensions
  std::string repr;            ///< observer name (rl::observerName)
  std::string method;          ///< learner (tstc, plain, tiles)
  std::string from;            ///< the run folder it started from ("" = from nothing)
  std::shared_ptr<const lab::views::QField> field;  ///< latest sampled Q field (may be null)
  uint64_t fieldSerial = 0;    ///< increases with every new field
  std::string videoPath;       ///< the last video written ("" if none)
  LiveDecision decision;       ///< the last action taken by step(), explained
};

/// One training run in the background.
class LiveTrainer {
 public:
  /// Starts the worker; it builds a session of `map` and `config` (paused).
  LiveTrainer(const engine::Map& map, const lab::TrainConfig& config, const LiveConfig& live = {});
  /// Stops and joins the worker.
  ~LiveTrainer();
  LiveTrainer(const LiveTrainer&) = delete;
  LiveTrainer& operator=(const LiveTrainer&) = delete;

  /// Training on / off (turning it on leaves hand driving).
  void setRunning(bool on);
  /// Actions per GUI frame; 0 = as fast as possible.
  void setSpeed(int actionsPerFrame);
  /// Called once per GUI frame: grants the frame's actions at a limited speed.
  void frameTick();
  /// Takes `n` actions now, running or paused; the last of them is explained in the
  /// snapshot's `decision`.
  void step(int n = 1);
  /// A new agent and statistics on the same map and configuration.
  void reset();
  /// Restarts on an edited map (the session is rebuilt; the notice says so).
  void setMap(const engine::Map& map);
  /// Restarts with another configuration (representation, method, seed).
  void setConfig(const lab::TrainConfig& config);
  /// Pauses training and takes one hand-driven action (0 forward, 1 left, 2 right) from the
  /// shown pose; the observation and Q-values follow.
  void drive(int action);
  /// Pauses training and shows the scene at `pose` (click to inspect).
  void inspect(const engine::Pose& pose);
  /// Lowers the worker thread's priority by `nice` (0 = the process's own; Linux only): the
  /// window then gets the CPU its frames need first and training takes all the rest.
  void setNice(int nice);
  /// The worker thread's niceness as the kernel has it (Linux); nullopt before it runs.
  std::optional<int> workerNice() const;
  /// Whether the Q field is sampled (only while a Q or decision view is shown).
  void wantField(bool on);
  /// Records a video of greedy episodes to `path` on the worker (training waits meanwhile).
  void recordVideo(const std::string& path, const lab::VideoExportConfig& config);

  /// Copies the latest snapshot into `out` if it is newer than out.serial; true if it was.
  bool snapshot(LiveSnapshot& out) const;
  /// Moves the episode records finished since the last call to the end of `out`.
  void takeEpisodes(std::vector<lab::EpisodeRecord>& out);
  /// Both at once, consistently: the newest snapshot into `out` (as snapshot()) and the new
  /// episode records onto `history`, which is emptied first when the run restarted (a new
  /// generation). True if the snapshot was newer.
  bool update(LiveSnapshot& out, std::vector<lab::EpisodeRecord>& history);
  /// The configuration in use.
  lab::TrainConfig config() const;

 private:
  struct Work;
  struct Commands;
  using Clock = std::chrono::steady_clock;
  void run();
  Commands takeCommands(Work& w);
  void execute(Work& w, Commands& c);
  void rebuild(Work& w);
  void startFromRun(Work& w);
  void trainSome(Work& w, long budget, bool explain);
  static void explainNext(Work& w);
  void probeAction(Work& w, int action);
  void exportVideo(Work& w, const std::string& path, const lab::VideoExportConfig& config);
  void sampleField(Work& w);
  void measureRate(Work& w, Clock::time_point now) const;
  static void describeSession(const Work& w, LiveSnapshot& s);
  void publish(Work& w, bool force);

  LiveConfig live_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  // Commands, guarded by mutex_.
  engine::Map map_;
  lab::TrainConfig config_;
  bool quit_ = false;
  bool rebuild_ = true;
  std::string rebuildNotice_;
  bool running_ = false;
  int speed_ = 0;
  long credits_ = 0;
  long steps_ = 0;
  std::vector<int> drives_;
  std::optional<engine::Pose> inspect_;
  bool wantField_ = false;
  std::optional<std::pair<std::string, lab::VideoExportConfig>> video_;
  // Published, guarded by mutex_.
  std::shared_ptr<const LiveSnapshot> published_ = std::make_shared<const LiveSnapshot>();
  std::vector<lab::EpisodeRecord> pending_;
  std::atomic<long> tid_{0};  // the worker's kernel thread id (0 until it runs)
  std::atomic<int> nice_{0};
  std::thread thread_;
};

}  // namespace gui
