// Shortest collision-free paths of the robot's disc centre into the goal regions, the yardstick
// of solution quality (book §7.2.3, docs/method.md). The centre must keep at least the robot
// radius from every wall, i.e. it moves outside the walls inflated into capsules. Shortest
// paths among capsules are straight tangents and arcs around wall ends; we replace each end's
// circle by a circumscribed polygon (aligned with the wall, so its sides run parallel to the
// wall) and search the visibility graph of those vertices. Lengths are therefore upper bounds
// that exceed the exact ones only on the arc parts, by at most 1/cos(pi/k) - 1 (2 % for the
// default k = 16 vertices).
#pragma once

#include <cstddef>
#include <utility>
#include <vector>

#include "engine/map/map.h"

namespace engine {

/// Resolution of the path search.
struct ShortestPathConfig {
  int arcVertices = 16;      ///< polygon vertices around each wall end, a multiple of 4 (>= 4)
  double goalSpacing = 0.1;  ///< metres between target points on a goal region's boundary
};

/// Shortest path lengths to the goals of one map for a disc of one radius.
class ShortestPaths {
 public:
  /// Builds the visibility graph and the distance of each vertex to the goals (Dijkstra from the
  /// goals). Walls with non-finite points are ignored.
  ShortestPaths(const Map& map, double radius, const ShortestPathConfig& config = {});

  /// Length (m) of the shortest path of the disc centre from p until it enters a goal region:
  /// 0 if p is in one, +infinity if p collides or no path exists.
  double toGoal(const Vec2& p) const;

  /// True iff the centre moving straight from a to b keeps at least the radius from all walls.
  bool clear(const Vec2& a, const Vec2& b) const;

  /// Number of graph vertices (free polygon vertices around wall ends).
  std::size_t vertexCount() const { return vertices_.size(); }

 private:
  struct Segment {
    Vec2 a, b, lo, hi;  // end points and bounding box
  };
  static constexpr std::size_t kNoVertex = static_cast<std::size_t>(-1);
  // Cost of going straight from p (graph vertex `vertex`, if it is one) into a goal region
  // (+inf if no target point is in sight).
  double straightToGoal(const Vec2& p, std::size_t vertex = kNoVertex) const;
  bool free(const Vec2& p) const;
  // True iff the line through vertex i in direction d supports i's polygon (both polygon
  // neighbours on one side): only such lines can be part of a shortest path bending at i.
  bool supports(std::size_t i, const Vec2& d) const;

  double radius_;
  std::vector<Segment> walls_;
  std::vector<Region> goals_;
  std::vector<Vec2> targets_;   // points on the goal boundaries (and the closest-point fallbacks)
  std::vector<Vec2> vertices_;  // free polygon vertices around wall ends
  std::vector<std::pair<Vec2, Vec2>> neighbours_;  // each vertex's polygon neighbours
  std::vector<double> dist_;    // shortest path length from each vertex into a goal
};

/// The rule for the episode step cap of a floor: max_steps = ceil(factor × the longest
/// shortest path to the goal from any free place / forward step). Factor 17 gives 1502 on
/// `maps/office.json` (longest path 22.08 m, forward 0.25 m), i.e. the default cap 1500 there,
/// and scales it with the floor (docs/simulation.md).
struct EpisodeCapConfig {
  double factor = 17.0;   ///< k: steps per forward step of the longest path, > 0
  double forward = 0.25;  ///< forward step of the robot, metres (MotionConfig::forward)
  double probe = 0.25;    ///< grid of probe places, metres
};

/// An episode cap and what it was computed from.
struct EpisodeCap {
  double longestPath = 0.0;  ///< metres, over the free places connected to a goal
  int maxSteps = 0;          ///< the cap (0 if no free place reaches a goal)
};

/// Computes the episode cap of a map for its robot radius (probe places: the centres of the
/// free cells of a `probe`-metre free-space grid).
EpisodeCap episodeCap(const Map& map, const EpisodeCapConfig& config = {});

}  // namespace engine
