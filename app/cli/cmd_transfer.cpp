// rlpr-lab analyze / transfer: APSST statistics of a learned run and knowledge reuse on a new map
// (book ch. 5; docs/method.md).
#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>

#include "app/cli/commands.h"
#include "app/cli/common.h"
#include "app/lab/transfer.h"

namespace cli {
namespace {

std::string structureText(const rl::Observation& s) {
  std::string t;
  for (int i = 0; i < s.n; ++i) t += std::to_string(s.v[static_cast<size_t>(i)]);
  return t;
}

void runAnalyze(const std::string& runDir, bool json, int top, const rl::SitsaConfig& sitsa) {
  lab::LoadedRun run;
  std::string error;
  if (!lab::loadRunFolder(runDir, run, error)) fail(error);
  if (rl::metricMethod(run.agent->method()))
    fail(runDir + ": method " + rl::methodName(run.config.agent.method) +
         " learns on (x, y, θ), which has no structure space; APSST needs plain or tstc");
  lab::RunAnalysis a = lab::analyzeAgent(*run.agent, sitsa);
  if (json) {
    std::printf("%s", lab::analysisJson(a, run.agent->schema(), sitsa).c_str());
    return;
  }
  std::printf("%s: Conf %.3f over %zu structures (%llu visits), %zu distinct observations "
              "(%zu never updated)\n",
              runDir.c_str(), a.conf, a.structures.size(),
              static_cast<unsigned long long>(a.visits), a.distinctObservations, a.skipped);
  std::printf("SITSA (cert >= %.2f with >= %d samples, each visited >= %d times; %zu rarer "
              "observations left out): %zu non-decision, %zu decision structures\n",
              sitsa.certThreshold, sitsa.minSamples, sitsa.minVisits, a.rare, a.nonDecision,
              a.decision);
  std::printf("%-16s %6s %6s %9s %10s  %s\n", "structure", "action", "conf", "samples", "visits",
              "kind");
  const size_t n = std::min(a.structures.size(), static_cast<size_t>(top));
  for (size_t i = 0; i < n; ++i) {
    const rl::StructureStats& s = a.structures[i];
    const bool decision = rl::certainty(s, sitsa) < sitsa.certThreshold;
    std::printf("%-16s %6d %6.3f %9llu %10llu  %s\n", structureText(s.structure).c_str(),
                s.action, s.conf, static_cast<unsigned long long>(s.samples),
                static_cast<unsigned long long>(s.visits), decision ? "decision" : "non-decision");
  }
}

struct TransferFlags {
  std::string from, map, method = "apsst", out, repr;
  int episodes = -1;
  long long seed = -1;
  bool quiet = false;
};

void runTransferCommand(const TransferFlags& f) {
  lab::LoadedRun source;
  std::string error;
  if (!lab::loadRunFolder(f.from, source, error)) fail(error);
  engine::Map targetMap;
  if (!lab::loadConfigMap(f.map, targetMap, error)) fail(error);
  const engine::Map& sourceMap = source.map;  // the run folder's own copy
  lab::TrainConfig target = source.config;
  target.map = f.map;
  if (!f.repr.empty() && !lab::setConfigValue(target, "repr", f.repr, error)) fail(error);
  if (f.episodes >= 0) target.episodes = f.episodes;
  if (f.seed >= 0) target.seed = static_cast<uint64_t>(f.seed);
  lab::TransferOptions options;
  options.method = f.method;
  lab::TransferOutcome o;
  if (!lab::runTransfer(source, sourceMap, target, targetMap, options, f.out, o, error))
    fail(error);
  if (f.quiet) return;
  std::printf("zero shot on %s, %d test starts: %s success %.1f %%, collisions %.1f %%; "
              "untrained success %.1f %%, collisions %.1f %%\n",
              f.map.c_str(), target.eval.starts, f.method.c_str(), 100.0 * o.zeroShot.successRate,
              100.0 * o.zeroShot.collisionRate,
              100.0 * o.untrained.successRate, 100.0 * o.untrained.collisionRate);
  std::printf("episodes to 80 %% success: transfer %d, scratch %d; sustained over %d "
              "evaluations: transfer %d, scratch %d (-1: not reached in %d)\n",
              o.transferTo80, o.scratchTo80, lab::kSustainWindow, o.transferTo80Sustained,
              o.scratchTo80Sustained, target.episodes);
  std::printf("mean success over the curve: transfer %.1f %%, scratch %.1f %%\n",
              100.0 * lab::meanSuccess(o.transfer.evals), 100.0 * lab::meanSuccess(o.scratch.evals));
  std::printf("wrote %s/{transfer,scratch,transfer.json}\n", f.out.c_str());
}

}  // namespace

void addTransferCommands(CLI::App& app) {
  auto run = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  auto top = std::make_shared<int>(10);
  auto sitsa = std::make_shared<rl::SitsaConfig>();
  CLI::App* analyze = app.add_subcommand("analyze", "APSST statistics of a learned run");
  analyze->add_option("--run", *run, "run folder")->required();
  analyze->add_flag("--json", *json, "print JSON with every structure");
  analyze->add_option("--top", *top, "structures listed in text mode, most visited first")
      ->check(CLI::Range(0, 1000000));
  analyze->add_option("--cert", sitsa->certThreshold, "theta_cert of SITSA")
      ->check(CLI::Range(0.0, 1.0));
  analyze->add_option("--min-samples", sitsa->minSamples, "n_min of SITSA")
      ->check(CLI::Range(1, 1000000));
  analyze->add_option("--min-visits", sitsa->minVisits,
                      "n_visit of SITSA: observations visited fewer times are no samples")
      ->check(CLI::Range(1, 1000000000));
  analyze->callback([=] { runAnalyze(*run, *json, *top, *sitsa); });

  auto f = std::make_shared<TransferFlags>();
  CLI::App* transfer =
      app.add_subcommand("transfer", "reuse a learned run on another map, against scratch");
  transfer->add_option("--from", f->from, "source run folder")->required();
  transfer->add_option("--map", f->map, "the new map")->required();
  transfer->add_option("--method", f->method, "apsst or tstc")
      ->check(CLI::IsMember({"apsst", "tstc"}));
  transfer->add_option("--out", f->out, "output folder (transfer/, scratch/, transfer.json)")
      ->required();
  transfer->add_option("--repr", f->repr, "representation on the new map (default: the run's)");
  transfer->add_option("--episodes", f->episodes, "learning episodes on the new map")
      ->check(CLI::Range(0, 100000000));
  transfer->add_option("--seed", f->seed, "seed of both learning runs (default: the run's)");
  transfer->add_flag("--quiet", f->quiet, "print nothing but errors");
  transfer->callback([=] { runTransferCommand(*f); });
}

}  // namespace cli
