// The observation panel, explaining the current le-RLPR observation ψ = (ψ_T, ψ_S):
// the colour views as coloured squares, the RLPR bits with the names of their regions, the
// Q-values of the current state as bars and the chosen action.
#include <algorithm>
#include <cmath>
#include <string>

#include "app/gui/panels.h"
#include "app/lab/views/rlpr_view.h"
#include "app/lab/views/view_common.h"
#include "engine/sim/world.h"
#include "imgui.h"

namespace gui {

namespace {

// The region names of book §6.3 (docs/method.md) for the dimension names "R1".."R13".
const char* regionName(const std::string& dim) {
  static const char* names[] = {"front-left",      "front",      "front-right", "right",
                                "back-right",      "back",       "back-left",   "left",
                                "near left",       "near front-left", "near front",
                                "near front-right", "near right"};
  if (dim.size() < 2 || dim[0] != 'R') return "";
  int k = std::atoi(dim.c_str() + 1);
  return k >= 1 && k <= 13 ? names[k - 1] : "";
}

}  // namespace

const char* actionName(int a) {
  switch (a) {
    case engine::kActionForward: return "forward";
    case engine::kActionLeft: return "turn left";
    case engine::kActionRight: return "turn right";
    default: return "—";
  }
}

namespace {

ImVec4 toImVec4(const engine::Color& c) { return ImVec4(c.r, c.g, c.b, c.a); }

// "30° right", "ahead", "60° left" for a view angle (radians CCW from the heading).
std::string direction(double angle) {
  int deg = static_cast<int>(std::lround(engine::radToDeg(angle)));
  if (deg == 0) return "ahead";
  return std::to_string(std::abs(deg)) + "° " + (deg < 0 ? "right" : "left");
}

void colourViews(const LiveSnapshot& s, const engine::Map& map, const lab::views::ViewStyle& st) {
  const rl::Schema& sc = s.schema;
  ImGui::TextUnformatted("ψ_T: colour views c1 … cn (right → left)");
  const float box = ImGui::GetFrameHeight() * 1.3f;
  int shown = 0;
  for (int d : sc.taskDims) {
    if (d < 0 || d >= s.scene.observation.n) continue;
    int v = s.scene.observation.v[static_cast<size_t>(d)];
    engine::Color c = v > 0 ? lab::views::paletteColor(map.palette, v, st.plainWall)
                            : engine::Color::hex(0xE0E0E0);
    ImGui::PushID(d);
    if (shown++ > 0) ImGui::SameLine();
    ImGui::BeginGroup();
    ImGui::ColorButton("##c", toImVec4(c), ImGuiColorEditFlags_NoTooltip, ImVec2(box, box));
    if (ImGui::IsItemHovered()) {
      size_t i = static_cast<size_t>(shown - 1);
      std::string dir = i < s.scene.rays.size() ? direction(s.scene.rays[i].angle) : "";
      ImGui::SetTooltip("%s (%s): %s", sc.names[static_cast<size_t>(d)].c_str(), dir.c_str(),
                        v > 0 ? ("landmark colour " + std::to_string(v)).c_str()
                              : "0 = plain wall or nothing");
    }
    std::string label = sc.names[static_cast<size_t>(d)] + "=" + std::to_string(v);
    ImGui::TextUnformatted(label.c_str());
    ImGui::EndGroup();
    ImGui::PopID();
  }
  if (shown == 0) ImGui::TextDisabled("(this representation has no task space)");
}

void rlprBits(const LiveSnapshot& s, bool compact) {
  const rl::Schema& sc = s.schema;
  ImGui::TextUnformatted("ψ_S: RLPR bits (a wall piece in the region?)");
  if (sc.structureDims.empty()) {
    ImGui::TextDisabled("(no structure space; the map shows the RLPR picture anyway)");
    return;
  }
  ImGui::Text("%s", lab::views::rlprBits(s.scene).c_str());
  if (compact) {
    // The regions with a wall piece in one wrapped line (a projector has no room for 13 rows).
    std::string on;
    for (int d : sc.structureDims)
      if (d >= 0 && d < s.scene.observation.n && s.scene.observation.v[static_cast<size_t>(d)] > 0)
        on += (on.empty() ? "" : ", ") + std::string(regionName(sc.names[static_cast<size_t>(d)]));
    ImGui::TextWrapped("walls: %s", on.empty() ? "none near" : on.c_str());
    return;
  }
  // One row per region: far regions R1-R8 around the robot, then the near ones R9-R13.
  for (int d : sc.structureDims) {
    if (d < 0 || d >= s.scene.observation.n) continue;
    int v = s.scene.observation.v[static_cast<size_t>(d)];
    const std::string& name = sc.names[static_cast<size_t>(d)];
    ImVec4 on(0.93f, 0.45f, 0.05f, 1.0f), off(0.6f, 0.6f, 0.6f, 1.0f);
    ImGui::TextColored(v > 0 ? on : off, "%s", v > 0 ? "●" : "○");
    ImGui::SameLine();
    ImGui::Text("%s = %d", name.c_str(), v);
    ImGui::SameLine(ImGui::GetFontSize() * 6.5f);
    ImGui::TextDisabled("%s", regionName(name));
  }
}

void qBars(const LiveSnapshot& s) {
  ImGui::Text("Q(ω, a)%s", s.known ? "" : "  (never visited: initial values)");
  double scale = 1e-9;
  for (double q : s.q) scale = std::max(scale, std::abs(q));
  const float width = ImGui::GetContentRegionAvail().x;
  const float label = ImGui::GetFontSize() * 5.5f;
  for (int a = 0; a < engine::kNumActions; ++a) {
    double q = s.q[static_cast<size_t>(a)];
    ImGui::Text("%s", actionName(a));
    ImGui::SameLine(label);
    ImVec2 p = ImGui::GetCursorScreenPos();
    const float h = ImGui::GetTextLineHeight();
    const float full = std::max(10.0f, width - label - ImGui::GetFontSize() * 5.0f);
    const float mid = p.x + 0.5f * full;
    const float len = static_cast<float>(0.5 * full * q / scale);
    ImDrawList* dl = ImGui::GetWindowDrawList();
    dl->AddRectFilled(p, ImVec2(p.x + full, p.y + h), IM_COL32(235, 235, 235, 255));
    ImU32 col = a == s.greedyAction ? IM_COL32(30, 110, 200, 255) : IM_COL32(140, 160, 190, 255);
    dl->AddRectFilled(ImVec2(std::min(mid, mid + len), p.y), ImVec2(std::max(mid, mid + len), p.y + h),
                      col);
    dl->AddLine(ImVec2(mid, p.y), ImVec2(mid, p.y + h), IM_COL32(60, 60, 60, 255));
    ImGui::Dummy(ImVec2(full, h));
    ImGui::SameLine();
    ImGui::Text("%8.2f%s", q, a == s.greedyAction ? " ◄" : "");
  }
  ImGui::Text("greedy: %s · last action: %s", actionName(s.greedyAction), actionName(s.lastAction));
}

void explain(const LiveSnapshot& s, const engine::Map& map, const lab::views::ViewStyle& st) {
  const engine::Pose& p = s.scene.pose;
  ImGui::Text("%s · %s at x %.2f, y %.2f, θ %.0f°", s.repr.c_str(),
              s.probe ? "inspected pose" : "the learner", p.x, p.y, engine::radToDeg(p.theta));
  if (s.probeCollision) ImGui::TextColored(ImVec4(0.85f, 0.1f, 0.1f, 1.0f), "bumped into a wall");
  ImGui::Separator();
  explainObservation(s, map, st, false);
}

}  // namespace

void explainObservation(const LiveSnapshot& s, const engine::Map& map,
                        const lab::views::ViewStyle& st, bool compact) {
  colourViews(s, map, st);
  ImGui::Spacing();
  rlprBits(s, compact);
  if (s.schema.taskDims.empty() && s.schema.structureDims.empty()) {
    for (size_t i = 0; i < s.schema.continuousNames.size(); ++i)
      if (static_cast<int>(i) < s.scene.observation.nc)
        ImGui::Text("%s = %.3f", s.schema.continuousNames[i].c_str(), s.scene.observation.c[i]);
  }
  ImGui::Spacing();
  qBars(s);
}

void ObservationPanel::draw(PanelContext& ctx) {
  const LiveRuns& live = ctx.live;
  if (!live.run(0).shown()) {
    ImGui::TextWrapped("Start the live view (Live tab or F5), then inspect a pose with the "
                       "Inspect tool (I) or drive the robot with the arrow keys.");
    if (!live.active() && ImGui::Button("Start live view")) ctx.editor.startLive();
    return;
  }
  ImGui::TextWrapped("Arrow keys drive the robot (up: forward, left / right: turn); the Inspect "
                     "tool (I) places it, a drag sets its heading.");
  for (int i = 0; i < 2; ++i) {
    if (!live.run(i).shown()) continue;
    ImGui::PushID(i);
    ImGui::Separator();
    explain(live.run(i).snapshot(), ctx.doc.map(), ctx.style);
    ImGui::PopID();
  }
}

}  // namespace gui
