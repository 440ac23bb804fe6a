// The editor's panels, each drawn from a PanelContext: the menu bar, the tools panel on the
// left and the tabs of the side panel on the right (live view, observation, problems, views).
#pragma once

#include <string>

#include "app/gui/live_plots.h"
#include "app/gui/panel_context.h"
#include "engine/render/render_target.h"

namespace gui {

/// The main menu bar: File, Edit, View, Train, Presets.
class MenuBar {
 public:
  /// Draws the bar and runs the chosen commands.
  void draw(PanelContext& ctx);

 private:
  void fileMenu(PanelContext& ctx);
  void importMenu(PanelContext& ctx);
  void exportMenu(PanelContext& ctx);
  void editMenu(PanelContext& ctx);
  void viewMenu(PanelContext& ctx);
  void trainMenu(PanelContext& ctx);
  void presetsMenu(PanelContext& ctx);
};

/// The tools panel: tool buttons, the active tool's options, the palette, snapping, the
/// background image and the map's counts.
class ToolsPanel {
 public:
  /// Draws the panel at `pos` with `size` (screen coordinates).
  void draw(PanelContext& ctx, const Vec2& pos, const Vec2& size);

 private:
  void toolButtons(PanelContext& ctx);
  void palette(PanelContext& ctx);
  void snapping(PanelContext& ctx);
  void background(PanelContext& ctx);
  void counts(PanelContext& ctx);

  bool wallsColored_ = false;  // new walls take the chosen palette colour
};

/// The live panel: training controls, speed, each run's representation and learner, the
/// runs' statistics and their learning curves.
class LivePanel {
 public:
  explicit LivePanel(const LivePlotsConfig& plots = {});
  /// Creates the plots' renderer (needs the GUI's GL context).
  bool init(std::string& error) { return plots_.init(error); }
  /// Draws the panel's contents.
  void draw(PanelContext& ctx);
  /// Copies the plots into `target` (before ImGui draws, see LivePlots::blit).
  void blit(const engine::RenderTarget& target) { plots_.blit(target); }

 private:
  void controls(PanelContext& ctx);
  void speed(PanelContext& ctx);
  void choices(PanelContext& ctx);
  void statistics(PanelContext& ctx);
  void gridControls(PanelContext& ctx);

  LivePlots plots_;
};

/// The observation panel: the current observation of each run explained (colour views, RLPR
/// bits with their regions, Q-values and the chosen action).
class ObservationPanel {
 public:
  /// Draws the panel's contents.
  void draw(PanelContext& ctx);
};

/// The name of an action as the panels write it ("forward", "turn left", "turn right", "—").
const char* actionName(int action);

/// Explains a snapshot's observation ψ (its scene's colour views, RLPR bits, the Q-values and
/// the greedy action) with ImGui widgets; `compact` lists the RLPR regions with a wall in one
/// line instead of a row per region.
void explainObservation(const LiveSnapshot& s, const engine::Map& map,
                        const lab::views::ViewStyle& style, bool compact);

/// The problems panel: the map's problems; a click shows one on the map.
class ProblemsPanel {
 public:
  /// Draws the panel's contents.
  void draw(PanelContext& ctx);
};

/// The views panel: which views the map shows, the Q field's sampling, the UI scale and the
/// comparison.
class ViewsPanel {
 public:
  /// Draws the panel's contents.
  void draw(PanelContext& ctx);
};

}  // namespace gui
