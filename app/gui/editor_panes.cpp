// EditorApp: the map panes. One, or two side by side sharing one camera; tools edit through
// the first, the second shows the compared run on the same map.
#include <algorithm>

#include "app/gui/editor_app.h"
#include "imgui.h"

namespace gui {

void EditorApp::drawPanes(const Vec2& pos, const Vec2& size) {
  ImGui::SetNextWindowPos(ImVec2(static_cast<float>(pos.x()), static_cast<float>(pos.y())));
  ImGui::SetNextWindowSize(ImVec2(static_cast<float>(size.x()), static_cast<float>(size.y())));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
  ImGui::PushStyleVar(ImGuiStyleVar_ItemSpacing, ImVec2(2, 0));
  // No window background: the viewport images cover it (fill rate is precious on llvmpipe).
  ImGui::Begin("##map", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove |
                   ImGuiWindowFlags_NoScrollWithMouse | ImGuiWindowFlags_NoBringToFrontOnFocus |
                   ImGuiWindowFlags_NoBackground);
  const float w = static_cast<float>(size.x()), h = static_cast<float>(size.y());
  hoverValid_ = false;
  if (live_.sideBySide()) {
    drawPane(0, 0.5f * w - 1.0f, h);
    ImGui::SameLine();
    drawPane(1, 0.5f * w - 1.0f, h);
  } else {
    drawPane(0, w, h);
  }
  ImGui::End();
  ImGui::PopStyleVar(2);
}

void EditorApp::drawPane(int index, float width, float height) {
  MapPane& pane = panes_[static_cast<size_t>(index)];
  // One camera for both: pan and zoom in either pane move both.
  if (index == 1) pane.follow(panes_[0]);
  const bool keys = !ImGui::GetIO().WantTextInput && !files_.modal();
  const char* id = index == 0 ? "##viewport0" : "##viewport1";
  const ViewportInput in = pane.interact(id, width, height, pixelScale_, keys);
  if (index == 1) panes_[0].follow(pane);
  const PaneScene scene = paneScene(index);
  if (index == 0) pane.fit(scene);
  if (in.hovered) {
    hoverWorld_ = in.world;
    hoverValid_ = true;
  }
  // Tools edit through the primary pane; the compared one only shows the same map.
  if (index == 0) {
    ToolContext ctx = toolContext();
    Tool& tool = *tools_[static_cast<size_t>(toolKind_)];
    tool.input(in, ctx);
    toolStatus_ = ctx.status;
    pane.draw(paneScene(index), &tool, &ctx);
  } else {
    pane.draw(scene, nullptr, nullptr);
  }
  const MapViewport& vp = pane.viewport();
  items_.set(index == 0 ? "viewport0" : "viewport1", vp.origin(), vp.origin() + vp.size());
}

PaneScene EditorApp::paneScene(int index) const {
  const LiveRun& run = live_.run(index);
  PaneScene s;
  s.map = &doc_.map();
  s.run = &run;
  s.views = views_;
  s.style = style_;
  s.frame = &frameConfig_;
  s.problems = showProblems_ ? &problems_.problems : nullptr;
  s.focusProblem = problems_.focus;
  s.problemMarkerPx = config_.problemMarkerPx;
  s.background = &background_;
  // Training at full speed, the map follows the run at most fastRedrawHz times a second.
  s.throttled = run.active() && run.snapshot().running && live_.speed() == 0;
  s.redrawSlot = static_cast<uint64_t>(time_ * config_.fastRedrawHz);
  // In lecture mode a stepped action is shown where it was chosen, with what was observed.
  s.decision = lecture_ && showsDecision(run);
  s.grid = grid_.active() ? &grid_.snapshot() : nullptr;
  // ... and the map takes the room of the legends: the one panel explains what is drawn.
  if (lecture_) s.views.legend = false;
  return s;
}

}  // namespace gui
