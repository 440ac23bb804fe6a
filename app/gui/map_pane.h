// One map pane of the editor: a MapViewport with its camera and the two layers it composes —
// the base (map, Q field, decision states, problem markers) and the overlay (the run's pose
// views, tool previews, legends). Each layer is rendered again only when what it draws
// changed: its signature is the hash of its draw list with the camera and clear colour, so
// nothing drawn can be left out of it. The pane also fits its camera to the map beside the
// legends and captions the run it shows.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "app/gui/background_image.h"
#include "app/gui/live_run.h"
#include "app/gui/map_viewport.h"
#include "app/gui/tool.h"
#include "app/lab/views/frame.h"
#include "engine/map/map_check.h"

namespace gui {

/// Size of the map legends in the window relative to the map's labels (our choice).
inline constexpr float kLegendScale = 0.85f;
/// Largest share of a viewport's width the legend panel may cover before it is drawn smaller.
inline constexpr double kLegendMaxWidth = 0.4;
/// ... but never below this share of the UI scale.
inline constexpr float kLegendMinScale = 0.55f;

/// What a pane shows this frame; the pointers stay valid for the call.
struct PaneScene {
  const engine::Map* map = nullptr;
  const LiveRun* run = nullptr;  ///< the run shown (null, or not shown yet: the map alone)
  lab::views::ViewSet views;
  lab::views::ViewStyle style;
  const lab::views::FrameConfig* frame = nullptr;
  const std::vector<engine::MapProblem>* problems = nullptr;  ///< marked on the map (or null)
  int focusProblem = -1;                 ///< drawn larger
  double problemMarkerPx = 9.0;          ///< marker radius at UI scale 1, pixels
  const BackgroundImage* background = nullptr;  ///< under the map (or null)
  /// Training at full speed: the run's views are drawn again at most once per redrawSlot (the
  /// robot jumps between snapshots anyway); previews and legends follow at once.
  bool throttled = false;
  uint64_t redrawSlot = 0;
  /// Show the scene of the run's last stepped action (LiveSnapshot::decision: the pose where
  /// it was chosen and what was observed there) instead of its pose now.
  bool decision = false;
  /// The grid world's snapshot drawn by the grid views instead of a run (or null).
  const lab::GridSnapshot* grid = nullptr;
};

/// A map viewport with its camera and layer caches.
class MapPane {
 public:
  explicit MapPane(const ViewportConfig& config = {});

  /// Creates the viewport's renderers; needs the GUI's current GL context.
  bool init(std::string& error);
  /// Places the pane at the ImGui cursor (size in screen coordinates), applies zoom and pan;
  /// what the mouse and keys did (`keys`: keyboard input belongs to the map).
  ViewportInput interact(const char* id, float width, float height, float pixelScale, bool keys);
  /// Fits the camera if a fit was asked for, or while the user has not moved it since the last
  /// fit and the legends or the pane's size changed.
  void fit(const PaneScene& scene);
  /// Renders the layers whose draw lists changed and shows the picture; `tool` (or null) adds
  /// its preview between the run's views and the legends.
  void draw(const PaneScene& scene, const Tool* tool, const ToolContext* context);
  /// Copies the picture into `target` (see MapViewport::blit).
  void blit(const engine::RenderTarget& target) const { viewport_.blit(target); }

  /// Asks for a fit of the whole map at the next fit().
  void requestFit() { fitPending_ = true; }
  /// After the next fit, look at `center` (metres), `width` metres across.
  void focusOn(const Vec2& center, double width);
  /// Shows the same place as `other` (centre and zoom).
  void follow(const MapPane& other);

  /// The camera (world metres to framebuffer pixels of the pane).
  engine::Camera& camera() { return camera_; }
  const engine::Camera& camera() const { return camera_; }
  /// The viewport (its renderers and how often it drew each layer).
  const MapViewport& viewport() const { return viewport_; }
  /// Where a world point appears in the window, screen coordinates.
  Vec2 worldToWindow(const Vec2& world) const { return viewport_.worldToWindow(camera_, world); }

 private:
  void content(const PaneScene& s, lab::views::FrameContent& c, lab::views::ViewSet& v) const;
  void composeBase(const PaneScene& s, engine::DrawList& list) const;
  void composeRun(const PaneScene& s, engine::DrawList& list) const;
  void composeLegend(const PaneScene& s, engine::DrawList& list) const;
  lab::views::ViewStyle legendStyle(const PaneScene& s) const;
  double legendWidth(const PaneScene& s) const;
  void caption(const PaneScene& s) const;
  uint64_t signature(const engine::DrawList& list) const;

  MapViewport viewport_;
  engine::Camera camera_;
  float pixelScale_ = 1.0f;
  bool moved_ = false;  // the last interact() panned or zoomed
  // The layers' lists, kept to reuse their memory, and the signatures last rendered.
  engine::DrawList base_, run_, top_, overlay_;
  uint64_t baseDrawn_ = 0, runDrawn_ = 0, topDrawn_ = 0;
  uint64_t slotDrawn_ = 0;
  // Fitting: asked for, automatic until the user moves the camera, a preset's focus.
  bool fitPending_ = true;
  bool autoFit_ = true;
  std::array<double, 3> fitted_{};  // legend width and pane size at the last fit, px
  bool focus_ = false;
  Vec2 focusCenter_ = Vec2::Zero();
  double focusWidth_ = 10.0;
};

}  // namespace gui
