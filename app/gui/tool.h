// Editor tools: each one turns viewport input into map edits (through the Document, so every
// edit can be undone) and draws its preview into the viewport's draw list.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "app/gui/document.h"
#include "app/gui/map_edit.h"
#include "app/gui/snapping.h"
#include "engine/render/draw_list.h"

namespace gui {

class LiveTrainer;
struct BackgroundImage;

/// The tools, in toolbar order.
enum class ToolKind {
  kSelect, kWall, kDoor, kPaint, kLandmark, kStart, kGoal, kInspect, kCalibrate,
};
/// Number of tools.
inline constexpr int kToolCount = 9;

/// Shape of a new start or goal region.
enum class RegionShape { kPolygon, kDisc };

/// Settings shared by the tools (our choices for the defaults).
struct ToolSettings {
  int color = 1;                  ///< palette index for painting and landmarks (0 = plain wall)
  int wallColor = 0;              ///< colour of newly drawn walls
  double doorWidth = 1.0;         ///< gap cut by the door tool, metres (the shipped maps use 1 m)
  double minPiece = 0.05;         ///< wall pieces shorter than this after a cut are dropped, m
  double pickPx = 8.0;            ///< how near the cursor an element must be to be picked, px
  double minRadius = 0.1;         ///< smallest disc region, metres
  RegionShape regionShape = RegionShape::kPolygon;
  SnapConfig snap;
};

/// What a viewport saw of the mouse and keyboard this frame.
struct ViewportInput {
  bool hovered = false;          ///< the mouse is over the viewport (and not over a window)
  Vec2 screen = Vec2::Zero();    ///< mouse in viewport pixels (top-left origin)
  Vec2 world = Vec2::Zero();     ///< mouse in metres
  bool pressed = false;          ///< left button went down over the viewport this frame
  bool released = false;         ///< left button went up after a press in the viewport
  bool down = false;             ///< left button held after a press in the viewport
  bool doubleClicked = false;    ///< the press was the second of a double-click
  bool dragging = false;         ///< held and moved beyond ImGui's drag threshold
  Vec2 pressWorld = Vec2::Zero();  ///< where the press happened, metres
  bool alt = false;              ///< Alt held: snapping off
  bool shift = false;
  bool ctrl = false;
  bool enter = false;            ///< keys pressed this frame (none while a text field is active)
  bool escape = false;
  bool del = false;
  bool backspace = false;
  std::vector<unsigned> chars;   ///< characters typed this frame (none while a text field is active)
};

/// Everything a tool may read and change.
struct ToolContext {
  Document& doc;
  Selection& selection;
  const engine::Camera& camera;
  ToolSettings& settings;
  LiveTrainer* trainer = nullptr;       ///< for the inspect tool (may be null)
  BackgroundImage* background = nullptr;  ///< for the calibration tool (may be null)
  std::string status;                   ///< a hint line the tool may set this frame

  /// The pick tolerance in metres at the current zoom.
  double pickMetres() const { return settings.pickPx / camera.zoom(); }
};

/// One editor tool.
class Tool {
 public:
  virtual ~Tool() = default;
  /// Display name ("Wall").
  virtual const char* name() const = 0;
  /// One line on how to use it.
  virtual const char* hint() const = 0;
  /// Handles the frame's viewport input.
  virtual void input(const ViewportInput& in, ToolContext& ctx) = 0;
  /// Draws the preview (world space unless the tool switches) on top of the map.
  virtual void overlay(const ToolContext& ctx, engine::DrawList& list) const = 0;
  /// Tool options as ImGui widgets (in the tools panel); none by default.
  virtual void options(ToolContext& ctx) { (void)ctx; }
  /// Abandons an edit in progress (tool switch).
  virtual void cancel(ToolContext& ctx) { (void)ctx; }
  /// True while an edit is in progress (Esc then belongs to the tool).
  virtual bool busy() const { return false; }
};

/// Creates the tool of a kind.
std::unique_ptr<Tool> makeTool(ToolKind kind);

/// The key that selects each tool (GLFW key code), in ToolKind order.
int toolKey(ToolKind kind);

}  // namespace gui
