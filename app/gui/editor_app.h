// The editor and live view: one ImGui frame per call of frame(), drawn into whichever GL
// context and framebuffer are current, so the GLFW window and the headless tests run the very
// same application. EditorApp coordinates: it owns the document and the editor's state, the
// live runs (LiveRuns), the files (MapFiles), the map panes (MapPane) and the panels, and hands
// the panels a PanelContext and the tools a ToolContext.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "app/gui/background_image.h"
#include "app/gui/document.h"
#include "app/gui/file_browser.h"
#include "app/gui/grid_live.h"
#include "app/gui/imgui_layer.h"
#include "app/gui/input_state.h"
#include "app/gui/lecture.h"
#include "app/gui/live_plots.h"
#include "app/gui/live_run.h"
#include "app/gui/map_files.h"
#include "app/gui/map_pane.h"
#include "app/gui/panel_context.h"
#include "app/gui/panels.h"
#include "app/gui/tool.h"
#include "app/lab/config.h"
#include "app/lab/video_export.h"
#include "app/lab/views/frame.h"
#include "engine/map/map_check.h"
#include "engine/render/render_target.h"

namespace gui {

/// Start-up settings of the editor.
struct EditorConfig {
  std::string mapPath;                 ///< map to open ("" = a new, untitled map)
  std::string configDir;               ///< recent files live here ("" = defaultConfigDir())
  std::string captureDir = "runs/captures"; ///< screenshots and videos
  float uiScale = 1.0f;                ///< fonts, widgets and view line widths
  std::string preset;                  ///< a classroom preset to apply at start ("" = none)
  std::string panel;                   ///< side panel at start: live, observation, problems, views
  bool train = false;                  ///< start live training at once
  bool lecture = false;                ///< start in lecture mode
  LectureConfig lectureMode;
  int speed = 0;                       ///< actions per frame (0 = as fast as possible)
  lab::TrainConfig training;           ///< representation, method, seed … of the live view
  /// The second representation of the side-by-side view.
  rl::ObserverKind compareRepr = rl::ObserverKind::kMetric;
  lab::MethodChoice compareMethod;  ///< its method (unset: auto)
  LiveConfig live;
  lab::VideoExportConfig video;        ///< videos of greedy episodes (views and style: the window's)
  LivePlotsConfig plots;
  ImGuiLayerConfig imgui;
  ViewportConfig viewport;
  double problemMarkerPx = 9.0;        ///< radius of the red problem markers, pixels
  double noticeSeconds = 6.0;          ///< how long a notice stays in the status bar
  double fastRedrawHz = 30.0;          ///< map redraws per second while training at full speed
  AutosaveConfig autosave;             ///< autosave of the open map (in configDir/autosave)
  /// Maps in this folder are never overwritten: Save asks for another file ("" = the installed
  /// data folder, when the program runs from an installation).
  std::string readOnlyDir;
};

/// The panels of the right-hand side.
enum class SidePanel { kLive, kObservation, kProblems, kViews };

/// The application.
class EditorApp : public EditorCommands {
 public:
  explicit EditorApp(const EditorConfig& config = {});
  ~EditorApp() override;
  EditorApp(const EditorApp&) = delete;
  EditorApp& operator=(const EditorApp&) = delete;

  /// Creates ImGui, the renderers and opens the configured map and preset; needs a current
  /// GL 3.3 core context. False with a message on failure (a map or preset that cannot start
  /// is an alert in the window instead).
  bool init(std::string& error);
  /// Runs one frame: input, UI, training snapshots, rendering into the bound framebuffer.
  void frame(const InputState& input);

  /// Window title: "rlpr-lab — office.json" with " *" while there are unsaved edits.
  std::string title() const;
  /// The user (or window manager) wants to quit: asks about unsaved edits first.
  void requestQuit() override { files_.guard(Pending::kQuit); }
  /// True once quitting is confirmed.
  bool quitConfirmed() const { return files_.quitConfirmed(); }

  /// Opens a map without asking about unsaved edits (automation); false with a message.
  bool openMap(const std::string& path, std::string& error) { return files_.open(path, error); }
  /// The open document.
  Document& document() { return doc_; }
  /// The selection.
  const Selection& selection() const { return selection_; }
  /// The active tool.
  ToolKind tool() const override { return toolKind_; }
  /// Switches tools (the current one abandons its edit).
  void setTool(ToolKind kind) override;
  /// Tool settings (colour, door width, snapping).
  ToolSettings& toolSettings() { return settings_; }
  /// The views shown.
  lab::views::ViewSet& views() { return views_; }
  /// The camera of the map viewport (world metres to framebuffer pixels of viewport 0).
  const engine::Camera& camera() const { return panes_[0].camera(); }
  /// Map viewport 0 or 1 (its renderers and how often it drew each layer).
  const MapViewport& viewport(int i = 0) const { return panes_[static_cast<size_t>(i)].viewport(); }
  /// Where a world point appears in the window (screen coordinates), viewport 0 or 1.
  Vec2 worldToWindow(const Vec2& world, int viewport = 0) const;
  /// The rectangle (window coordinates) of a named widget drawn last frame (e.g. "Train").
  bool itemRect(const std::string& name, Vec2& min, Vec2& max) const {
    return items_.find(name, min, max);
  }
  /// Problems of the current map (engine::checkMap), refreshed after every edit.
  const std::vector<engine::MapProblem>& problems() const { return problems_.problems; }

