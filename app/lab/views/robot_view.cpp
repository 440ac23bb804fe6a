#include "app/lab/views/robot_view.h"

#include <algorithm>
#include <cmath>

namespace lab::views {

using engine::DrawList;
using engine::Space;

Trail::Trail(const TrailConfig& config) : config_(config) {}

void Trail::beginEpisode(const Vec2& start) {
  episodes_.emplace_back();
  while (static_cast<int>(episodes_.size()) > std::max(0, config_.episodes) + 1)
    episodes_.pop_front();
  episodes_.back().push_back(start);
}

void Trail::add(const Vec2& p) {
  if (episodes_.empty()) episodes_.emplace_back();
  std::vector<Vec2>& e = episodes_.back();
  if (config_.maxPoints > 0 && e.size() >= config_.maxPoints) e.erase(e.begin());
  e.push_back(p);
}

void drawTrail(const Trail& trail, const Vec2* head, const ViewStyle& style, DrawList& list) {
  list.setSpace(Space::kWorld);
  const auto& eps = trail.episodes();
  if (eps.empty()) return;
  size_t n = eps.size();
  float w = style.px(style.trailPx);
  std::vector<Vec2> current;
  for (size_t i = 0; i < n; ++i) {
    // Opacity falls linearly from the current trail (0.9) to the oldest kept one.
    float age = n > 1 ? static_cast<float>(n - 1 - i) / static_cast<float>(n - 1) : 0.0f;
    float alpha = 0.9f + (trail.config().oldestAlpha - 0.9f) * age;
    Color c = style.trail.withAlpha(alpha);
    if (i + 1 == n && head) {
      current = eps[i];
      current.push_back(*head);
      list.polyline(current, c, w);
    } else {
      list.polyline(eps[i], c, i + 1 == n ? w : 0.7f * w);
    }
  }
}

void drawRobot(const engine::Pose& pose, double radius, const ViewStyle& style,
               DrawList& list) {
  list.setSpace(Space::kWorld);
  Vec2 c(pose.x, pose.y);
  Vec2 dir(std::cos(pose.theta), std::sin(pose.theta));
  list.disc(c, radius, style.robotFill);
  list.circle(c, radius, style.robot, style.px(style.outlinePx));
  // The heading arrow reaches a little beyond the disc so it reads at small zooms too.
  list.arrow(c, c + 1.35 * radius * dir, style.robot, style.px(style.outlinePx),
             style.px(11.0f));
}

void robotLegend(bool trail, const ViewStyle& style, Legend& legend) {
  legend.section("Robot");
  legend.add(LegendEntry{Swatch::kDisc, style.robotFill, "robot (arrow: heading)", style.robot});
  if (trail) {
    legend.add(Swatch::kLine, style.trail.withAlpha(0.9f), "trail, this episode");
    legend.add(Swatch::kLine, style.trail.withAlpha(0.3f), "earlier episodes");
  }
}

}  // namespace lab::views
