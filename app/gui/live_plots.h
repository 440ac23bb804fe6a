// Live learning curves of the running sessions, drawn by the lab plot view (the same pictures
// the headless `plot` output shows) into a texture copied into the side panel: success rate,
// steps and return per episode as moving averages, and the distinct observations seen.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "app/lab/session.h"
#include "app/lab/views/plot_data.h"
#include "app/lab/views/view_common.h"
#include "engine/render/render_target.h"
#include "engine/render/renderer.h"

namespace gui {

/// Plot settings (our choices).
struct LivePlotsConfig {
  int window = 100;          ///< moving-average window, episodes
  int maxPoints = 300;       ///< points per curve (longer histories are binned)
  double refreshSeconds = 0.25;  ///< redraw at most this often while data arrives
  int curves = 4;        ///< plots shown, from the first: success, steps, return, observations
  float aspect = 0.62f;  ///< height of one plot over its width
  /// Plot text relative to the UI scale (the panel is narrow: smaller than the map's text, so
  /// that tick labels do not collide).
  float textScale = 0.72f;
};

/// One run's episodes and its label.
struct PlotRun {
  const std::vector<lab::EpisodeRecord>* episodes = nullptr;
  std::string label;
};

/// Share of successful episodes among the last n of h, in [0, 1] (0 for no episodes).
double recentSuccess(const std::vector<lab::EpisodeRecord>& h, size_t n);

/// The four curves of some runs, as plot-view plots.
std::vector<lab::views::Plot> livePlots(const std::vector<PlotRun>& runs,
                                        const LivePlotsConfig& config);

/// Draws the live plots into a texture and copies it into the side panel: a blit under the
/// ImGui layer, cheaper on llvmpipe than ImGui's blended textured quad of the same size.
class LivePlots {
 public:
  explicit LivePlots(const LivePlotsConfig& config = {});
  ~LivePlots();
  /// Creates the renderer (needs the GUI's GL context).
  bool init(std::string& error);
  /// Places the plots `width` wide (screen coordinates) in the current ImGui window,
  /// redrawing them when the data changed and the refresh interval passed; `now` is the GUI's
  /// clock in seconds. blit() then copies them in.
  void show(const std::vector<PlotRun>& runs, float width, float pixelScale,
            const lab::views::ViewStyle& style, double now);
  /// Copies the plots placed by this frame's show() into `target`, clipped to the visible part
  /// of their window; nothing if show() was not called. Call before ImGui draws, so popups
  /// stay on top.
  void blit(const engine::RenderTarget& target);

 private:
  LivePlotsConfig config_;
  std::unique_ptr<engine::Renderer> renderer_;
  size_t drawnEpisodes_ = static_cast<size_t>(-1);
  int drawnWidth_ = 0;
  double drawnAt_ = -1e9;
  float height_ = 0.0f;
  bool placed_ = false;     // show() placed the plots this frame
  float rect_[4] = {};      // where (x0, y0, x1, y1, screen coordinates)
  float clip_[4] = {};      // the visible part of the window there
  float pixelScale_ = 1.0f;
};

}  // namespace gui
