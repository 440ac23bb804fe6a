// Lecture mode: the editor for a lecture hall. Text large enough to read at 10 m from a 1080p
// projector, the high-contrast theme, the map and one panel, and keyboard control only (space
// pauses, → steps one action, + / − walk a speed ladder down to slow motion, 1-9 apply the
// presets, Esc leaves). Its UI scale and theme are applied by EditorApp::setLecture through the
// ImGui layer, where the editor's own scale and theme live too.
#pragma once

#include <string>
#include <vector>

#include "app/gui/live_plots.h"
#include "app/gui/panel_context.h"
#include "engine/render/render_target.h"

struct ImFont;

namespace gui {

class GridLive;

/// Lecture mode settings (our choices).
struct LectureConfig {
  /// UI scale: 16 px × 1.875 = 30 px body text, above the 28 px a 1080p projector needs for
  /// text read at 10 m.
  float uiScale = 1.875f;
  float panelShare = 0.34f;  ///< width share of the one panel beside the map
};

/// One step of lecture mode's speed ladder.
struct LectureSpeed {
  const char* name;     ///< as shown ("slow motion", "10 actions / frame", …)
  bool slow;            ///< slow motion (LiveRuns::setSlowMotion)
  int actionsPerFrame;  ///< else actions per frame (0 = as fast as possible)
};

/// The speed ladder, slowest first; the last step is "as fast as possible".
const std::vector<LectureSpeed>& lectureSpeeds();

/// The ladder step the live runs are at (a speed between two steps: the faster one).
int lectureSpeedIndex(const LiveRuns& live);

/// Puts the live runs at ladder step `index` (clamped to the ladder).
void setLectureSpeed(LiveRuns& live, int index);

/// The key legend of lecture mode, one line.
const char* lectureKeyHelp();

/// Lecture mode's keys, once per frame: space, →, + / − (also the typed characters '+' and
/// '-', whatever the keyboard layout), 1-9 and Esc; with the grid world on, space plays it,
/// → takes one update (Shift+→ one episode) and + / − double or halve its play speed.
void lectureKeys(PanelContext& ctx, const std::vector<unsigned>& typed);

/// The one panel of lecture mode: the preset's title, whether and how fast it learns, each
/// run's episode and success rate, and either the last stepped action explained (slow motion,
/// →), the observation (an inspected pose) or the success curves.
class LecturePanel {
 public:
  explicit LecturePanel(const LivePlotsConfig& plots = {});
  /// Creates the plots' renderer (needs the GUI's GL context).
  bool init(std::string& error) { return plots_.init(error); }
  /// Draws the panel's contents; `title` heads it, in `bold` (or the body font if null).
  void draw(PanelContext& ctx, const std::string& title, ImFont* bold);
  /// Copies the plots into `target` (before ImGui draws).
  void blit(const engine::RenderTarget& target) { plots_.blit(target); }

 private:
  void runs(PanelContext& ctx);
  void grid(const GridLive& grid);
  void decision(PanelContext& ctx, const LiveSnapshot& s);

  LivePlots plots_;
};

/// True if run `run`'s latest action was a stepped one that the map and the panel explain
/// (slow motion or →): the snapshot's decision is that of its newest action.
bool showsDecision(const LiveRun& run);

}  // namespace gui
