// What the editor's panels work on, as tools work on a ToolContext: the shared state by
// reference, the editor's commands that touch more than one part of it, and the rectangles of
// named widgets (for tests and automation).
#pragma once

#include <map>
#include <string>
#include <utility>

#include "app/gui/background_image.h"
#include "app/gui/document.h"
#include "app/gui/live_run.h"
#include "app/gui/map_edit.h"
#include "app/gui/tool.h"
#include "app/lab/views/frame.h"
#include "engine/map/map_check.h"

namespace gui {

class GridLive;
class MapFiles;

/// The rectangles (window coordinates) of named widgets drawn this frame.
class ItemRects {
 public:
  /// Records ImGui's last item under `name`.
  void remember(const std::string& name);
  /// Records a rectangle under `name`.
  void set(const std::string& name, const Vec2& min, const Vec2& max) { rects_[name] = {min, max}; }
  /// The rectangle of `name`; false if it was not drawn.
  bool find(const std::string& name, Vec2& min, Vec2& max) const;
  /// Forgets all (at the start of a frame).
  void clear() { rects_.clear(); }

 private:
  std::map<std::string, std::pair<Vec2, Vec2>> rects_;
};

/// The map's problems (engine::checkMap), refreshed after every edit, and the one in focus.
struct ProblemList {
  std::vector<engine::MapProblem> problems;
  uint64_t revision = 0;  ///< document revision they were found in
  int focus = -1;         ///< index of the problem shown on the map (-1: none)

  /// Checks the map again if the document changed (not while an edit is previewed) and keeps
  /// the selection and the focus valid.
  void update(const Document& doc, Selection& selection);
};

/// Commands of the editor that panels give and that involve more than one of its parts.
class EditorCommands {
 public:
  virtual ~EditorCommands() = default;
  /// The active tool.
  virtual const Tool& activeTool() const = 0;
  /// The active tool's kind.
  virtual ToolKind tool() const = 0;
  /// Switches tools (the current one abandons its edit).
  virtual void setTool(ToolKind kind) = 0;
  /// Draws the active tool's options (ImGui widgets).
  virtual void toolOptions() = 0;
  /// Fits the whole map into the view.
  virtual void fitMap() = 0;
  /// Centres the view on a world point, metres.
  virtual void lookAt(const Vec2& world) = 0;
  /// Starts the live view if it is not running.
  virtual void startLive() = 0;
  /// Stops the live view.
  virtual void stopLive() = 0;
  /// Side-by-side comparison on or off.
  virtual void setCompare(bool on) = 0;
  /// The UI scale (fonts, widgets, view lines).
  virtual float uiScale() const = 0;
  /// Sets the UI scale.
  virtual void setUiScale(float scale) = 0;
  /// A screenshot of the window at the end of the frame ("" = a new name in the captures).
  virtual void requestScreenshot(const std::string& path) = 0;
  /// A video of a greedy episode of the primary run into the captures.
  virtual void recordVideo() = 0;
  /// Lecture mode on or off (its UI scale, theme and layout).
  virtual void setLecture(bool on) = 0;
  /// True in lecture mode.
  virtual bool lecture() const = 0;
  /// Quits (asking about unsaved edits first).
  virtual void requestQuit() = 0;
  /// Shows a notice in the status bar.
  virtual void notify(const std::string& text) = 0;
};

/// Everything a panel may read and change this frame.
struct PanelContext {
  Document& doc;
  Selection& selection;
  ToolSettings& settings;
  lab::views::ViewSet& views;
  bool& showProblems;  ///< problem markers on the map
  ProblemList& problems;
  LiveRuns& live;
  MapFiles& files;
  BackgroundImage& background;
  const lab::views::ViewStyle& style;
  const LiveConfig& liveConfig;
  EditorCommands& editor;
  ItemRects& items;
  float pixelScale = 1.0f;  ///< framebuffer pixels per screen coordinate
  double time = 0.0;        ///< the editor's clock, seconds
  GridLive* grid = nullptr;  ///< the grid world run (active() while a grid preset is on)
};

/// Deletes the selected elements as one undoable edit and clears the selection.
void deleteSelected(Document& doc, Selection& selection);

}  // namespace gui
