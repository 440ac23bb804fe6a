#include "app/gui/map_pane.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>

#include "imgui.h"

namespace gui {

MapPane::MapPane(const ViewportConfig& config) : viewport_(config) {}

bool MapPane::init(std::string& error) { return viewport_.init(error); }

ViewportInput MapPane::interact(const char* id, float width, float height, float pixelScale,
                                bool keys) {
  pixelScale_ = pixelScale;
  const Vec2 center = camera_.center();
  const double zoom = camera_.zoom();
  ViewportInput in = viewport_.interact(id, width, height, pixelScale, camera_, keys);
  moved_ = camera_.center() != center || camera_.zoom() != zoom;
  return in;
}

void MapPane::focusOn(const Vec2& center, double width) {
  focus_ = true;
  focusCenter_ = center;
  focusWidth_ = width;
}

void MapPane::follow(const MapPane& other) {
  camera_.setCenter(other.camera_.center());
  camera_.setZoom(other.camera_.zoom());
}

void MapPane::fit(const PaneScene& s) {
  // Until the user pans or zooms, the map stays fitted beside the legends as they change
  // (training adds the robot's, the Q field its colour bar) and as the window is resized.
  if (moved_) autoFit_ = false;
  const double legend = legendWidth(s);
  if (autoFit_ && (std::abs(legend - fitted_[0]) > 0.5 || camera_.width() != fitted_[1] ||
                   camera_.height() != fitted_[2]))
    fitPending_ = true;
  if (!fitPending_) return;
  fitted_ = {legend, static_cast<double>(camera_.width()), static_cast<double>(camera_.height())};
  // The whole map, left of the legend panel (as the headless frames place it).
  lab::views::FrameContent c;
  lab::views::ViewSet v;
  content(s, c, v);
  const engine::Camera fitted =
      lab::views::frameCamera(c, v, camera_.width(), camera_.height(), legendStyle(s));
  camera_.setCenter(fitted.center());
  camera_.setZoom(fitted.zoom());
  fitPending_ = false;
  autoFit_ = true;
  if (focus_) {
    // A preset looks at one place: its centre, about focusWidth metres across.
    camera_.setCenter(focusCenter_);
    camera_.setZoom(static_cast<double>(camera_.width()) / focusWidth_);
    focus_ = false;
    autoFit_ = false;
  }
}

uint64_t MapPane::signature(const engine::DrawList& list) const {
  // World-space commands depend on the camera as well as on the list.
  const double view[5] = {camera_.center().x(), camera_.center().y(), camera_.zoom(),
                          static_cast<double>(camera_.width()),
                          static_cast<double>(camera_.height())};
  uint64_t h = list.hash();
  for (double d : view) {
    uint64_t bits = 0;
    std::memcpy(&bits, &d, sizeof bits);
    h = (h ^ bits) * 0x100000001b3ull;
  }
  return h;
}

void MapPane::draw(const PaneScene& s, const Tool* tool, const ToolContext* context) {
  // Draw lists are cheap; rendering them is not (on llvmpipe a Q field costs tens of
  // milliseconds): each layer is rendered only when its list or the camera changed.
  const bool transparent = s.background != nullptr && s.background->loaded() &&
                           s.background->visible;
  const engine::Color clear = transparent ? engine::colors::kTransparent : s.style.background;
  base_.clear();
  composeBase(s, base_);
  const uint64_t base = signature(base_) ^ clear.packed();
  const bool baseChanged = base != baseDrawn_;
  if (baseChanged) {
    baseDrawn_ = base;
    viewport_.renderBase(base_, camera_, clear);
  }
  run_.clear();
  composeRun(s, run_);
  top_.clear();
  if (tool != nullptr && context != nullptr) tool->overlay(*context, top_);
  composeLegend(s, top_);
  const uint64_t run = signature(run_), top = signature(top_);
  const bool runDue = run != runDrawn_ && (!s.throttled || s.redrawSlot != slotDrawn_);
  if (baseChanged || top != topDrawn_ || runDue) {
    runDrawn_ = run;
    topDrawn_ = top;
    slotDrawn_ = s.redrawSlot;
    overlay_.clear();
    overlay_.append(run_);
    overlay_.append(top_);
    viewport_.renderOverlay(overlay_, camera_);
  }
  viewport_.show(s.background, camera_, transparent);
  caption(s);
}

void MapPane::content(const PaneScene& s, lab::views::FrameContent& c,
                      lab::views::ViewSet& v) const {
  c.map = s.map;
  v = s.views;
  c.grid = s.grid;
  if (s.grid == nullptr) v.gridValues = v.gridQ = v.gridPolicy = v.gridTraces = false;
  if (s.grid == nullptr && s.run != nullptr && s.run->shown()) {
    const LiveSnapshot& snap = s.run->snapshot();
    c.scene = s.decision && snap.decision.valid ? &snap.decision.scene : &snap.scene;
    c.trail = &snap.trail;
    c.field = snap.field.get();
  } else {
    v.robot = v.perception = v.rlpr = v.q = v.decision = false;
  }
}

void MapPane::composeBase(const PaneScene& s, engine::DrawList& list) const {
  lab::views::FrameContent c;
  lab::views::ViewSet v;
  content(s, c, v);
  // The map and the heat maps; what moves with the run is the overlay's.
  c.scene = nullptr;
  c.trail = nullptr;
  v.robot = v.perception = v.rlpr = false;
  v.legend = false;
  lab::views::composeFrame(c, v, *s.frame, s.style, camera_, list);
  if (s.problems == nullptr) return;
  // Problem markers: red rings of constant pixel size where checkMap located a problem.
  list.setSpace(engine::Space::kScreen);
  const float r = static_cast<float>(s.problemMarkerPx) * s.style.scale;
  for (size_t k = 0; k < s.problems->size(); ++k) {
    const engine::MapProblem& p = (*s.problems)[k];
    if (!p.hasLocation) continue;
    const Vec2 at = camera_.worldToScreen(p.location);
    const engine::Color col = p.severity == engine::Severity::kError
                                  ? engine::Color::hex(0xE53935)
                                  : engine::Color::hex(0xFB8C00);
    const bool focus = static_cast<int>(k) == s.focusProblem;
    list.disc(at, r, col.withAlpha(0.25f));
    list.circle(at, focus ? 2.0 * r : r, col, focus ? 3.5f : 2.5f);
    list.text(at, "!", col, 1.4f * r, engine::Align::kCenter, engine::FontStyle::kBold);
  }
  list.setSpace(engine::Space::kWorld);
}

void MapPane::composeRun(const PaneScene& s, engine::DrawList& list) const {
  lab::views::FrameContent c;
  lab::views::ViewSet v;
  content(s, c, v);
  // Only the views of the run's current pose (the perception view reads the map's walls).
  c.field = nullptr;
  v.map = v.q = v.decision = false;
  v.gridValues = v.gridQ = v.gridPolicy = v.gridTraces = false;  // drawn in the base
  v.legend = false;  // drawn last, by composeLegend, over the tools' previews
  lab::views::composeFrame(c, v, *s.frame, s.style, camera_, list);
}

lab::views::ViewStyle MapPane::legendStyle(const PaneScene& s) const {
  // The window has less room than a video frame: legends a little smaller than the map's
  // text, and smaller still if the panel would cover more than kLegendMaxWidth of the view.
  lab::views::ViewStyle style = s.style;
  style.scale = s.style.scale * kLegendScale;
  lab::views::FrameContent c;
  lab::views::ViewSet v;
  content(s, c, v);
  const std::vector<lab::views::Legend> legends = lab::views::frameLegends(c, v, style);
  const double width = lab::views::panelSize(legends, camera_.height(), style).x();
  const double room = kLegendMaxWidth * camera_.width();
  if (width > room && width > 0.0)
    style.scale = std::max(kLegendMinScale * s.style.scale,
                           style.scale * static_cast<float>(room / width));
  return style;
}

double MapPane::legendWidth(const PaneScene& s) const {
  lab::views::FrameContent c;
  lab::views::ViewSet v;
  content(s, c, v);
  const lab::views::ViewStyle style = legendStyle(s);
  return lab::views::panelSize(lab::views::frameLegends(c, v, style), camera_.height(), style)
      .x();
}

void MapPane::composeLegend(const PaneScene& s, engine::DrawList& list) const {
  lab::views::FrameContent c;
  lab::views::ViewSet v;
  content(s, c, v);
  const lab::views::ViewStyle style = legendStyle(s);
  const std::vector<lab::views::Legend> legends = lab::views::frameLegends(c, v, style);
  if (legends.empty()) return;
  const double m = style.px(style.marginPx);
  // Below the run's caption line (drawn by ImGui at the top of a live view).
  const bool captioned = s.run != nullptr && s.run->active();
  const double top =
      m + (captioned ? static_cast<double>(ImGui::GetTextLineHeightWithSpacing() * pixelScale_)
                     : 0.0);
  lab::views::drawPanel(legends, Vec2(camera_.width() - m, top), camera_.height() - top - m,
                        style, list);
  list.setSpace(engine::Space::kWorld);
}

void MapPane::caption(const PaneScene& s) const {
  // Which run this pane shows.
  if (s.run == nullptr || !s.run->shown()) return;
  const LiveSnapshot& snap = s.run->snapshot();
  std::string text = snap.repr + " · " + snap.method;
  if (!snap.from.empty()) {
    std::filesystem::path from(snap.from);
    if (from.filename().empty()) from = from.parent_path();  // "runs/office/"
    text += " from " + from.filename().string();
  }
  text += " · episode " + std::to_string(snap.episodes);
  if (snap.probe) text += " · inspecting";
  const Vec2 o = viewport_.origin();
  const ImVec2 p(static_cast<float>(o.x()) + 8.0f, static_cast<float>(o.y()) + 6.0f);
  const ImVec2 size = ImGui::CalcTextSize(text.c_str());
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddRectFilled(ImVec2(p.x - 4, p.y - 2), ImVec2(p.x + size.x + 4, p.y + size.y + 2),
                    IM_COL32(255, 255, 255, 220), 3.0f);
  dl->AddText(p, IM_COL32(20, 20, 20, 255), text.c_str());
}

}  // namespace gui
