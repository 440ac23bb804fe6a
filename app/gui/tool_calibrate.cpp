// The calibration tool: click two points on the background image whose true distance you
// know (a door, a room), type that length (metres) and press Enter: the image is rescaled
// about the first point.
#include "app/gui/background_image.h"
#include "app/gui/tool_common.h"
#include "imgui.h"
#include "imgui_stdlib.h"

namespace gui {
namespace {

class CalibrateTool : public Tool {
 public:
  const char* name() const override { return "Calibrate"; }
  const char* hint() const override {
    return "click two points of the background image, type their true distance (m), Enter";
  }

  void input(const ViewportInput& in, ToolContext& ctx) override {
    hover_ = in.world;
    if (ctx.background == nullptr || !ctx.background->loaded()) {
      if (in.pressed) ctx.status = "load a background image first (File menu)";
      return;
    }
    if (in.pressed) {
      if (points_.size() >= 2) points_.clear();
      points_.push_back(in.world);
    }
    if (points_.size() == 2) {
      editNumberBuffer(in, typed_);
      ctx.status = "measured " + formatLength((points_[1] - points_[0]).norm()) +
                   " · true length: " + (typed_.empty() ? "type it" : typed_) + " · Enter";
    }
    if (in.enter && points_.size() == 2) apply(ctx);
    if (in.escape) cancel(ctx);
  }

  void overlay(const ToolContext& ctx, engine::DrawList& list) const override {
    if (points_.empty()) return;
    Vec2 end = points_.size() == 2 ? points_[1] : hover_;
    list.line(points_[0], end, engine::Color::hex(0xE53935), 2.5f);
    for (const Vec2& p : points_) list.disc(p, 4.0 / ctx.camera.zoom(), engine::Color::hex(0xE53935));
    drawTag(end, formatLength((end - points_[0]).norm()), ctx.camera, list);
  }

  void options(ToolContext& ctx) override {
    if (points_.size() != 2) {
      ImGui::TextWrapped("Click the two ends of a line of known length on the image.");
      return;
    }
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 6.0f);
    ImGui::InputText("true length (m)", &typed_);
    if (ImGui::Button("Apply scale")) apply(ctx);
  }

  void cancel(ToolContext& ctx) override {
    (void)ctx;
    points_.clear();
    typed_.clear();
  }
  bool busy() const override { return !points_.empty(); }

 private:
  void apply(ToolContext& ctx) {
    double len = 0.0, ang = 0.0;
    bool hasAngle = false;
    if (!parseLengthAngle(typed_, len, ang, hasAngle) || hasAngle ||
        !calibrateBackground(*ctx.background, points_[0], points_[1], len)) {
      ctx.status = "type the true length in metres (a positive number)";
      return;
    }
    ctx.status = "background scale: " + std::to_string(ctx.background->metresPerPixel) +
                 " m per pixel";
    points_.clear();
    typed_.clear();
  }

  std::vector<Vec2> points_;
  std::string typed_;
  Vec2 hover_ = Vec2::Zero();
};

}  // namespace

std::unique_ptr<Tool> makeCalibrateTool() { return std::make_unique<CalibrateTool>(); }

}  // namespace gui
