// The wall tool: click, click, … draws a polyline of walls (each segment one undo step); Esc,
// Enter or a double-click ends it. Points snap to endpoints, 15° directions and the grid (Alt:
// off). While drawing, typing "2.5" or "2.5,30" and Enter adds a segment of exactly that length
// (metres) and direction (degrees CCW from +x; without an angle: the cursor's direction).
#include <cmath>

#include "app/gui/tool_common.h"

namespace gui {
namespace {

class WallTool : public Tool {
 public:
  const char* name() const override { return "Wall"; }
  const char* hint() const override {
    return "click: add point · Esc / Enter / double-click: end · type 2.5,30 + Enter: exact "
           "length and angle · Alt: no snapping";
  }

  void input(const ViewportInput& in, ToolContext& ctx) override {
    const engine::Map& map = ctx.doc.map();
    const Vec2* anchor = points_.empty() ? nullptr : &points_.back();
    hover_ = snapPoint(in.world, anchor, map, ctx.camera.zoom(), ctx.settings.snap, in.alt);
    hovered_ = in.hovered;
    if (!points_.empty()) editNumberBuffer(in, typed_);

    if (in.pressed) {
      if (in.doubleClicked) {
        finish();
      } else {
        addPoint(hover_.point, ctx);
      }
    }
    if (in.enter) {
      if (!typed_.empty() && !points_.empty())
        applyTyped(ctx);
      else
        finish();
    }
    if (in.escape) {
      if (!typed_.empty())
        typed_.clear();
      else
        finish();
    }
    if (!points_.empty()) {
      Vec2 d = hover_.point - points_.back();
      ctx.status = typed_.empty()
                       ? "length " + formatLength(d.norm()) + ", angle " +
                             formatDegrees(engine::radToDeg(std::atan2(d.y(), d.x())))
                       : "typed: " + typed_ + "  (length[,angle], Enter applies)";
    }
  }

  void overlay(const ToolContext& ctx, engine::DrawList& list) const override {
    if (!hovered_ && points_.empty()) return;
    drawSnapMark(hover_, ctx.camera, list);
    if (points_.empty()) return;
    const double px = 1.0 / ctx.camera.zoom();
    for (const Vec2& p : points_) list.disc(p, 3.5 * px, kPreview);
    Vec2 end = hover_.point;
    double len = 0.0, ang = 0.0;
    bool hasAngle = false;
    if (!typed_.empty() && parseLengthAngle(typed_, len, ang, hasAngle))
      end = typedEnd(len, ang, hasAngle);
    list.line(points_.back(), end, kPreview, 3.0f, engine::LineCap::kRound);
    Vec2 d = end - points_.back();
    drawTag(end,
            typed_.empty() ? formatLength(d.norm()) + "  " +
                                 formatDegrees(engine::radToDeg(std::atan2(d.y(), d.x())))
                           : "= " + typed_,
            ctx.camera, list);
  }

  void cancel(ToolContext& ctx) override {
    (void)ctx;
    finish();
  }
  bool busy() const override { return !points_.empty(); }

 private:
  void addPoint(const Vec2& p, ToolContext& ctx) {
    if (!points_.empty()) {
      Vec2 a = points_.back();
      if ((p - a).norm() < 1e-9) return;  // zero-length walls are invalid
      int color = ctx.settings.wallColor;
      ctx.doc.edit("wall", [&](engine::Map& m) {
        m.walls.push_back({a, p, color});
        return true;
      });
    }
    points_.push_back(p);
    typed_.clear();
  }

  // The end point of a typed segment from the last point.
  Vec2 typedEnd(double len, double angDeg, bool hasAngle) const {
    double a = 0.0;
    if (hasAngle) {
      a = engine::degToRad(angDeg);
    } else {
      Vec2 d = hover_.point - points_.back();
      a = d.norm() > 0.0 ? std::atan2(d.y(), d.x()) : 0.0;
    }
    return points_.back() + len * Vec2(std::cos(a), std::sin(a));
  }

  void applyTyped(ToolContext& ctx) {
    double len = 0.0, ang = 0.0;
    bool hasAngle = false;
    if (!parseLengthAngle(typed_, len, ang, hasAngle)) {
      ctx.status = "cannot read '" + typed_ + "': type a length in metres, optionally ,angle";
      typed_.clear();
      return;
    }
    addPoint(typedEnd(len, ang, hasAngle), ctx);
  }

  void finish() {
    points_.clear();
    typed_.clear();
  }

  std::vector<Vec2> points_;
  std::string typed_;
  Snapped hover_;
  bool hovered_ = false;
};

}  // namespace

std::unique_ptr<Tool> makeWallTool() { return std::make_unique<WallTool>(); }

}  // namespace gui
