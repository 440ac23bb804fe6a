#include "app/lab/views/map_view.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace lab::views {

using engine::DrawList;
using engine::Region;
using engine::Space;

void mapBounds(const engine::Map& map, Vec2& min, Vec2& max) {
  bool any = false;
  min = Vec2::Zero();
  max = Vec2::Zero();
  auto take = [&](const Vec2& p) {
    if (!p.allFinite()) return;
    if (!any) {
      min = max = p;
      any = true;
    }
    min = min.cwiseMin(p);
    max = max.cwiseMax(p);
  };
  for (const engine::Wall& w : map.walls) {
    take(w.a);
    take(w.b);
  }
  for (const engine::PointLandmark& l : map.landmarks) take(l.pos);
  auto region = [&](const Region& r) {
    if (r.kind == Region::Kind::kDisc) {
      take(r.center - Vec2(r.radius, r.radius));
      take(r.center + Vec2(r.radius, r.radius));
    } else {
      for (const Vec2& p : r.polygon) take(p);
    }
  };
  for (const Region& r : map.starts) region(r);
  for (const Region& r : map.goals) region(r);
  if (!any) max = Vec2(1.0, 1.0);
}

Color wallColor(const engine::Map& map, int color, const ViewStyle& style) {
  return paletteColor(map.palette, color, style.plainWall);
}

namespace {

// A translucent region with a stronger outline.
void drawRegion(DrawList& list, const Region& r, const Color& fill, const Color& edge,
                float edgePx) {
  if (r.kind == Region::Kind::kDisc) {
    if (fill.a > 0.0f) list.disc(r.center, r.radius, fill);
    list.circle(r.center, r.radius, edge, edgePx);
  } else {
    if (fill.a > 0.0f) list.polygon(r.polygon, fill);
    list.polyline(r.polygon, edge, edgePx, true);
  }
}

// Faint grid lines at multiples of step over the visible part of the map's box.
void drawGrid(const engine::Map& map, const engine::Camera& camera, const ViewStyle& style,
              double step, DrawList& list) {
  if (!(step > 0.0) || camera.toPixels(step) < 4.0) return;
  Vec2 lo, hi, vlo, vhi;
  mapBounds(map, lo, hi);
  camera.visibleWorld(vlo, vhi);
  lo = lo.cwiseMax(vlo);
  hi = hi.cwiseMin(vhi);
  if (lo.x() > hi.x() || lo.y() > hi.y()) return;
  float w = std::max(1.0f, style.px(style.gridPx));
  for (double x = std::ceil(lo.x() / step) * step; x <= hi.x(); x += step)
    list.line(Vec2(x, lo.y()), Vec2(x, hi.y()), style.grid, w);
  for (double y = std::ceil(lo.y() / step) * step; y <= hi.y(); y += step)
    list.line(Vec2(lo.x(), y), Vec2(hi.x(), y), style.grid, w);
}

}  // namespace

void drawRegionOutlines(const engine::Map& map, const ViewStyle& style, DrawList& list) {
  list.setSpace(Space::kWorld);
  float edge = style.px(style.outlinePx * 0.8f);
  for (const Region& r : map.starts)
    drawRegion(list, r, engine::colors::kTransparent, style.startEdge, edge);
  for (const Region& r : map.goals)
    drawRegion(list, r, engine::colors::kTransparent, style.goalEdge, edge);
}

