// Simulation throughput on the default office (maps/office.json):
//   Box2dStep   the bare Box2D world step in the same setup (walls as edges, one dynamic disc),
//   WorldStep   one action (motion noise, exact swept collision test, Box2D step),
//   SimStep     one full simulation step with all default sensing: action + colour views +
//               visible segments within 2.5 m + point landmarks (target >= 200 000 items/s on
//               the office; also on the large real office),
//   SenseLaser  one 360-beam laser scan with line extraction (for reference).
// Run: build/<dir>/bench/sim_bench  (or --benchmark_filter=SimStep/office).
#include <benchmark/benchmark.h>
#include <box2d/box2d.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "base/random.h"
#include "engine/map/map_io.h"
#include "engine/sim/sensors.h"
#include "engine/sim/world.h"
#include "rlpr_paths.h"

namespace {

using engine::Map;
using engine::Pose;

// A shipped map by name, loaded once.
const Map& shippedMap(const std::string& name) {
  static std::map<std::string, Map> maps;
  auto it = maps.find(name);
  if (it != maps.end()) return it->second;
  std::string error;
  auto m = engine::loadMap(std::string(RLPR_SOURCE_DIR) + "/maps/" + name + ".json", error);
  if (!m) {
    std::fprintf(stderr, "sim_bench: %s\n", error.c_str());
    std::exit(1);
  }
  return maps.emplace(name, std::move(*m)).first->second;
}

const Map& office() { return shippedMap("office"); }

// Collision-free poses spread over the office, to restart from after a collision.
std::vector<Pose> freePoses(const engine::World& world, int n) {
  std::mt19937_64 rng(99);
  Eigen::Vector2d lo = world.map().walls[0].a, hi = lo;
  for (const auto& w : world.map().walls) {
    lo = lo.cwiseMin(w.a.cwiseMin(w.b));
    hi = hi.cwiseMax(w.a.cwiseMax(w.b));
  }
  std::vector<Pose> poses;
  while (static_cast<int>(poses.size()) < n) {
    Pose p{base::uniformReal(rng, lo.x(), hi.x()), base::uniformReal(rng, lo.y(), hi.y()),
           base::uniformReal(rng, -engine::kPi, engine::kPi)};
    if (!world.poseCollides(p)) poses.push_back(p);
  }
  return poses;
}

// The bare Box2D step: the same walls and disc, one velocity step per action.
void Box2dStep(benchmark::State& state) {
  const Map& map = office();
  b2World physics(b2Vec2(0.0f, 0.0f));
  b2BodyDef wallDef;
  b2Body* walls = physics.CreateBody(&wallDef);
  for (const auto& w : map.walls) {
    b2EdgeShape edge;
    edge.SetTwoSided(b2Vec2(static_cast<float>(w.a.x()), static_cast<float>(w.a.y())),
                     b2Vec2(static_cast<float>(w.b.x()), static_cast<float>(w.b.y())));
    walls->CreateFixture(&edge, 0.0f);
  }
  b2BodyDef rd;
  rd.type = b2_dynamicBody;
  rd.bullet = true;
  rd.fixedRotation = true;
  rd.allowSleep = false;
  b2Body* robot = physics.CreateBody(&rd);
  b2CircleShape disc;
  disc.m_radius = static_cast<float>(map.robot.radius) - b2_polygonRadius;
  robot->CreateFixture(&disc, 1.0f);
  engine::World world(map, engine::MotionConfig{});
  std::vector<Pose> starts = freePoses(world, 256);
  std::mt19937_64 rng(1);
  size_t k = 0;
  float angle = 0.0f;
  robot->SetTransform(b2Vec2(static_cast<float>(starts[0].x), static_cast<float>(starts[0].y)),
                      0.0f);
  for (auto _ : state) {
    angle += static_cast<float>(base::uniformReal(rng, -0.5, 0.5));
    robot->SetLinearVelocity(b2Vec2(std::cos(angle), std::sin(angle)));
    physics.Step(0.25f, 8, 3);
    robot->SetLinearVelocity(b2Vec2(0.0f, 0.0f));
    bool touching = false;
    for (b2ContactEdge* e = robot->GetContactList(); e; e = e->next)
      touching |= e->contact->IsTouching();
    if (touching) {
      const Pose& s = starts[++k % starts.size()];
      robot->SetTransform(b2Vec2(static_cast<float>(s.x), static_cast<float>(s.y)), 0.0f);
    }
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(Box2dStep);

void WorldStep(benchmark::State& state) {
  engine::World world(office(), engine::MotionConfig{});
  std::vector<Pose> starts = freePoses(world, 256);
  std::mt19937_64 rng(1);
  size_t k = 0;
  world.setPose(starts[0]);
  for (auto _ : state) {
    auto r = world.step(base::uniformInt(rng, 0, engine::kNumActions - 1), rng);
    if (r.collision) world.setPose(starts[++k % starts.size()]);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(WorldStep);

void SimStep(benchmark::State& state, const char* mapName) {
  engine::World world(shippedMap(mapName), engine::MotionConfig{});
  engine::SensorConfig sensing;
  sensing.segmentRange = 2.5;  // the RLPR range the training session uses
  std::vector<Pose> starts = freePoses(world, 256);
  std::mt19937_64 rng(1);
  engine::Percept percept;
  size_t k = 0, segments = 0;
  world.setPose(starts[0]);
  for (auto _ : state) {
    auto r = world.step(base::uniformInt(rng, 0, engine::kNumActions - 1), rng);
    if (r.collision) world.setPose(starts[++k % starts.size()]);
    engine::sense(world, sensing, rng, percept);
    segments += percept.segments.size();
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["segments"] =
      static_cast<double>(segments) / static_cast<double>(state.iterations());
}
BENCHMARK_CAPTURE(SimStep, office, "office");
// The same on the 48 × 24 m "real office" (153 walls): the grid keeps the cost flat.
BENCHMARK_CAPTURE(SimStep, real_office, "real-office");

void SenseLaser(benchmark::State& state) {
  engine::World world(office(), engine::MotionConfig{});
  engine::SensorConfig sensing;
  sensing.source = engine::SensorSource::kLaser;
  sensing.segmentRange = 2.5;
  std::vector<Pose> starts = freePoses(world, 256);
  std::mt19937_64 rng(1);
  engine::Percept percept;
  size_t k = 0;
  for (auto _ : state) {
    engine::senseAt(world, starts[++k % starts.size()], sensing, rng, percept);
    benchmark::DoNotOptimize(percept.segments.data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(SenseLaser);

}  // namespace

BENCHMARK_MAIN();
