// Throughput of learning on the default office: whole training episodes (simulation, sensing,
// observation, Q(λ) update) in actions/s, next to the bare simulation step (no sensing, no
// learning) and the step with sensing, measured in the same process.
#include <benchmark/benchmark.h>

#include "app/lab/session.h"
#include "app/lab/training.h"
#include "engine/sim/episode.h"
#include "engine/sim/sensors.h"
#include "engine/sim/world.h"

namespace {

engine::Map office() {
  engine::Map m;
  std::string error;
  if (!lab::loadConfigMap("maps/office.json", m, error)) std::abort();
  return m;
}

void BM_TrainActions(benchmark::State& state, const char* repr, const char* method) {
  engine::Map map = office();
  lab::TrainConfig c;
  c.eval.starts = 1;
  std::string error;
  if (!lab::setConfigValue(c, "repr", repr, error) ||
      !lab::setConfigValue(c, "method", method, error)) {
    state.SkipWithError(error.c_str());
    return;
  }
  auto s = lab::startRun(map, c, error);
  if (!s) {
    state.SkipWithError(error.c_str());
    return;
  }
  // Warm up: past the first episodes the table has grown and episodes are longer.
  for (int i = 0; i < 2000; ++i) s->trainEpisode();
  long actions = 0;
  for (auto _ : state) actions += s->trainEpisode().steps;
  state.SetItemsProcessed(actions);
  state.counters["obs"] = static_cast<double>(s->agent().distinctObservations());
}

void BM_BareStep(benchmark::State& state) {
  engine::Map map = office();
  engine::World world(map, engine::MotionConfig{});
  std::string error;
  auto sampler = engine::StartSampler::create(map, error);
  std::mt19937_64 rng(1);
  world.setPose(sampler->sample(rng));
  for (auto _ : state) {
    engine::StepResult r = world.step(static_cast<int>(rng() % 3), rng);
    if (r.collision) world.setPose(sampler->sample(rng));
  }
  state.SetItemsProcessed(state.iterations());
}

}  // namespace

BENCHMARK_CAPTURE(BM_TrainActions, le_rlpr_tstc, "le-rlpr", "tstc")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_TrainActions, le_rlpr_plain, "le-rlpr", "plain")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_TrainActions, metric_tiles, "metric", "tiles")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BareStep);
BENCHMARK_MAIN();
