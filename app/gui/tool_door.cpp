// The door tool: click on a wall to cut a doorway of the set width (1 m by default) centred
// where clicked; the wall keeps its colour on both sides of the gap.
#include "app/gui/tool_common.h"
#include "imgui.h"

namespace gui {
namespace {

class DoorTool : public Tool {
 public:
  const char* name() const override { return "Door"; }
  const char* hint() const override { return "click on a wall: cut a doorway of the set width"; }

  void input(const ViewportInput& in, ToolContext& ctx) override {
    const double width = ctx.settings.doorWidth;
    plan_ = in.hovered ? planDoor(ctx.doc.map(), in.world, width, ctx.pickMetres() * 2.0)
                       : std::nullopt;
    if (in.pressed && plan_) {
      DoorCut cut = *plan_;
      double minPiece = ctx.settings.minPiece;
      ctx.doc.edit("door", [&](engine::Map& m) { return cutDoor(m, cut, minPiece); });
      ctx.selection.clear();
      plan_.reset();
    }
    if (in.hovered && !plan_) ctx.status = "no wall longer than the door width under the cursor";
  }

  void overlay(const ToolContext& ctx, engine::DrawList& list) const override {
    (void)ctx;
    if (!plan_) return;
    list.line(plan_->from, plan_->to, engine::Color::hex(0xFFFFFF), 8.0f);
    list.line(plan_->from, plan_->to, kPreview, 3.0f);
    const double px = 1.0 / ctx.camera.zoom();
    list.disc(plan_->from, 4.0 * px, kPreview);
    list.disc(plan_->to, 4.0 * px, kPreview);
  }

  void options(ToolContext& ctx) override {
    float w = static_cast<float>(ctx.settings.doorWidth);
    if (ImGui::SliderFloat("door width (m)", &w, 0.5f, 2.5f, "%.2f"))
      ctx.settings.doorWidth = static_cast<double>(w);
  }

 private:
  std::optional<DoorCut> plan_;
};

}  // namespace

std::unique_ptr<Tool> makeDoorTool() { return std::make_unique<DoorTool>(); }

}  // namespace gui

