// Recorded comparisons: two runs learning side by side in one video, for a slide. Each run is
// trained again from its configuration (a run folder's config.json and map copy: the same seed,
// map and configuration give the same learning episodes as `train`, evaluation aside); every
// frame covers the next few learning episodes of both and shows each run's map with the path
// of its latest episode, and under both their success curves growing over a fixed axis, so
// "10 000 episodes in 30 s" plays as one growing picture.
#pragma once

#include <array>
#include <functional>
#include <string>
#include <vector>

#include "app/lab/config.h"
#include "app/lab/session.h"
#include "app/lab/views/frame.h"
#include "app/lab/views/plot_data.h"
#include "engine/map/map.h"
#include "engine/video/video_encoder.h"

namespace lab {

/// One side of the comparison.
struct CompareSide {
  std::string label;  ///< caption over its map ("": "REPR · METHOD" of its session, and
                      ///< ", from a learned table" with a start table)
  TrainConfig config;
  engine::Map map;
  /// The run's own learning episodes (a run folder's episodes.csv; empty: none): the replay
  /// must repeat them, else the export fails naming `expectedSource` and the first episode
  /// that differs (a run that began from a learned agent, or another version, cannot replay).
  std::vector<EpisodeRecord> expected;
  std::string expectedSource;
  /// The table the run began from (a run folder's start.bin; empty: an empty table).
  std::string startTable;
};

/// What the video shows and how it is timed (our choices).
struct CompareVideoConfig {
  int episodes = 0;          ///< learning episodes of each run (0: the larger of their own)
  double seconds = 30.0;     ///< the learning part of the video, seconds (≥ one frame)
  double holdSeconds = 2.0;  ///< the last frame held, seconds
  int fps = 30;              ///< frames per second of the file
  int width = 1920;          ///< frame width, pixels (even)
  int height = 1080;         ///< frame height, pixels (even)
  double curveShare = 0.36;  ///< share of the height under the maps for the success curves
  int window = 100;          ///< moving average of the success curves, episodes
  views::ViewStyle style;
  views::FrameConfig frame;
  engine::VideoOptions video;
};

/// What exportCompareVideo wrote.
struct CompareVideoResult {
  int frames = 0;                     ///< frames in the file (learning frames + the hold)
  int learningFrames = 0;             ///< frames while the runs learn
  int episodes = 0;                   ///< learning episodes of each run
  double episodesPerFrame = 0.0;      ///< learning episodes between two frames (on average)
  std::array<std::string, 2> labels;  ///< the captions used
  std::array<std::vector<EpisodeRecord>, 2> records;  ///< every learning episode of each run
  std::array<double, 2> finalSuccess{};  ///< success rate over the last `window` episodes
  double seconds = 0.0;                  ///< wall time of the export
};

/// Called after every learning frame with the episodes done so far.
using CompareProgressFn = std::function<void(int episodes, const CompareVideoResult&)>;

/// Trains both sides (from an empty table or their start table) and writes the side-by-side video to `path` (atomically).
/// False with a message on failure (a side that cannot start names its label).
bool exportCompareVideo(const std::array<CompareSide, 2>& sides, const CompareVideoConfig& config,
                        const std::string& path, CompareVideoResult& result, std::string& error,
                        const CompareProgressFn& progress = {});

/// The success curve of `records` as the video draws it: the moving average over `window`
/// episodes at every `step`-th episode (and the last one).
views::Series successCurve(const std::vector<EpisodeRecord>& records, int window, int step,
                           const std::string& label);

}  // namespace lab
