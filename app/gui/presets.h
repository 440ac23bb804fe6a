// Classroom presets: one click loads a map, a representation and the views for a lecture demo.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "app/lab/config.h"
#include "app/lab/grid_world.h"
#include "app/lab/views/frame.h"
#include "engine/geom/geometry.h"

namespace gui {

/// One preset (our choices of what each demo shows).
struct Preset {
  std::string name;                    ///< id for --preset ("le-rlpr-explained")
  std::string title;                   ///< menu text
  std::string description;             ///< tooltip
  std::string map = "maps/office.json";
  rl::ObserverKind repr = rl::ObserverKind::kLeRlpr;
  lab::MethodChoice method;            ///< unset: auto
  bool compare = false;                ///< a second run side by side
  std::optional<rl::ObserverKind> compareRepr;  ///< unset: the compared run's as it is
  lab::MethodChoice compareMethod;              ///< unset: auto
  lab::views::ViewSet views;
  bool train = false;                  ///< start training
  int speed = 0;                       ///< actions per frame (0 = as fast as possible)
  /// Slow motion in lecture mode: one action every few seconds, each shown with the
  /// observation that caused it (outside lecture mode: paused, → steps).
  bool slowMotion = false;
  /// The grid world of the book's Example 1.1 instead of the robot: the map read as a grid,
  /// `gridAlgo` stepped by the editor (no live training runs).
  bool gridWorld = false;
  lab::GridAlgo gridAlgo = lab::GridAlgo::kValueIteration;
  bool inspect = false;                ///< place the robot at `pose` and explain its observation
  engine::Pose pose;                   ///< metres, radians
  bool observationPanel = false;       ///< show the observation panel (else the live panel)
  bool focus = false;                  ///< zoom to focusCenter instead of the whole map
  engine::Vec2 focusCenter = engine::Vec2::Zero();  ///< metres
  double focusWidth = 10.0;            ///< metres across the view
  /// The primary run starts from the learned table of `gui --from RUN` (transfer); without
  /// one it learns from nothing and the status bar says how to start it.
  bool fromRun = false;
};

/// The shipped presets, in menu order (the order of a lecture: keys 1-9 in lecture mode).
const std::vector<Preset>& presets();

/// The preset called `name`, or nullptr.
const Preset* findPreset(const std::string& name);

}  // namespace gui
