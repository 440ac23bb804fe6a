#include "app/lab/views/perception_view.h"

#include <cmath>

#include "app/lab/views/map_view.h"

namespace lab::views {

using engine::DrawList;
using engine::Space;

namespace {

// A colour-view ray: white-cored line in the colour it saw, grey when it saw a plain wall.
Color rayColor(const engine::Map& map, int color, const ViewStyle& style) {
  return paletteColor(map.palette, color, style.plainWall.withAlpha(0.7f));
}

}  // namespace

void drawPerception(const engine::Map& map, const Scene& scene, const engine::Camera& camera,
                    const ViewStyle& style, const PerceptionViewConfig& config,
                    DrawList& list) {
  list.setSpace(Space::kWorld);
  const engine::Pose& pose = scene.pose;
  Vec2 origin(pose.x, pose.y);

  // A dark translucent halo over the perceived segments: a hue of no palette colour.
  if (config.segments && !scene.laser)
    for (const engine::SeenSegment& s : scene.percept.segments)
      list.line(engine::toWorldFrame(pose, s.a), engine::toWorldFrame(pose, s.b),
                style.highlight, style.px(style.highlightPx), engine::LineCap::kRound);

  if (config.laser && scene.laser) {
    float w = std::max(1.0f, style.px(style.laserPx));
    for (const Vec2& p : scene.percept.laserPoints)
      if (p.allFinite()) list.line(origin, engine::toWorldFrame(pose, p), style.laser, w);
    for (const engine::SeenSegment& s : scene.percept.segments)
      list.line(engine::toWorldFrame(pose, s.a), engine::toWorldFrame(pose, s.b),
                style.extracted, style.px(style.wallPx * 0.9f), engine::LineCap::kRound);
  }

  if (config.landmarks)
    for (const engine::LandmarkSighting& l : scene.percept.landmarks) {
      Vec2 p = origin + l.distance * Vec2(std::cos(pose.theta + l.bearing),
                                          std::sin(pose.theta + l.bearing));
      list.line(origin, p, paletteColor(map.palette, l.color, style.plainWall).withAlpha(0.6f),
                style.px(style.rayPx * 0.6f));
    }

  if (config.rays)
    for (const SceneRay& r : scene.rays) {
      Color c = rayColor(map, r.color, style);
      // A thin dark core line under the colour keeps light colours (yellow) visible on white.
      list.line(origin, r.end, style.ink.withAlpha(0.35f), style.px(style.rayPx) + 2.0f);
      list.line(origin, r.end, c, style.px(style.rayPx));
      if (r.hit) {
        // Hit markers keep their pixel size at any zoom.
        double rad = style.px(4.5f) / camera.zoom();
        list.disc(r.end, rad, c);
        list.circle(r.end, rad, style.ink, style.px(1.2f));
      }
    }
}

void perceptionLegend(const engine::Map& map, const Scene& scene, const ViewStyle& style,
                      Legend& legend) {
  legend.section("Perception");
  LegendEntry rays{Swatch::kStrip, style.plainWall, "colour-view ray (colour hit)"};
  for (int c = 1; c <= static_cast<int>(map.palette.size()); ++c)
    rays.strip.push_back(paletteColor(map.palette, c, style.plainWall));
  legend.add(rays);
  legend.add(Swatch::kLine, style.plainWall.withAlpha(0.7f), "ray to plain wall / nothing");
  if (scene.laser) {
    legend.add(Swatch::kFaint, style.laser.withAlpha(0.6f), "laser beams");
    legend.add(Swatch::kLine, style.extracted, "extracted lines");
  } else {
    legend.add(Swatch::kLine, style.highlight, "perceived wall segments");
  }
  if (!scene.percept.landmarks.empty())
    legend.add(Swatch::kFaint, style.plainWall, "landmark sight lines");
}

}  // namespace lab::views
