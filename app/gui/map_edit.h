// Edits of a map in memory, free of any UI: picking elements under the mouse, box selection,
// deleting and moving a selection, cutting doors into walls, adding landmarks.
#pragma once

#include <optional>
#include <vector>

#include "engine/map/map.h"

namespace gui {

using engine::Vec2;

/// The kinds of map elements the editor selects.
enum class ElementKind { kWall, kLandmark, kStart, kGoal };

/// One map element: its kind and index in the map's list of that kind.
struct ElementRef {
  ElementKind kind = ElementKind::kWall;
  int index = 0;
  friend bool operator==(const ElementRef&, const ElementRef&) = default;
};

/// A set of selected elements, each list sorted and unique.
struct Selection {
  std::vector<int> walls;
  std::vector<int> landmarks;
  std::vector<int> starts;
  std::vector<int> goals;

  /// True if nothing is selected.
  bool empty() const { return walls.empty() && landmarks.empty() && starts.empty() && goals.empty(); }
  /// Number of selected elements.
  size_t size() const { return walls.size() + landmarks.size() + starts.size() + goals.size(); }
  /// Deselects everything.
  void clear() { *this = Selection{}; }
  /// True if `e` is selected.
  bool contains(const ElementRef& e) const;
  /// Adds `e` (no duplicates).
  void add(const ElementRef& e);
  /// Selects `e` if it was not selected, else deselects it.
  void toggle(const ElementRef& e);
  /// Adds every element of `other`.
  void merge(const Selection& other);
  /// Drops indices that no longer exist in `map`.
  void clamp(const engine::Map& map);
};

/// The element nearest to `p` within `tolerance` metres: landmarks first, then walls (distance
/// to the segment), then regions containing p (goals before starts, later ones first).
std::optional<ElementRef> pickElement(const engine::Map& map, const Vec2& p, double tolerance);

/// Elements lying entirely inside the box [min, max] (corners in any order).
Selection boxSelect(const engine::Map& map, const Vec2& a, const Vec2& b);

/// Removes the selected elements; false if nothing was selected.
bool deleteSelection(engine::Map& map, const Selection& sel);

/// Moves the selected elements by `delta` metres; false if nothing was selected.
bool moveSelection(engine::Map& map, const Selection& sel, const Vec2& delta);

/// Where a door cut lands: the wall nearest to a click and the gap's two ends on it.
struct DoorCut {
  int wall = -1;
  Vec2 from = Vec2::Zero();  ///< end of the gap towards wall.a
  Vec2 to = Vec2::Zero();    ///< end of the gap towards wall.b
};

/// The gap of `width` metres centred on the projection of `p` onto the nearest wall within
/// `tolerance` metres (shifted to stay inside the wall); nullopt if no wall is near or the wall
/// is not longer than the gap.
std::optional<DoorCut> planDoor(const engine::Map& map, const Vec2& p, double width,
                                double tolerance);

/// Cuts the planned gap: the wall becomes its pieces before and after the gap (pieces shorter
/// than `minPiece` metres are dropped). False if the plan does not fit the map.
bool cutDoor(engine::Map& map, const DoorCut& cut, double minPiece);

/// Smallest landmark id not used in the map (starting at 1).
int nextLandmarkId(const engine::Map& map);

/// The wall endpoint nearest to `p` within `tolerance` metres (the point itself), if any.
std::optional<Vec2> nearestEndpoint(const engine::Map& map, const Vec2& p, double tolerance);

/// Moves every wall endpoint equal to `from` (within 1e-9 m) to `to`; false if none was.
bool moveEndpoint(engine::Map& map, const Vec2& from, const Vec2& to);

}  // namespace gui
