// The map view: 1 m grid, start and goal regions, walls in their landmark colours, point
// landmarks and a scale bar.
#pragma once

#include "app/lab/views/view_common.h"
#include "engine/map/map.h"

namespace lab::views {

/// Map view options (our choices).
struct MapViewConfig {
  bool grid = true;           ///< faint grid lines
  double gridStep = 1.0;      ///< grid spacing, metres
  bool scaleBar = true;       ///< scale bar in the bottom-left corner
  double scaleBarPx = 120.0;  ///< target scale bar length before the UI scale, pixels
  double landmarkRadius = 0.12;  ///< drawn radius of point landmarks, metres
  double landmarkIdPx = 22.0;    ///< show landmark ids when that radius is at least this many px
  /// Walls and point landmarks (a frame with a heat map leaves them out here and draws them
  /// once over the heat map instead).
  bool walls = true;
};

/// The bounding box of walls, landmarks and regions, metres (a 1 m box at the origin if empty).
void mapBounds(const engine::Map& map, Vec2& min, Vec2& max);

/// The colour a wall is drawn in: its palette colour, or the style's plain-wall grey.
Color wallColor(const engine::Map& map, int color, const ViewStyle& style);

/// Draws the map (world space; the scale bar in screen space) for `camera`.
void drawMap(const engine::Map& map, const engine::Camera& camera, const ViewStyle& style,
             const MapViewConfig& config, engine::DrawList& list);

/// Walls and point landmarks only (e.g. again on top of a heat map).
void drawWalls(const engine::Map& map, const engine::Camera& camera, const ViewStyle& style,
               const MapViewConfig& config, engine::DrawList& list);

/// Outlines of the start and goal regions only (on top of a heat map).
void drawRegionOutlines(const engine::Map& map, const ViewStyle& style, engine::DrawList& list);

/// The scale bar alone: a nice length of about config.scaleBarPx pixels, bottom-left.
void drawScaleBar(const engine::Camera& camera, const ViewStyle& style, const MapViewConfig& config,
                  engine::DrawList& list);

/// Legend rows of the map view: plain wall, the palette colours used, landmarks, start, goal.
void mapLegend(const engine::Map& map, const ViewStyle& style, Legend& legend);

}  // namespace lab::views
