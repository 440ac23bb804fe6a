// The paint tool: click a wall to give it the chosen palette colour (a landmark wall; colour 0
// makes it plain again), or a point landmark to recolour it.
#include <algorithm>
#include <string>

#include "app/gui/auto_landmarks_edit.h"
#include "app/gui/tool_common.h"
#include "imgui.h"

namespace gui {
namespace {

class PaintTool : public Tool {
 public:
  const char* name() const override { return "Paint"; }
  const char* hint() const override {
    return "click a wall or landmark: give it the chosen colour (0 = plain wall)";
  }

  void input(const ViewportInput& in, ToolContext& ctx) override {
    hit_ = in.hovered ? pickElement(ctx.doc.map(), in.world, ctx.pickMetres()) : std::nullopt;
    if (hit_ && hit_->kind != ElementKind::kWall && hit_->kind != ElementKind::kLandmark)
      hit_.reset();
    if (!in.pressed || !hit_) return;
    const ElementRef target = *hit_;
    const int color = ctx.settings.color;
    if (target.kind == ElementKind::kWall) {
      ctx.doc.edit("colour wall", [&](engine::Map& m) {
        engine::Wall& w = m.walls[static_cast<size_t>(target.index)];
        if (w.color == color) return false;
        w.color = color;
        return true;
      });
    } else if (color >= 1) {
      ctx.doc.edit("colour landmark", [&](engine::Map& m) {
        engine::PointLandmark& l = m.landmarks[static_cast<size_t>(target.index)];
        if (l.color == color) return false;
        l.color = color;
        return true;
      });
    } else {
      ctx.status = "landmarks need a palette colour (1 or more)";
    }
  }

  void options(ToolContext& ctx) override {
    // The whole map at once, by the scheme of the shipped offices (maps/README.md).
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 5.0f);
    ImGui::InputInt("seed", &seed_);
    if (ImGui::Button("auto landmarks")) {
      std::string message;
      applyAutoLandmarks(ctx.doc, static_cast<uint64_t>(std::max(seed_, 0)), message);
      lastMessage_ = message;
    }
    if (!lastMessage_.empty()) ImGui::TextWrapped("%s", lastMessage_.c_str());
  }

  void overlay(const ToolContext& ctx, engine::DrawList& list) const override {
    if (!hit_) return;
    const engine::Map& m = ctx.doc.map();
    if (hit_->kind == ElementKind::kWall) {
      const engine::Wall& w = m.walls[static_cast<size_t>(hit_->index)];
      list.line(w.a, w.b, kPreview.withAlpha(0.5f), 10.0f, engine::LineCap::kRound);
    } else {
      list.circle(m.landmarks[static_cast<size_t>(hit_->index)].pos, 10.0 / ctx.camera.zoom(),
                  kPreview, 2.5f);
    }
  }

 private:
  std::optional<ElementRef> hit_;
  int seed_ = 1;
  std::string lastMessage_;
};

// The landmark tool: click to place a point landmark of the chosen colour with a fresh id.
class LandmarkTool : public Tool {
 public:
  const char* name() const override { return "Landmark"; }
  const char* hint() const override {
    return "click: place a point landmark of the chosen colour · Alt: no snapping";
  }

  void input(const ViewportInput& in, ToolContext& ctx) override {
    hovered_ = in.hovered;
    at_ = snapPoint(in.world, nullptr, ctx.doc.map(), ctx.camera.zoom(), ctx.settings.snap,
                    in.alt);
    if (!in.pressed) return;
    const int color = std::max(1, ctx.settings.color);
    const Vec2 p = at_.point;
    ctx.doc.edit("landmark", [&](engine::Map& m) {
      m.landmarks.push_back({nextLandmarkId(m), p, color});
      return true;
    });
  }

  void overlay(const ToolContext& ctx, engine::DrawList& list) const override {
    if (!hovered_) return;
    list.circle(at_.point, 8.0 / ctx.camera.zoom(), kPreview, 2.0f);
    drawSnapMark(at_, ctx.camera, list);
  }

 private:
  bool hovered_ = false;
  Snapped at_;
};

}  // namespace

std::unique_ptr<Tool> makePaintTool() { return std::make_unique<PaintTool>(); }
std::unique_ptr<Tool> makeLandmarkTool() { return std::make_unique<LandmarkTool>(); }

}  // namespace gui
