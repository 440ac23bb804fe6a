// Videos of greedy episodes (framed in simulation time, docs/architecture.md): from the session's
// test starts, each episode after a title card, a fixed number of frames per action with the motion
// interpolated between the poses (or a frame every few actions), and the outcome held at the end;
// H.264 via VideoEncoder. Each episode is the one Session::evaluate scores for its test start.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "app/lab/session.h"
#include "app/lab/views/frame.h"
#include "app/lab/views/qfield.h"
#include "engine/video/video_encoder.h"

namespace lab {

/// What a video shows and how it is timed (our choices).
struct VideoExportConfig {
  int episodes = 1;            ///< greedy episodes, from test starts firstStart, firstStart+1, …
  int firstStart = 0;          ///< index of the first test start used
  int fps = 30;                ///< frames per second of the file
  int framesPerAction = 4;     ///< frames per action (simulation time, not wall time)
  double titleSeconds = 1.0;   ///< title card before each episode
  double resultSeconds = 1.0;  ///< the last frame held with the outcome after each episode
  int maxActions = 0;          ///< cut each episode after this many actions (0: never)
  int actionsPerFrame = 1;     ///< > 1: one frame every this many actions (framesPerAction 1)
  bool goalOnly = false;       ///< only test starts whose greedy episode reaches the goal
  double fitSeconds = 0.0;     ///< > 0: play faster (fewer frames per action, then a frame every
                               ///< few actions) until the whole video lasts at most this long
  int width = 1280;            ///< frame width, pixels (even)
  int height = 720;            ///< frame height, pixels (even)
  views::ViewSet views = {true, true, true, true, false, false, true};
  views::ViewStyle style;
  views::FrameConfig frame;
  views::QFieldConfig field;  ///< the Q field of the q / decision views
  engine::VideoOptions video;
};

/// One episode of the video.
struct VideoEpisode {
  int start = 0;  ///< index into the session's test starts
  engine::Pose startPose;
  int actions = 0;
  bool success = false;
  bool collision = false;
  bool timeout = false;
  bool cut = false;  ///< stopped by maxActions while still running
};

/// What exportVideo wrote.
struct VideoExportResult {
  int frames = 0;        ///< frames in the file
  int titleFrames = 0;   ///< frames of one title card
  int resultFrames = 0;  ///< frames of one outcome hold
  std::vector<VideoEpisode> episodes;
  int framesPerAction = 1;  ///< frames per action used (after fitSeconds)
  int actionsPerFrame = 1;  ///< actions per frame used (after fitSeconds)
  int startsTried = 0;      ///< test starts simulated to find the goal-reaching ones
  double seconds = 0.0;     ///< wall time of the export
};

/// Title-card frames of a config (round(titleSeconds * fps), at least 1 if titleSeconds > 0).
int titleFrameCount(const VideoExportConfig& config);
/// Outcome-hold frames of a config (round(resultSeconds * fps)).
int resultFrameCount(const VideoExportConfig& config);

/// The lines of the card shown after episode `index` (0-based): the outcome and its length,
/// for a cut episode that it was still running and the cut.
std::vector<std::string> outcomeCard(const VideoEpisode& episode, int index,
                                     const VideoExportConfig& config);

/// The largest maxActions with which config.episodes episodes fit into `seconds` of video (title
/// cards and outcome holds included); 0 if not even one action per episode fits.
int maxActionsWithin(const VideoExportConfig& config, double seconds);

/// Frames of the motion of an episode of `actions` actions (cards not included): framesPerAction
/// per action, or with actionsPerFrame k > 1 one per k actions and one after the last.
int motionFrameCount(int actions, int framesPerAction, int actionsPerFrame);

/// The playback speed with which episodes of these lengths fit into `seconds` of video (cards
/// included): the config's framesPerAction if they fit, else the most frames per action that
/// fit, else 1 frame every k actions with the smallest k that fits. False if not even one frame
/// per episode fits.
bool fitPlayback(const VideoExportConfig& config, const std::vector<int>& actions, double seconds,
                 int& framesPerAction, int& actionsPerFrame);

/// Called after each episode with its record (for progress output).
using VideoProgressFn = std::function<void(const VideoEpisode&)>;

/// Runs config.episodes greedy episodes of the session (no learning; test starts firstStart, …,
/// or with goalOnly the first ones from firstStart on whose episode reaches the goal, tried
/// without rendering first) and writes them to path (atomically: a temporary file renamed into
/// place). False with a message on failure, among them no test start reaching the goal.
bool exportVideo(Session& session, const VideoExportConfig& config, const std::string& path,
                 VideoExportResult& result, std::string& error,
                 const VideoProgressFn& progress = {});

}  // namespace lab
