// What the tool implementations share: their factories, preview colours and small drawing and
// formatting helpers.
#pragma once

#include <memory>
#include <string>

#include "app/gui/tool.h"

namespace gui {

/// Preview colour of edits in progress.
inline constexpr engine::Color kPreview = engine::Color::hex(0x1E88E5);
/// Highlight of selected elements.
inline constexpr engine::Color kSelected = engine::Color::hex(0xFF4081);
/// Marker of a snap target.
inline constexpr engine::Color kSnapMark = engine::Color::hex(0xFF9800);

std::unique_ptr<Tool> makeSelectTool();
std::unique_ptr<Tool> makeWallTool();
std::unique_ptr<Tool> makeDoorTool();
std::unique_ptr<Tool> makePaintTool();
std::unique_ptr<Tool> makeLandmarkTool();
std::unique_ptr<Tool> makeRegionTool(bool goal);
std::unique_ptr<Tool> makeInspectTool();
std::unique_ptr<Tool> makeCalibrateTool();

/// "2.50 m".
std::string formatLength(double metres);
/// "15.0°".
std::string formatDegrees(double degrees);

/// Highlights the selected elements (world space).
void drawSelection(const engine::Map& map, const Selection& sel, const engine::Camera& camera,
                   engine::DrawList& list);

/// A ring around a snapped point, its size in pixels (world space list, any zoom).
void drawSnapMark(const Snapped& s, const engine::Camera& camera, engine::DrawList& list);

/// A small text label next to a world point (screen-space text; restores world space).
void drawTag(const Vec2& world, const std::string& text, const engine::Camera& camera,
             engine::DrawList& list);

/// Parses typed "LENGTH" or "LENGTH,ANGLE" (metres, degrees; ',' ';' '<' '@' or spaces
/// between); false if it is not that.
bool parseLengthAngle(const std::string& text, double& length, double& angleDeg, bool& hasAngle);

/// Appends typed characters allowed in a length/angle entry to `buffer`; Backspace erases.
/// Returns true if the buffer changed.
bool editNumberBuffer(const ViewportInput& in, std::string& buffer);

}  // namespace gui
