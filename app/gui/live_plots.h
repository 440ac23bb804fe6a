// Live learning curves of the running sessions, drawn by the lab plot view (the same pictures
// the headless `plot` output shows) into a texture shown in the side panel: success rate,
// steps and return per episode as moving averages, and the distinct observations seen.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "app/lab/session.h"
#include "app/lab/views/plot_data.h"
#include "app/lab/views/view_common.h"
#include "engine/render/renderer.h"

namespace gui {

/// Plot settings (our choices).
struct LivePlotsConfig {
  int window = 100;          ///< moving-average window, episodes
  int maxPoints = 300;       ///< points per curve (longer histories are binned)
  double refreshSeconds = 0.25;  ///< redraw at most this often while data arrives
};

/// One run's episodes and its label.
struct PlotRun {
  const std::vector<lab::EpisodeRecord>* episodes = nullptr;
  std::string label;
};

/// The four curves of some runs, as plot-view plots.
std::vector<lab::views::Plot> livePlots(const std::vector<PlotRun>& runs,
                                        const LivePlotsConfig& config);

/// Draws the live plots into a texture and shows it as an ImGui image.
class LivePlots {
 public:
  explicit LivePlots(const LivePlotsConfig& config = {});
  ~LivePlots();
  /// Creates the renderer (needs the GUI's GL context).
  bool init(std::string& error);
  /// Shows the plots `width` wide (screen coordinates), redrawing when the data changed and
  /// the refresh interval passed; `now` is the GUI's clock in seconds.
  void show(const std::vector<PlotRun>& runs, float width, float pixelScale,
            const lab::views::ViewStyle& style, double now);

 private:
  LivePlotsConfig config_;
  std::unique_ptr<engine::Renderer> renderer_;
  size_t drawnEpisodes_ = static_cast<size_t>(-1);
  int drawnWidth_ = 0;
  double drawnAt_ = -1e9;
  float height_ = 0.0f;
};

}  // namespace gui
