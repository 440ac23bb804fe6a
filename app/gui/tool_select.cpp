// The select tool: click to pick, Shift+click to add or remove, drag from empty space for a box
// selection, drag a selected element to move the selection (snapped to the grid), drag an
// endpoint of a selected wall to move it, Del to delete, Esc to deselect.
#include "app/gui/tool_common.h"

namespace gui {
namespace {

class SelectTool : public Tool {
 public:
  const char* name() const override { return "Select"; }
  const char* hint() const override {
    return "click: pick · Shift: add · drag: box / move · Del: delete · Alt: no snapping";
  }

  void input(const ViewportInput& in, ToolContext& ctx) override {
    const engine::Map& map = ctx.doc.map();
    if (in.pressed) press(in, ctx, map);
    if (in.down && in.dragging) drag(in, ctx);
    if (in.released) release(in, ctx);
    if (in.del && !ctx.selection.empty() && mode_ == Mode::kIdle) {
      Selection sel = ctx.selection;
      ctx.doc.edit("delete " + std::to_string(sel.size()) + " element(s)",
                   [&](engine::Map& m) { return deleteSelection(m, sel); });
      ctx.selection.clear();
    }
    if (in.escape && mode_ == Mode::kIdle) ctx.selection.clear();
    if (in.escape && mode_ != Mode::kIdle) cancel(ctx);
    box_ = in.world;
  }

  void overlay(const ToolContext& ctx, engine::DrawList& list) const override {
    drawSelection(ctx.doc.map(), ctx.selection, ctx.camera, list);
    if (mode_ == Mode::kBox) {
      list.rect(start_, box_, kPreview.withAlpha(0.12f));
      list.rectOutline(start_, box_, kPreview, 1.5f);
    }
  }

  void cancel(ToolContext& ctx) override {
    if (mode_ == Mode::kMove || mode_ == Mode::kEndpoint) ctx.doc.cancelPreview();
    mode_ = Mode::kIdle;
  }
  bool busy() const override { return mode_ != Mode::kIdle; }

 private:
  enum class Mode { kIdle, kPending, kBox, kMove, kEndpoint };

  void press(const ViewportInput& in, ToolContext& ctx, const engine::Map& map) {
    start_ = in.world;
    box_ = in.world;
    before_ = map;
    // An endpoint of a selected wall first: it can be dragged on its own.
    for (int i : ctx.selection.walls) {
      const engine::Wall& w = map.walls[static_cast<size_t>(i)];
      for (const Vec2& e : {w.a, w.b})
        if ((e - in.world).norm() <= ctx.pickMetres()) {
          mode_ = Mode::kEndpoint;
          endpoint_ = e;
          return;
        }
    }
    std::optional<ElementRef> hit = pickElement(map, in.world, ctx.pickMetres());
    if (hit) {
      if (in.shift) {
        ctx.selection.toggle(*hit);
        mode_ = Mode::kIdle;
        return;
      }
      if (!ctx.selection.contains(*hit)) {
        ctx.selection.clear();
        ctx.selection.add(*hit);
      }
      mode_ = Mode::kPending;  // a click, or the start of a move
      return;
    }
    if (!in.shift) ctx.selection.clear();
    mode_ = Mode::kBox;
  }

  void drag(const ViewportInput& in, ToolContext& ctx) {
    if (mode_ == Mode::kPending) mode_ = Mode::kMove;
    if (mode_ == Mode::kMove) {
      Vec2 d = in.world - start_;
      if (!in.alt && ctx.settings.snap.grid)
        d = Vec2(roundTo(d.x(), ctx.settings.snap.gridStep),
                 roundTo(d.y(), ctx.settings.snap.gridStep));
      engine::Map m = before_;
      moveSelection(m, ctx.selection, d);
      ctx.doc.preview(m);
      ctx.status = "move by " + formatLength(d.norm());
    } else if (mode_ == Mode::kEndpoint) {
      engine::Map m = before_;
      // Snap against the other walls only, not the endpoint being dragged.
      Snapped s = snapPoint(in.world, nullptr, withoutEndpoint(before_, endpoint_),
                            ctx.camera.zoom(), ctx.settings.snap, in.alt);
      moveEndpoint(m, endpoint_, s.point);
      ctx.doc.preview(m);
    }
  }

  void release(const ViewportInput& in, ToolContext& ctx) {
    if (mode_ == Mode::kBox) {
      Selection sel = boxSelect(ctx.doc.map(), start_, in.world);
      ctx.selection.merge(sel);
    } else if (mode_ == Mode::kMove) {
      ctx.doc.commitPreview("move " + std::to_string(ctx.selection.size()) + " element(s)");
    } else if (mode_ == Mode::kEndpoint) {
      if (in.dragging || ctx.doc.previewing()) ctx.doc.commitPreview("move endpoint");
    }
    mode_ = Mode::kIdle;
  }

  // The map without walls touching `p` (so an endpoint does not snap to itself).
  static engine::Map withoutEndpoint(const engine::Map& map, const Vec2& p) {
    engine::Map m = map;
    std::erase_if(m.walls, [&](const engine::Wall& w) {
      return (w.a - p).norm() <= 1e-9 || (w.b - p).norm() <= 1e-9;
    });
    return m;
  }

  Mode mode_ = Mode::kIdle;
  Vec2 start_ = Vec2::Zero();
  Vec2 box_ = Vec2::Zero();
  Vec2 endpoint_ = Vec2::Zero();
  engine::Map before_;
};

}  // namespace

std::unique_ptr<Tool> makeSelectTool() { return std::make_unique<SelectTool>(); }

}  // namespace gui
