// The inspect tool: press on the map to put the robot there, drag to turn it towards the
// cursor; the live view shows what it perceives and observes at that pose (training pauses).
#include <cmath>

#include "app/gui/live_trainer.h"
#include "app/gui/tool_common.h"

namespace gui {
namespace {

class InspectTool : public Tool {
 public:
  const char* name() const override { return "Inspect"; }
  const char* hint() const override {
    return "press: place the robot · drag: set its heading · arrows: drive it by hand";
  }

  void input(const ViewportInput& in, ToolContext& ctx) override {
    if (!(in.pressed || (in.down && in.dragging) || in.released)) return;
    if (ctx.trainer == nullptr) {
      ctx.status = "open the live view (Train menu) to inspect poses";
      return;
    }
    if (in.pressed) pose_ = {in.world.x(), in.world.y(), heading_};
    Vec2 d = in.world - in.pressWorld;
    if (in.dragging && d.norm() > 0.0) {
      heading_ = std::atan2(d.y(), d.x());
      if (!in.alt && ctx.settings.snap.angle)
        heading_ = roundTo(heading_, engine::degToRad(ctx.settings.snap.angleStepDeg));
      pose_.theta = heading_;
    }
    ctx.trainer->inspect(pose_);
    ctx.status = "pose " + formatLength(pose_.x) + ", " + formatLength(pose_.y) + ", heading " +
                 formatDegrees(engine::radToDeg(pose_.theta));
    dragging_ = in.down;
  }

  void overlay(const ToolContext& ctx, engine::DrawList& list) const override {
    if (!dragging_) return;
    Vec2 p(pose_.x, pose_.y);
    double len = 40.0 / ctx.camera.zoom();
    list.arrow(p, p + len * Vec2(std::cos(pose_.theta), std::sin(pose_.theta)), kPreview, 2.0f,
               12.0f);
  }

 private:
  engine::Pose pose_;
  double heading_ = 0.0;
  bool dragging_ = false;
};

}  // namespace

std::unique_ptr<Tool> makeInspectTool() { return std::make_unique<InspectTool>(); }

}  // namespace gui