  /// Starts the live view (trainer) if it is not running yet.
  void startLive() override;
  /// The trainer of the primary (0) or the compared (1) run, or nullptr.
  LiveTrainer* trainer(int i = 0) { return live_.run(i).trainer(); }
  /// The last snapshot of run i.
  const LiveSnapshot& live(int i = 0) const { return live_.run(i).snapshot(); }
  /// The grid world run (active while a grid preset is on).
  GridLive& grid() { return grid_; }
  /// The live runs (their speed, slow motion, running).
  LiveRuns& liveRuns() { return live_; }
  /// Run i of the live view.
  const LiveRun& liveRun(int i) const { return live_.run(i); }
  /// Live runs asked for: 2 while comparing side by side, else 1.
  int liveRunCount() const { return live_.comparing() ? 2 : 1; }
  /// Finished episodes of run i (the plots' data).
  const std::vector<lab::EpisodeRecord>& episodes(int i = 0) const {
    return live_.run(i).episodes();
  }
  /// Side-by-side comparison of a second representation on/off.
  void setCompare(bool on) override { live_.setCompare(on, doc_); }
  /// Applies a classroom preset by name (see presets.h); false with a message if unknown or
  /// if its map does not open.
  bool applyPreset(const std::string& name, std::string& error);
  /// Sets the UI scale (fonts, widgets, view lines).
  void setUiScale(float scale) override;
  /// Lecture mode on or off: its UI scale and theme, the map with one panel, its keys; off
  /// restores the scale and theme it replaced.
  void setLecture(bool on) override;
  /// True in lecture mode.
  bool lecture() const override { return lecture_; }
  /// Body text height in framebuffer pixels (the UI scale times the framebuffer scale).
  float bodyTextPixels() const { return imgui_.fontPx() * pixelScale_; }
  /// The UI's colour theme.
  UiTheme theme() const { return imgui_.theme(); }
  /// Saves a screenshot of the whole window (after ImGui) at the end of the next frame.
  void requestScreenshot(const std::string& path) override;
  /// The last screenshot written ("" if none).
  const std::string& lastScreenshot() const { return lastScreenshot_; }
  /// The files: recent files, autosave, dialogs.
  const MapFiles& files() const { return files_; }
  /// The file dialog (automation: FileBrowser::choose confirms a path).
  FileBrowser& fileBrowser() { return files_.browser(); }
  /// The background image.
  const BackgroundImage& background() const { return background_; }
  /// The latest notice (also shown in the status bar for a while).
  const std::string& notice() const { return notice_; }
  /// What could not start (a map, a preset), shown in the window until dismissed.
  const std::vector<std::string>& alerts() const { return alerts_; }

 private:
  // EditorCommands of the panels (editor_app.cpp, editor_live.cpp).
  const Tool& activeTool() const override { return *tools_[static_cast<size_t>(toolKind_)]; }
  void toolOptions() override;
  void fitMap() override { panes_[0].requestFit(); }
  void lookAt(const Vec2& world) override { panes_[0].camera().setCenter(world); }
  void stopLive() override { live_.stop(); }
  float uiScale() const override { return imgui_.scale(); }
  void recordVideo() override;
  void notify(const std::string& text) override;

  // editor_app.cpp: the frame, the layout, keys, status bar and alerts.
  void openConfigured();
  void layout();
  void lectureLayout();
  void drawSidePanel(const Vec2& pos, const Vec2& size);
  void drawStatusBar(const Vec2& pos, const Vec2& size);
  void drawAlerts(const Vec2& pos, const Vec2& size);
  void shortcuts(const InputState& input);
  void driveKeys();
  void alert(const std::string& text);
  void showPanel(SidePanel panel);
  PanelContext panelContext();
  ToolContext toolContext();
  void takeScreenshot();
  void syncGrid();
  // editor_panes.cpp: the map panes.
  void drawPanes(const Vec2& pos, const Vec2& size);
  void drawPane(int index, float width, float height);
  PaneScene paneScene(int index) const;

  EditorConfig config_;
  ImGuiLayer imgui_;
  lab::views::ViewStyle style_;  // the views' style in the window (its scale: the UI scale)
  lab::views::FrameConfig frameConfig_;

  // What is edited and shown.
  Document doc_;
  Selection selection_;
  ToolSettings settings_;
  lab::views::ViewSet views_;
  bool showProblems_ = true;  // red markers on the map
  BackgroundImage background_;
  ProblemList problems_;
  LiveRuns live_;
  GridLive grid_;
  uint64_t gridRevision_ = 0;  // the document revision the grid world was read from
  MapFiles files_;
  std::array<std::unique_ptr<Tool>, kToolCount> tools_;
  ToolKind toolKind_ = ToolKind::kSelect;
  std::string toolStatus_;

  // How it is shown.
  std::array<MapPane, 2> panes_;
  MenuBar menu_;
  ToolsPanel toolsPanel_;
  LivePanel livePanel_;
  ObservationPanel observationPanel_;
  ProblemsPanel problemsPanel_;
  ViewsPanel viewsPanel_;
  LecturePanel lecturePanel_;
  bool lecture_ = false;
  float scaleBeforeLecture_ = 1.0f;
  std::string presetTitle_;  // of the preset applied last ("" = none)
  SidePanel panel_ = SidePanel::kLive;
  bool selectPanel_ = false;  // make panel_ the visible tab next frame
  Vec2 hoverWorld_ = Vec2::Zero();
  bool hoverValid_ = false;
  ItemRects items_;
  std::string notice_;
  double noticeTime_ = -1e9;
  std::vector<std::string> alerts_;

  // The frame and the screenshot asked for.
  engine::RenderTarget target_;  // the framebuffer bound when frame() began
  float pixelScale_ = 1.0f;
  double time_ = 0.0;
  std::string screenshotPath_;  // "" = a new name in the capture folder
  bool screenshotPending_ = false;
  std::string lastScreenshot_;
};

}  // namespace gui
