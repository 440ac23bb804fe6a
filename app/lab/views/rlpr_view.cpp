#include "app/lab/views/rlpr_view.h"

#include <algorithm>
#include <array>
#include <cstdlib>
#include <string>
#include <vector>

#include "rl/rlpr.h"

namespace lab::views {

using engine::DrawList;
using engine::Space;

namespace {

// Region number from its label "R<k>" (0 if the label is something else).
int regionNumber(const rl::RegionShape& r) {
  if (r.label.size() < 2 || r.label[0] != 'R') return 0;
  return std::atoi(r.label.c_str() + 1);
}

// Area centroid of a simple polygon (vertex mean if degenerate).
Vec2 centroid(const std::vector<Vec2>& poly) {
  double a = 0.0;
  Vec2 c = Vec2::Zero(), mean = Vec2::Zero();
  for (size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    double k = engine::cross(poly[j], poly[i]);
    a += k;
    c += k * (poly[j] + poly[i]);
    mean += poly[i];
  }
  if (std::abs(a) < 1e-12) return mean / static_cast<double>(poly.size());
  return c / (3.0 * a);
}

}  // namespace

std::string rlprBits(const Scene& scene) {
  std::string s;
  bool near = false;
  for (const rl::RegionShape& r : scene.geometry.regions) {
    if (!near && regionNumber(r) >= 9) {
      if (!s.empty()) s += " | ";
      near = true;
    }
    int v = scene.rlprCounts ? std::min(r.count, rl::kRlprMaxCount) : (r.occupied ? 1 : 0);
    s += std::to_string(v);
  }
  return s;
}

void drawRlpr(const Scene& scene, const engine::Camera& camera, const ViewStyle& style,
              const RlprViewConfig& config, DrawList& list) {
  list.setSpace(Space::kWorld);
  std::vector<Vec2> world;
  float edge = style.px(style.outlinePx * 0.7f);
  // Fills first, outlines on top, so neighbouring regions share one crisp border.
  for (int pass = 0; pass < 2; ++pass)
    for (const rl::RegionShape& r : scene.geometry.regions) {
      if (r.polygon.size() < 3) continue;
      world.clear();
      for (const Vec2& p : r.polygon) world.push_back(engine::toWorldFrame(scene.pose, p));
      if (pass == 0 && r.occupied) list.polygon(world, style.occupied);
      if (pass == 1) list.polyline(world, style.regionEdge, edge, true);
    }
  if (!config.labels) return;
  float t = style.px(style.textPx * 0.85f);
  // Labels on small boxes of the panel colour, so they stay readable over a heat map; all
  // boxes first, then all labels (two draw calls).
  struct Label {
    Vec2 at;
    const rl::RegionShape* region;
  };
  std::array<Label, 32> labels;
  size_t n = 0;
  for (const rl::RegionShape& r : scene.geometry.regions) {
    if (r.polygon.size() < 3 || n == labels.size()) continue;
    Vec2 lo = r.polygon[0], hi = r.polygon[0];
    for (const Vec2& p : r.polygon) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    double sidePx = camera.toPixels(std::min(hi.x() - lo.x(), hi.y() - lo.y()));
    double need = std::max<double>(config.labelMinPx * style.scale,
                                   DrawList::measureText(r.label, t).x() + 4.0);
    if (sidePx < need) continue;
    labels[n++] = {camera.worldToScreen(engine::toWorldFrame(scene.pose, centroid(r.polygon))),
                   &r};
  }
  list.setSpace(Space::kScreen);
  auto font = [](const rl::RegionShape& r) {
    return r.occupied ? engine::FontStyle::kBold : engine::FontStyle::kRegular;
  };
  for (size_t k = 0; k < n; ++k) {
    const rl::RegionShape& r = *labels[k].region;
    Vec2 half = 0.5 * DrawList::measureText(r.label, t, font(r)) + Vec2(0.25 * t, 0.1 * t);
    list.rect(labels[k].at - half, labels[k].at + half, style.panel);
  }
  for (size_t k = 0; k < n; ++k) {
    const rl::RegionShape& r = *labels[k].region;
    list.text(labels[k].at, r.label, style.regionEdge.withAlpha(1.0f), t, engine::Align::kCenter,
              font(r));
  }
  list.setSpace(Space::kWorld);
}

void rlprLegend(const engine::Map& map, const Scene& scene, const ViewStyle& style,
                Legend& legend) {
  legend.section("le-RLPR observation");
  legend.text("ψS  R1-R8 | R9-R13:", style.ink);
  legend.text(rlprBits(scene), style.ink, true);
  if (!scene.rays.empty()) {
    legend.text("ψT  c1 … c" + std::to_string(scene.rays.size()) + " (right → left):",
                style.ink);
    std::vector<Color> fills;
    std::vector<std::string> labels;
    for (const SceneRay& r : scene.rays) {
      fills.push_back(paletteColor(map.palette, r.color, engine::colors::kWhite));
      labels.push_back(std::to_string(r.color));
    }
    legend.boxes(fills, labels);
  }
  legend.add(LegendEntry{Swatch::kFill, style.occupied, "occupied region (bit 1)",
                         style.regionEdge});
  legend.add(LegendEntry{Swatch::kOutline, style.regionEdge, "empty region (bit 0)"});
}

}  // namespace lab::views
