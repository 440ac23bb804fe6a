#include "app/gui/snapping.h"

#include <cmath>

#include "app/gui/map_edit.h"

namespace gui {

double roundTo(double x, double step) { return step > 0.0 ? std::round(x / step) * step : x; }

Snapped snapPoint(const Vec2& raw, const Vec2* anchor, const engine::Map& map, double pxPerMetre,
                  const SnapConfig& config, bool off) {
  if (off) return {raw, SnapKind::kNone};
  if (config.endpoints && pxPerMetre > 0.0) {
    if (auto e = nearestEndpoint(map, raw, config.endpointPx / pxPerMetre))
      if (!anchor || (*e - *anchor).norm() > 0.0) return {*e, SnapKind::kEndpoint};
  }
  if (anchor && config.angle && config.angleStepDeg > 0.0) {
    Vec2 d = raw - *anchor;
    double len = d.norm();
    if (len <= 0.0) return {raw, SnapKind::kNone};
    double step = engine::degToRad(config.angleStepDeg);
    double a = roundTo(std::atan2(d.y(), d.x()), step);
    if (config.grid) len = std::max(roundTo(len, config.gridStep), config.gridStep);
    return {*anchor + len * Vec2(std::cos(a), std::sin(a)), SnapKind::kAngle};
  }
  if (config.grid && config.gridStep > 0.0)
    return {Vec2(roundTo(raw.x(), config.gridStep), roundTo(raw.y(), config.gridStep)),
            SnapKind::kGrid};
  return {raw, SnapKind::kNone};
}

}  // namespace gui