void drawScaleBar(const engine::Camera& camera, const ViewStyle& style,
                  const MapViewConfig& config, DrawList& list) {
  double targetPx = config.scaleBarPx * style.scale;
  double metres = niceNumber(targetPx / camera.zoom(), true);
  double px = camera.toPixels(metres);
  Space saved = list.space();
  list.setSpace(Space::kScreen);
  float t = style.px(style.textPx);
  double m = style.px(style.marginPx);
  double x0 = m, y0 = camera.height() - m - 0.4 * t;
  Vec2 a(x0, y0), b(x0 + px, y0);
  std::string label = formatNumber(metres, metres) + " m";
  Vec2 textSize = DrawList::measureText(label, t);
  list.rect(Vec2(x0 - 0.4 * t, y0 - textSize.y() - 0.9 * t),
            Vec2(x0 + std::max(px, textSize.x()) + 0.4 * t, y0 + 0.7 * t), style.panel);
  float w = style.px(3.0f);
  list.line(a, b, style.ink, w, engine::LineCap::kButt);
  list.line(a - Vec2(0, 0.35 * t), a + Vec2(0, 0.35 * t), style.ink, w);
  list.line(b - Vec2(0, 0.35 * t), b + Vec2(0, 0.35 * t), style.ink, w);
  list.text(Vec2(x0 + 0.5 * px, y0 - 0.45 * t), label, style.ink, t, engine::Align::kBottom);
  list.setSpace(saved);
}

void drawWalls(const engine::Map& map, const engine::Camera& camera, const ViewStyle& style,
               const MapViewConfig& config, DrawList& list) {
  list.setSpace(Space::kWorld);
  // Plain walls first so that the landmark colours stay on top where walls meet.
  float ww = style.px(style.wallPx);
  for (int pass = 0; pass < 2; ++pass)
    for (const engine::Wall& w : map.walls)
      if ((w.color != 0) == (pass == 1))
        list.line(w.a, w.b, wallColor(map, w.color, style), ww, engine::LineCap::kRound);
  double r = config.landmarkRadius;
  bool ids = camera.toPixels(r) >= config.landmarkIdPx * 0.5 * style.scale;
  for (const engine::PointLandmark& l : map.landmarks) {
    list.disc(l.pos, r, wallColor(map, l.color, style));
    list.circle(l.pos, r, style.ink, style.px(1.5f));
    if (ids) {
      Vec2 s = camera.worldToScreen(l.pos);
      list.setSpace(Space::kScreen);
      list.text(s + Vec2(camera.toPixels(r) + 3.0, 0.0), std::to_string(l.id), style.ink,
                style.px(style.textPx), engine::Align::kLeft, engine::FontStyle::kBold);
      list.setSpace(Space::kWorld);
    }
  }
}

void drawMap(const engine::Map& map, const engine::Camera& camera, const ViewStyle& style,
             const MapViewConfig& config, DrawList& list) {
  list.setSpace(Space::kWorld);
  if (config.grid) drawGrid(map, camera, style, config.gridStep, list);
  float edge = style.px(style.outlinePx * 0.8f);
  for (const Region& r : map.starts) drawRegion(list, r, style.start, style.startEdge, edge);
  for (const Region& r : map.goals) drawRegion(list, r, style.goal, style.goalEdge, edge);
  if (config.walls) drawWalls(map, camera, style, config, list);
  if (config.scaleBar) drawScaleBar(camera, style, config, list);
}

void mapLegend(const engine::Map& map, const ViewStyle& style, Legend& legend) {
  legend.section("Map");
  legend.add(Swatch::kLine, style.plainWall, "plain wall");
  std::vector<bool> used(map.palette.size() + 1, false);
  for (const engine::Wall& w : map.walls)
    if (w.color >= 1 && w.color <= static_cast<int>(map.palette.size()))
      used[static_cast<size_t>(w.color)] = true;
  LegendEntry strip{Swatch::kStrip, style.plainWall, "landmark walls"};
  for (size_t c = 1; c < used.size(); ++c)
    if (used[c])
      strip.strip.push_back(paletteColor(map.palette, static_cast<int>(c), style.plainWall));
  if (!strip.strip.empty()) legend.add(strip);
  if (!map.landmarks.empty())
    legend.add(LegendEntry{Swatch::kDisc,
                           paletteColor(map.palette, map.landmarks[0].color, style.plainWall),
                           "point landmark", style.ink});
  if (!map.starts.empty()) legend.add(LegendEntry{Swatch::kFill, style.start, "start region",
                                                  style.startEdge});
  legend.add(LegendEntry{Swatch::kFill, style.goal, "goal region", style.goalEdge});
}

}  // namespace lab::views
