// Agent steps per second for plain (tabular), TSTC and tiles on synthetic observation streams
// shaped like le-RLPR (7 colours + 13 RLPR bits) and metric (x, y, theta) observations: a
// random walk over a pool of observations, so that consecutive states are related, episodes
// of ~100 steps ending in a terminal reward. Run: build/<dir>/bench/agent_bench
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <numbers>
#include <random>
#include <vector>

#include "rl/agent.h"

namespace {

constexpr int kColours = 7;
constexpr int kBits = 13;
constexpr size_t kStream = size_t{1} << 20;

rl::Schema lerlprSchema() {
  rl::Schema s;
  for (int i = 0; i < kColours; ++i) {
    s.names.push_back(std::string(1, 'c').append(std::to_string(i + 1)));
    s.maxValues.push_back(7);
    s.taskDims.push_back(i);
  }
  for (int i = 0; i < kBits; ++i) {
    s.names.push_back(std::string(1, 'R').append(std::to_string(i + 1)));
    s.maxValues.push_back(1);
    s.structureDims.push_back(kColours + i);
  }
  s.continuousNames = {"x", "y", "theta"};
  return s;
}

// A pool of `distinct` random le-RLPR observations with metric poses, and a walk over it with
// small jumps (indices into the pool).
struct Stream {
  std::vector<rl::Observation> pool;
  std::vector<uint32_t> walk;
  const rl::Observation& operator[](size_t t) const { return pool[walk[t]]; }
};

Stream stream(size_t distinct, uint64_t seed) {
  std::mt19937_64 rng(seed);
  Stream s;
  s.pool.resize(distinct);
  for (rl::Observation& o : s.pool) {
    o.n = kColours + kBits;
    for (int i = 0; i < kColours; ++i)
      o.v[static_cast<size_t>(i)] = static_cast<int16_t>(rng() % 8);
    for (int i = 0; i < kBits; ++i)
      o.v[static_cast<size_t>(kColours + i)] = static_cast<int16_t>(rng() % 4 == 0);
    o.nc = 3;
    o.c = {static_cast<double>(rng() % 20000) * 1e-3, static_cast<double>(rng() % 12000) * 1e-3,
           static_cast<double>(rng() % 6283) * 1e-3, 0.0};
  }
  s.walk.resize(kStream);
  size_t at = 0;
  for (uint32_t& w : s.walk) {
    at = (at + distinct + rng() % 257 - 128) % distinct;
    w = static_cast<uint32_t>(at);
  }
  return s;
}

void runAgent(benchmark::State& state, const char* method) {
  rl::AgentConfig config;
  if (!rl::parseNamed(rl::methodNames(), method, config.method)) std::abort();
  rl::Agent agent(lerlprSchema(), 3, config);
  const Stream s = stream(static_cast<size_t>(state.range(0)), 7);
  std::mt19937_64 rng(1);
  size_t t = 0;
  int steps = 0;
  agent.beginEpisode(s[0], rng);
  for (auto _ : state) {
    t = (t + 1) & (kStream - 1);
    const bool terminal = ++steps == 100;
    const int a = agent.step(terminal ? -100.0 : 0.0, s[t], terminal, rng);
    benchmark::DoNotOptimize(a);
    if (terminal) {
      agent.endEpisode();
      agent.beginEpisode(s[t], rng);
      steps = 0;
    }
  }
  state.counters["steps/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["distinct"] = static_cast<double>(agent.distinctObservations());
}

void BM_AgentPlain(benchmark::State& state) { runAgent(state, "plain"); }
void BM_AgentTstc(benchmark::State& state) { runAgent(state, "tstc"); }
void BM_AgentTiles(benchmark::State& state) { runAgent(state, "tiles"); }

}  // namespace

BENCHMARK(BM_AgentPlain)->Arg(1000)->Arg(100000);
BENCHMARK(BM_AgentTstc)->Arg(1000)->Arg(100000);
BENCHMARK(BM_AgentTiles)->Arg(100000);
BENCHMARK_MAIN();
