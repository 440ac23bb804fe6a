// Throughput of a whole training run, the way `rlpr-lab train` runs it (lab::train's order of
// learning episodes and evaluations, so the curve is the run's own), with the CPU time of this
// thread split into learning and evaluation, per block of episodes as the table grows.
//
//   run_bench [--map M] [--episodes N] [--block B] [--set PATH=VALUE ...] [--out DIR]
//
// Defaults: the default configuration (le-RLPR, TSTC, maps/office.json, 20 000 episodes,
// evaluation from 100 starts every 500 episodes), blocks of 2 000 episodes. The last line is
// the whole run: learning actions per CPU second of learning + evaluation (what `train`
// reports, without I/O), and a checksum of the evaluation curve so runs can be compared. --out
// writes the run folder as `train` does (the same episodes.csv but wall_s, the same eval.csv).
#include <time.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "app/lab/session.h"
#include "app/lab/training.h"

namespace {

double cpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// FNV-1a over the bytes of the evaluation numbers.
void mix(uint64_t& h, const void* data, size_t n) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (size_t i = 0; i < n; ++i) {
    h ^= p[i];
    h *= 0x100000001b3ull;
  }
}

struct Block {
  int from = 0, to = 0;
  long learnActions = 0, evalActions = 0;
  int evalEpisodes = 0;
  double learnCpu = 0.0, evalCpu = 0.0;
  size_t observations = 0;
};

double rate(long actions, double seconds) {
  return seconds > 0.0 ? static_cast<double>(actions) / seconds : 0.0;
}

[[noreturn]] void usage(const char* why) {
  std::fprintf(stderr,
               "run_bench: %s\nusage: run_bench [--map M] [--episodes N] [--block B] "
               "[--set PATH=VALUE ...] [--out DIR]\n",
               why);
  std::exit(2);
}

}  // namespace

int main(int argc, char** argv) {
  lab::TrainConfig config;
  int block = 2000;
  std::string error, out;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (i + 1 >= argc) usage(("missing value after " + a).c_str());
    const std::string v = argv[++i];
    if (a == "--map") {
      config.map = v;
    } else if (a == "--episodes") {
      config.episodes = std::atoi(v.c_str());
    } else if (a == "--block") {
      block = std::max(1, std::atoi(v.c_str()));
    } else if (a == "--out") {
      out = v;
    } else if (a == "--set") {
      if (!lab::setConfigField(config, v, error)) usage(error.c_str());
    } else {
      usage(("unknown option " + a).c_str());
    }
  }
  engine::Map map;
  if (!lab::loadConfigMap(config.map, map, error)) usage(error.c_str());
  auto session = lab::startRun(map, config, error);
  if (!session) usage(error.c_str());
  const lab::TrainConfig& c = session->config();

  std::vector<Block> blocks;
  lab::TrainResult result;
  uint64_t curve = 0xcbf29ce484222325ull;
  Block cur;
  auto evaluate = [&](int episode) {
    const double t0 = cpuSeconds();
    lab::EvalRecord e = session->evaluate(session->testStarts());
    cur.evalCpu += cpuSeconds() - t0;
    cur.evalActions += e.actions;
    cur.evalEpisodes += e.starts;
    e.episode = episode;
    result.evals.push_back(e);
    const double values[] = {e.successRate, e.collisionRate, e.meanSteps.value_or(-1.0),
                             e.meanPathRatio.value_or(-1.0), e.meanReturn};
    mix(curve, values, sizeof values);
    mix(curve, &e.statesSeen, sizeof e.statesSeen);
  };
  evaluate(0);
  for (int ep = 1; ep <= c.episodes; ++ep) {
    const double t0 = cpuSeconds();
    const lab::EpisodeRecord r = session->trainEpisode();
    cur.learnCpu += cpuSeconds() - t0;
    cur.learnActions += r.steps;
    result.episodes.push_back(r);
    result.actions += r.steps;
    if ((c.eval.every > 0 && ep % c.eval.every == 0) || ep == c.episodes) evaluate(ep);
    if (ep % block == 0 || ep == c.episodes) {
      cur.to = ep;
      cur.observations = session->agent().distinctObservations();
      blocks.push_back(cur);
      cur = Block{};
      cur.from = ep;
    }
  }

  std::printf(
      "%s, %s on %s, %d episodes, eval %d starts every %d, seed %llu (CPU time, one "
      "thread)\n",
      rl::observerName(c.repr), rl::methodName(c.agent.method), c.map.c_str(), c.episodes,
      c.eval.starts, c.eval.every, static_cast<unsigned long long>(c.seed));
  std::printf("%-13s %12s %8s %10s %11s %8s %10s %10s\n", "episodes", "learn acts", "learn s",
              "learn a/s", "eval acts", "eval s", "eval a/s", "obs");
  Block total;
  for (const Block& b : blocks) {
    char range[32];
    std::snprintf(range, sizeof range, "%d-%d", b.from, b.to);
    std::printf("%-13s %12ld %8.2f %10.0f %11ld %8.2f %10.0f %10zu\n", range, b.learnActions,
                b.learnCpu, rate(b.learnActions, b.learnCpu), b.evalActions, b.evalCpu,
                rate(b.evalActions, b.evalCpu), b.observations);
    total.learnActions += b.learnActions;
    total.evalActions += b.evalActions;
    total.learnCpu += b.learnCpu;
    total.evalCpu += b.evalCpu;
  }
  std::printf("%-13s %12ld %8.2f %10.0f %11ld %8.2f %10.0f %10zu\n", "all", total.learnActions,
              total.learnCpu, rate(total.learnActions, total.learnCpu), total.evalActions,
              total.evalCpu, rate(total.evalActions, total.evalCpu),
              session->agent().distinctObservations());
  std::printf(
      "whole run: %.0f learning actions/s over learning + evaluation (%.1f s CPU), "
      "%.0f actions/s counting both; eval curve checksum %016llx\n",
      rate(total.learnActions, total.learnCpu + total.evalCpu), total.learnCpu + total.evalCpu,
      rate(total.learnActions + total.evalActions, total.learnCpu + total.evalCpu),
      static_cast<unsigned long long>(curve));
  if (!out.empty()) {
    result.seconds = total.learnCpu + total.evalCpu;
    result.statesSeen = session->agent().distinctObservations();
    if (!lab::prepareRunFolder(out, true, error) ||
        !lab::writeRunFolder(out, *session, result, error))
      usage(error.c_str());
  }
  return 0;
}
