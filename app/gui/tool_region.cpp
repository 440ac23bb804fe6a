// The start / goal region tool: a polygon (click the corners; double-click or Enter closes it,
// at least 3 corners) or a disc (click the centre, then a point on the rim). Esc cancels.
#include "app/gui/tool_common.h"
#include "imgui.h"

namespace gui {
namespace {

class RegionTool : public Tool {
 public:
  explicit RegionTool(bool goal) : goal_(goal) {}
  const char* name() const override { return goal_ ? "Goal" : "Start"; }
  const char* hint() const override {
    return "polygon: click corners, double-click / Enter closes · disc: click centre, then "
           "rim · Esc: cancel";
  }

  void input(const ViewportInput& in, ToolContext& ctx) override {
    hovered_ = in.hovered;
    const Vec2* anchor = points_.empty() ? nullptr : &points_.back();
    at_ = snapPoint(in.world, ctx.settings.regionShape == RegionShape::kPolygon ? anchor : nullptr,
                    ctx.doc.map(), ctx.camera.zoom(), ctx.settings.snap, in.alt);
    disc_ = ctx.settings.regionShape == RegionShape::kDisc;
    if (in.escape) points_.clear();
    if (disc_) {
      if (in.pressed) {
        if (points_.empty()) {
          points_.push_back(at_.point);
        } else {
          double r = (at_.point - points_[0]).norm();
          if (r >= ctx.settings.minRadius) {
            engine::Region reg;
            reg.kind = engine::Region::Kind::kDisc;
            reg.center = points_[0];
            reg.radius = r;
            commit(reg, ctx);
          } else {
            ctx.status = "the disc is too small (radius below " +
                         formatLength(ctx.settings.minRadius) + ")";
          }
        }
      }
      if (!points_.empty()) ctx.status = "radius " + formatLength((at_.point - points_[0]).norm());
      return;
    }
    bool close = in.enter || (in.pressed && in.doubleClicked);
    if (in.pressed && !in.doubleClicked &&
        (points_.empty() || (at_.point - points_.back()).norm() > 1e-9))
      points_.push_back(at_.point);
    if (close) {
      if (points_.size() >= 3) {
        engine::Region reg;
        reg.polygon = points_;
        commit(reg, ctx);
      } else if (!points_.empty()) {
        ctx.status = "a region needs at least 3 corners";
      }
    }
  }

  void overlay(const ToolContext& ctx, engine::DrawList& list) const override {
    if (hovered_) drawSnapMark(at_, ctx.camera, list);
    if (points_.empty()) return;
    const engine::Color fill = (goal_ ? engine::Color::hex(0xFFB000) : engine::Color::hex(0x2CA02C));
    if (disc_) {
      double r = (at_.point - points_[0]).norm();
      list.disc(points_[0], r, fill.withAlpha(0.25f));
      list.circle(points_[0], r, kPreview, 2.0f);
      return;
    }
    std::vector<Vec2> poly = points_;
    poly.push_back(at_.point);
    if (poly.size() >= 3) list.polygon(poly, fill.withAlpha(0.25f));
    list.polyline(poly, kPreview, 2.0f, poly.size() >= 3);
    for (const Vec2& p : points_) list.disc(p, 3.5 / ctx.camera.zoom(), kPreview);
  }

  void options(ToolContext& ctx) override {
    int shape = ctx.settings.regionShape == RegionShape::kDisc ? 1 : 0;
    ImGui::RadioButton("polygon", &shape, 0);
    ImGui::SameLine();
    ImGui::RadioButton("disc", &shape, 1);
    RegionShape next = shape == 1 ? RegionShape::kDisc : RegionShape::kPolygon;
    if (next != ctx.settings.regionShape) points_.clear();
    ctx.settings.regionShape = next;
  }

  void cancel(ToolContext& ctx) override {
    (void)ctx;
    points_.clear();
  }
  bool busy() const override { return !points_.empty(); }

 private:
  void commit(const engine::Region& reg, ToolContext& ctx) {
    bool goal = goal_;
    ctx.doc.edit(goal ? "goal region" : "start region", [&](engine::Map& m) {
      (goal ? m.goals : m.starts).push_back(reg);
      return true;
    });
    points_.clear();
  }

  bool goal_;
  bool disc_ = false;
  bool hovered_ = false;
  std::vector<Vec2> points_;
  Snapped at_;
};

}  // namespace

std::unique_ptr<Tool> makeRegionTool(bool goal) { return std::make_unique<RegionTool>(goal); }

}  // namespace gui
