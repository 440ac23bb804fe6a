// The RLPR overlay (book §6.3, docs/method.md): the 13 regions around the robot, aligned with its
// heading and cut at the RLPR range, occupied ones filled; region labels R1..R13 when zoomed in
// enough; and the caption with ψ_S (the 13 bits) and ψ_T (the colour sequence c_1..c_n).
#pragma once

#include <string>

#include "app/lab/views/scene.h"
#include "app/lab/views/view_common.h"

namespace lab::views {

/// RLPR overlay options.
struct RlprViewConfig {
  bool labels = true;        ///< label regions when they are large enough on screen
  double labelMinPx = 30.0;  ///< a region's smaller side must be this many px (times the scale)
};

/// ψ_S of the scene's regions as digits, far regions and near regions split by " | "
/// (e.g. "10010001 | 00100"); counts for the counting variant.
std::string rlprBits(const Scene& scene);

/// Draws the regions in world space around the scene's pose.
void drawRlpr(const Scene& scene, const engine::Camera& camera, const ViewStyle& style,
              const RlprViewConfig& config, engine::DrawList& list);

/// The caption and legend rows of the RLPR overlay: ψ_S bits, the colour sequence, swatches.
void rlprLegend(const engine::Map& map, const Scene& scene, const ViewStyle& style,
                Legend& legend);

}  // namespace lab::views
