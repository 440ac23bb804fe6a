#include "tests/app/views/view_test_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "engine/render/image.h"
#include "rlpr_paths.h"

namespace fs = std::filesystem;

namespace lab::views::test {

using engine::Vec2;

engine::Map smallOffice() {
  engine::Map map;
  map.name = "test-office";
  auto wall = [&](Vec2 a, Vec2 b, int color) { map.walls.push_back({a, b, color}); };
  wall({0, 0}, {8, 0}, 0);
  wall({8, 0}, {8, 5}, 3);
  wall({8, 5}, {0, 5}, 0);
  wall({0, 5}, {0, 0}, 5);
  // The dividing wall with a doorway at y in [2, 3].
  wall({4, 0}, {4, 2}, 1);
  wall({4, 3}, {4, 5}, 2);
  wall({5.5, 3.5}, {7, 3.5}, 4);
  map.landmarks.push_back({1, Vec2(2, 4), 6});
  engine::Region start;
  start.polygon = {{0.5, 0.5}, {3, 0.5}, {3, 2}, {0.5, 2}};
  map.starts.push_back(start);
  engine::Region goal;
  goal.kind = engine::Region::Kind::kDisc;
  goal.center = Vec2(6.8, 1.2);
  goal.radius = 0.6;
  map.goals.push_back(goal);
  return map;
}

TrainConfig testConfig() {
  TrainConfig c;
  c.map = "test-office";
  c.episodes = 0;
  c.seed = 7;
  c.eval.starts = 4;
  return c;
}

std::unique_ptr<Session> makeSession(const TrainConfig& config) {
  std::string error;
  auto s = startRun(smallOffice(), config, error);
  EXPECT_TRUE(s) << error;
  return s;
}

void fillAgentByHand(Session& session) {
  const engine::Map& map = session.map();
  const Vec2 goal = map.goals[0].center;
  const double turn = engine::degToRad(session.config().motion.turnDeg);
  engine::Percept percept;
  rl::Observation obs;
  for (double y = 0.125; y < 5.0; y += 0.25)
    for (double x = 0.125; x < 8.0; x += 0.25) {
      if (x > 4.5 && y > 3.5) continue;
      bool free = true;
      for (const engine::Wall& w : map.walls)
        if (engine::distancePointSegment(Vec2(x, y), w.a, w.b) < map.robot.radius) free = false;
      if (!free) continue;
      double bearing = std::atan2(goal.y() - y, goal.x() - x);
      double dist = (goal - Vec2(x, y)).norm();
      for (int h = 0; h < 12; ++h) {
        double theta = 2.0 * engine::kPi * h / 12;
        session.perception().observeAt(engine::Pose{x, y, theta}, percept, obs);
        const double dirs[3] = {theta, theta + turn, theta - turn};
        double q[3];
        for (int a = 0; a < 3; ++a) {
          q[a] = 50.0 - 5.0 * dist + 10.0 * std::cos(dirs[a] - bearing);
          // Actions heading for a wall within half a metre lose: near walls the structure
          // decides (non-decision states), in the open the goal does (decision states).
          Vec2 ahead = Vec2(x, y) + 0.5 * Vec2(std::cos(dirs[a]), std::sin(dirs[a]));
          for (const engine::Wall& w : map.walls)
            if (engine::distancePointSegment(ahead, w.a, w.b) < 0.35) {
              q[a] -= 40.0;
              break;
            }
        }
        // Visited often enough to count for SITSA (n_visit).
        session.agent().setQValues(obs, q, 100);
      }
    }
}

Offscreen* sharedScreen(int width, int height, std::string& error) {
  static std::unique_ptr<Offscreen> screen;
  static std::string initError;
  if (!screen && initError.empty()) {
    auto s = std::make_unique<Offscreen>();
    if (s->init(width, height, initError)) screen = std::move(s);
  }
  if (!screen) {
    error = initError;
    return nullptr;
  }
  screen->resize(width, height);
  return screen.get();
}

std::string checkGolden(const std::string& name, const std::vector<uint8_t>& rgba, int width,
                        int height, int maxTolerance, double meanTolerance) {
  fs::path golden = fs::path(RLPR_SOURCE_DIR) / "tests" / "app" / "views" / "golden" /
                    (name + ".png");
  std::string error;
  const char* update = std::getenv("RLPR_UPDATE_GOLDEN");
  if (update && std::string(update) == "1") {
    fs::create_directories(golden.parent_path());
    if (!engine::writePng(golden.string(), width, height, rgba, error)) return error;
    return "";
  }
  fs::path out = fs::path(RLPR_BINARY_DIR) / "test-output" / "views";
  fs::create_directories(out);
  std::string actual = (out / (name + ".actual.png")).string();
  int gw = 0, gh = 0;
  std::vector<uint8_t> expected;
  if (!engine::readPng(golden.string(), gw, gh, expected, error)) {
    engine::writePng(actual, width, height, rgba, error);
    return "no golden " + golden.string() + " (actual saved as " + actual +
           "; create it with RLPR_UPDATE_GOLDEN=1)";
  }
  if (gw != width || gh != height) {
    engine::writePng(actual, width, height, rgba, error);
    return "golden " + golden.string() + " is " + std::to_string(gw) + "x" + std::to_string(gh) +
           ", the image " + std::to_string(width) + "x" + std::to_string(height);
  }
  std::vector<uint8_t> diff;
  engine::ImageDiff d = engine::compareImages(expected, rgba, width, height, &diff);
  if (d.maxDiff <= maxTolerance && d.meanDiff <= meanTolerance) return "";
  std::string diffPath = (out / (name + ".diff.png")).string();
  engine::writePng(actual, width, height, rgba, error);
  engine::writePng(diffPath, width, height, diff, error);
  return name + ": max difference " + std::to_string(d.maxDiff) + " (tolerance " +
         std::to_string(maxTolerance) + "), mean " + std::to_string(d.meanDiff) +
         " (tolerance " + std::to_string(meanTolerance) + "), " +
         std::to_string(d.differingPixels) + " pixels differ; see " + actual + " and " +
         diffPath;
}

}  // namespace lab::views::test
