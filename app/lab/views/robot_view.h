// The robot view: the disc with its heading, and the trails of the current and the last few
// episodes, older ones fading.
#pragma once

#include <deque>
#include <vector>

#include "app/lab/views/view_common.h"

namespace lab::views {

/// How many trails are kept (our choices).
struct TrailConfig {
  int episodes = 3;            ///< finished episodes kept besides the current one
  size_t maxPoints = 20000;    ///< points kept per episode (the oldest are dropped beyond)
  float oldestAlpha = 0.18f;   ///< opacity of the oldest kept trail (the current one is 0.9)
};

/// Positions of the robot in the current and the last few episodes, metres.
class Trail {
 public:
  /// An empty trail.
  explicit Trail(const TrailConfig& config = {});
  /// Starts a new episode's trail at `start`; the oldest kept episode may be dropped.
  void beginEpisode(const Vec2& start);
  /// Appends a position to the current episode (starts one if there is none).
  void add(const Vec2& p);
  /// Forgets every trail.
  void clear() { episodes_.clear(); }
  /// The kept trails, oldest first; the last one is the current episode.
  const std::deque<std::vector<Vec2>>& episodes() const { return episodes_; }
  /// The configuration.
  const TrailConfig& config() const { return config_; }

 private:
  TrailConfig config_;
  std::deque<std::vector<Vec2>> episodes_;
};

/// Draws the trails; `head` (may be null) extends the current one to the robot's position.
void drawTrail(const Trail& trail, const Vec2* head, const ViewStyle& style,
               engine::DrawList& list);

/// Draws the robot disc of `radius` metres at pose with a heading arrow.
void drawRobot(const engine::Pose& pose, double radius, const ViewStyle& style,
               engine::DrawList& list);

/// Legend rows of the robot view.
void robotLegend(bool trail, const ViewStyle& style, Legend& legend);

}  // namespace lab::views
