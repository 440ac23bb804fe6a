// What each headless command is asked to do, as plain structs: the command line fills them
// (CLI11 binds the flags to their fields) and other commands fill them in code (the demo
// composes train, plot, render and video this way).
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>
#include <thread>
#include <vector>

#include "app/cli/grid_options.h"
#include "app/lab/config.h"

namespace cli {

/// The configuration a training command builds: defaults < --config file < --ablation < flags <
/// --set.
struct ConfigRequest {
  std::string configFile;              ///< JSON file with any configuration fields
  std::string map;                     ///< map file (empty: the configuration's)
  std::string repr;                    ///< representation (empty: the configuration's)
  std::string method;                  ///< method (empty: the configuration's; train: also sitsa)
  std::vector<std::string> sets;       ///< PATH=VALUE assignments
  std::vector<std::string> ablations;  ///< named ablations (lab::applyAblation)
  long long seed = -1;                 ///< seed of the run (-1: the configuration's)
  int episodes = -1;                   ///< training episodes (-1: the configuration's)
  bool helpConfig = false;             ///< list every configuration field and exit

  /// Registers the flags on `cmd`.
  void add(CLI::App* cmd);
  /// The configuration; fails naming the file or flag on bad values.
  lab::TrainConfig build() const;
};

/// Checkpoints of single runs and their resumption (docs/training.md, "Interrupted runs").
struct CheckpointRequest {
  std::string resume;     ///< run folder to continue (empty: a new run)
  int every = -1;         ///< episodes between checkpoints (0: by time only; -1: not given)
  double minutes = -1.0;  ///< minutes between checkpoints (0: by episodes only; -1: not given)
  /// True iff a checkpoint flag was given.
  bool given() const { return every >= 0 || minutes >= 0.0; }
};

/// `train`: one run or several seeds into a run folder.
struct TrainRequest {
  ConfigRequest config;
  std::string out;  ///< run folder (empty: runs/<repr>-<seed>)
  int runs = 1;     ///< seeds seed, seed+1, ... (1: a single run)
  int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  bool quiet = false;  ///< print nothing but errors
  bool force = false;  ///< replace an existing run folder
  std::string init;    ///< "apsst": seed the agent from `from`'s structure policy
  std::string from;    ///< earlier run for init apsst or method sitsa
  CheckpointRequest checkpoint;
};

/// `eval`: greedy evaluation of a run folder's table (also on another map).
struct EvalRequest {
  std::string run;      ///< run folder
  std::string map;      ///< map to evaluate on (empty: the run's own copy)
  int starts = 0;       ///< test starts (0: the run's)
  long long seed = -1;  ///< seed of the test starts (-1: the run's)
  bool json = false;    ///< print JSON
  bool quiet = false;   ///< print nothing but errors
  std::string trace;    ///< CSV file of every greedy decision (empty: none)
};

/// Size, output file and style shared by the picture commands.
struct PictureRequest {
  std::string size = "1280x720";  ///< WIDTHxHEIGHT in pixels
  std::string out;                ///< file to write
  float scale = 1.0f;             ///< UI scale of lines and text
  bool quiet = false;             ///< print nothing on success
};

/// `render`: the views of a map (and run) as a PNG picture.
struct RenderRequest {
  PictureRequest picture;
  std::string map;               ///< map file (empty: the run's, else the default)
  std::string run;               ///< run folder with the learned agent (empty: none)
  std::string pose;              ///< robot pose X,Y,THETA (metres, metres, degrees)
  std::string views = "map";     ///< comma-separated views
  std::string heading = "best";  ///< Q field heading in degrees, or best
  uint64_t seed = 1;             ///< sensor noise seed (grid views: of the learner)
  bool seedGiven = false;        ///< `seed` replaces the run's
  GridOptions grid;              ///< grid world views
};

/// `plot`: learning curves of run folders as a PNG picture.
struct PlotRequest {
  PictureRequest picture;
  std::vector<std::string> runs;   ///< run or experiment folders
  std::string metric = "success";  ///< success, collision, steps or return
  std::string title;               ///< plot title (empty: the metric)
};

/// `video`: greedy episodes of a run (or two runs learning, or a grid world) as H.264 MP4.
struct VideoRequest {
  PictureRequest picture;
  std::string run;  ///< run folder with the learned agent
  std::string map;  ///< map to run on (empty: the run's)
  std::string views = "map,robot,perception,rlpr";
  std::string heading = "best";
  int episodes = 1;           ///< greedy episodes (grid views, --versus: learning episodes)
  int firstStart = 0;         ///< index of the first test start
  int fps = 30;               ///< frames per second
  int framesPerAction = 4;    ///< frames per action, motion interpolated
  double titleSeconds = 1.0;  ///< title card before each episode, seconds
  int maxSteps = 0;           ///< cut each episode after N actions (0: no cut)
  int actionsPerFrame = 1;    ///< fast forward: a frame every K actions
  bool goalOnly = false;      ///< only test starts whose evaluated greedy episode succeeds
  double fit = 0.0;           ///< play faster to last at most this many seconds (0: off)
  uint64_t seed = 1;          ///< motion noise seed
  bool seedGiven = false;     ///< `seed` replaces the run's
  GridOptions grid;
  std::string framePer = "update";  ///< grid views: a picture per update or per episode
  bool episodesGiven = false;       ///< `episodes` was given
  bool framesGiven = false;         ///< `framesPerAction` was given
  std::string versus;               ///< a second run folder: the two learning side by side
  double seconds = 30.0;            ///< ... in this many seconds of video
};

/// `demo`: train le-RLPR (TSTC) on a map, then curves, pictures and a video of it.
struct DemoRequest {
  std::string map;                ///< map file (empty: the default office)
  std::string out = "runs/demo";  ///< output folder
  int episodes = -1;              ///< training episodes (-1: the configuration's)
  int videoEpisodes = 3;          ///< greedy episodes in the video, 1..100
  long long seed = 1;             ///< seed of the training run
};

/// Runs `train` (fails, exiting, on errors).
void runTrain(const TrainRequest& request);
/// Runs `eval`.
void runEval(const EvalRequest& request);
/// Runs `render`.
void runRender(const RenderRequest& request);
/// Runs `plot`.
void runPlot(const PlotRequest& request);
/// Runs `video`.
void runVideo(const VideoRequest& request);
/// Runs `demo`: the headless main job.
void runDemo(const DemoRequest& request);

}  // namespace cli
