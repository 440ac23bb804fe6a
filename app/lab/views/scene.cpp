#include "app/lab/views/scene.h"

#include <cmath>

#include "rl/rlpr.h"

namespace lab::views {

using engine::Vec2;

double castMapRay(const engine::Map& map, const Vec2& origin, double angle, double range,
                  int& wall) {
  Vec2 d(std::cos(angle), std::sin(angle));
  double best = range;
  wall = -1;
  for (size_t i = 0; i < map.walls.size(); ++i) {
    const engine::Wall& w = map.walls[i];
    Vec2 e = w.b - w.a;
    double denom = engine::cross(d, e);
    if (std::abs(denom) < 1e-12) continue;  // parallel: grazing rays see the wall's ends
    Vec2 ao = w.a - origin;
    double t = engine::cross(ao, e) / denom;
    double u = engine::cross(ao, d) / denom;
    if (t >= 0.0 && t < best && u >= 0.0 && u <= 1.0) {
      best = t;
      wall = static_cast<int>(i);
    }
  }
  return best;
}

void captureScene(const Perception& perception, const engine::Pose& pose, Scene& scene) {
  const engine::SensorConfig& sensing = perception.sensing();
  scene.pose = pose;
  scene.radius = perception.map().robot.radius;
  scene.laser = sensing.source == engine::SensorSource::kLaser;
  scene.range = sensing.range;
  scene.rlprCounts = perception.config().observer.rlpr.counts;
  perception.observeAt(pose, scene.percept, scene.observation);

  rl::Percept rp;
  toRlPercept(scene.percept, pose, rp);
  perception.observer().geometry(rp, scene.geometry);
  // Observers without a structure space (task space, metric) still get the RLPR picture: it
  // shows the structure the robot is in, as `rlpr-lab observe` prints it.
  if (scene.geometry.regions.empty()) {
    rl::RlprObserver rlpr(perception.config().observer.rlpr);
    rl::ObserverGeometry g;
    rlpr.geometry(rp, g);
    scene.geometry.regions = std::move(g.regions);
    scene.geometry.rlprRange = g.rlprRange;
  }

  scene.rays.clear();
  Vec2 origin(pose.x, pose.y);
  for (size_t i = 0; i < scene.percept.colors.size(); ++i) {
    SceneRay r;
    r.angle = engine::colorRayAngle(sensing, static_cast<int>(i));
    r.color = scene.percept.colors[i];
    int wall = -1;
    double dist = castMapRay(perception.map(), origin, pose.theta + r.angle, sensing.range, wall);
    r.hit = wall >= 0;
    r.end = origin + dist * Vec2(std::cos(pose.theta + r.angle), std::sin(pose.theta + r.angle));
    scene.rays.push_back(r);
  }
}

}  // namespace lab::views
