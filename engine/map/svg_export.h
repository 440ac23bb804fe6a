// Vector drawings of maps for slides and papers: walls in their landmark colours (plain walls
// dark grey), point landmarks, start (translucent green) and goal (translucent gold) regions,
// a scale bar and a title.
#pragma once

#include <string>

#include "engine/map/map.h"

namespace engine {

/// Drawing settings (our choices).
struct SvgOptions {
  double pixelsPerMetre = 40.0;   ///< drawing scale
  double margin = 0.6;            ///< white border around the map, metres
  double plainWallWidth = 0.06;   ///< stroke of plain walls, metres
  double colourWallWidth = 0.12;  ///< stroke of coloured (landmark) walls, metres
  double landmarkRadius = 0.12;   ///< point landmark marker, metres
  bool showRegions = true;        ///< draw start and goal regions
  bool showLandmarks = true;      ///< draw point landmarks with their ids
  bool showScaleBar = true;
  std::string title;  ///< "" = the map's name; a single space = no title
};

/// The SVG document (UTF-8 text). y points up in the map and down in SVG; the drawing flips it.
std::string mapToSvg(const Map& map, const SvgOptions& options = {});

/// Writes mapToSvg to `path` atomically.
bool saveSvg(const Map& map, const std::string& path, const SvgOptions& options,
             std::string& error);

}  // namespace engine
