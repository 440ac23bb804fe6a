// Snapping of points placed with the mouse: to wall endpoints, to 15° steps of direction from
// the previous point, and to the grid. Holding Alt turns it off for one placement.
#pragma once

#include "engine/map/map.h"

namespace gui {

using engine::Vec2;

/// Snap settings (our choices).
struct SnapConfig {
  bool grid = true;            ///< points (or, from an anchor, lengths) to multiples of gridStep
  double gridStep = 0.25;      ///< metres
  bool angle = true;           ///< directions from the anchor to multiples of angleStepDeg
  double angleStepDeg = 15.0;  ///< degrees
  bool endpoints = true;       ///< to existing wall endpoints near the cursor
  double endpointPx = 10.0;    ///< capture radius of endpoints, screen pixels
};

/// What a snap did.
enum class SnapKind { kNone, kGrid, kAngle, kEndpoint };

/// A snapped point.
struct Snapped {
  Vec2 point = Vec2::Zero();
  SnapKind kind = SnapKind::kNone;
};

/// Snaps `raw` (metres). With an `anchor` (the previous point of a polyline) directions snap to
/// the angle step and lengths to the grid step; without one the point snaps to the grid.
/// Endpoints within endpointPx (at pxPerMetre) win over both. `off` (Alt held) returns raw.
Snapped snapPoint(const Vec2& raw, const Vec2* anchor, const engine::Map& map, double pxPerMetre,
                  const SnapConfig& config, bool off);

/// Rounds x to the nearest multiple of step (> 0).
double roundTo(double x, double step);

}  // namespace gui
