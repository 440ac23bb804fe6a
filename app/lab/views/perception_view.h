// The perception view: colour-view rays from the robot to their hits in the colour they saw,
// laser beams (faint) and extracted lines in laser mode, the perceived wall segments highlighted,
// and sight lines to the point landmarks seen.
#pragma once

#include "app/lab/views/scene.h"
#include "app/lab/views/view_common.h"

namespace lab::views {

/// Perception view options.
struct PerceptionViewConfig {
  bool rays = true;       ///< colour-view rays
  bool laser = true;      ///< laser beams and extracted lines (laser mode only)
  bool segments = true;   ///< highlight of the perceived segments
  bool landmarks = true;  ///< sight lines to the point landmarks seen
};

/// Draws the scene's perception in world space.
void drawPerception(const engine::Map& map, const Scene& scene, const engine::Camera& camera,
                    const ViewStyle& style, const PerceptionViewConfig& config,
                    engine::DrawList& list);

/// Legend rows of the perception view (laser rows only in laser mode).
void perceptionLegend(const engine::Map& map, const Scene& scene, const ViewStyle& style,
                      Legend& legend);

}  // namespace lab::views
