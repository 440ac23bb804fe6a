// rlpr-lab train / eval: learning runs into run folders, greedy evaluation of learned tables.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "app/cli/commands.h"
#include "app/cli/common.h"
#include "app/cli/progress.h"
#include "app/cli/requests.h"
#include "app/lab/ablations.h"
#include "app/lab/checkpoint.h"
#include "app/lab/eval_json.h"
#include "app/lab/open_run.h"
#include "app/lab/trace.h"
#include "app/lab/training.h"
#include "app/lab/transfer.h"
#include "engine/io/atomic_file.h"

namespace fs = std::filesystem;

namespace cli {
namespace {

engine::Map loadMapOrFail(const std::string& path) {
  engine::Map m;
  std::string error;
  if (!lab::loadConfigMap(path, m, error)) fail(error);
  return m;
}

std::string defaultOut(const lab::TrainConfig& c) {
  return std::string("runs/") + rl::observerName(c.repr) + "-" + std::to_string(c.seed);
}

// The checkpoint options of `request` for run folder `dir` (a flag not given counts as 0).
lab::CheckpointOptions checkpointOptions(const CheckpointRequest& request, const std::string& dir) {
  return {dir, std::max(request.every, 0), 60.0 * std::max(request.minutes, 0.0)};
}

// The training loop of one run with its progress line; checkpoints when `ck` asks for them.
lab::TrainResult trainWithProgress(lab::Session& session, lab::TrainResult from, bool bar,
                                   const lab::CheckpointOptions& ck) {
  const lab::TrainConfig& c = session.config();
  Progress progress(bar, c.episodes);
  long actions = 0;
  double lastEval = from.evals.empty() ? 0.0 : from.evals.back().successRate;
  auto t0 = std::chrono::steady_clock::now();
  std::string error;
  lab::EpisodeHook hook;
  if (ck.enabled()) hook = lab::checkpointHook(ck, session, error);
  lab::TrainResult result = lab::continueTraining(
      session, std::move(from),
      [&](int ep, const lab::EpisodeRecord& r, const lab::EvalRecord* e) {
        actions += r.steps;
        if (e) lastEval = e->successRate;
        double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        char buf[160];
        std::snprintf(buf, sizeof buf, "greedy success %.0f %%  %.0f actions/s  %zu obs",
                      100.0 * lastEval, s > 0 ? static_cast<double>(actions) / s : 0.0,
                      r.statesSeen);
        progress.update(ep, buf);
      },
      hook);
  progress.finish();
  if (!error.empty()) fail(error);
  return result;
}

// train --resume DIR: continues a killed run from its checkpoint (or from the start if it was
// killed before the first one) and completes the run folder.
void runResume(const ConfigRequest& flags, const CheckpointRequest& ck, bool quiet) {
  const std::string& dir = ck.resume;
  if (!flags.configFile.empty() || !flags.map.empty() || !flags.repr.empty() ||
      !flags.method.empty() || !flags.sets.empty() || flags.seed >= 0 || flags.episodes >= 0)
    fail("--resume DIR continues the run as its config.json says: give no configuration flags");
  if (lab::runFolderComplete(dir)) fail(dir + ": the run is complete (summary.json exists)");
  std::string error;
  lab::TrainResult from;
  auto session = lab::openInterruptedRun(dir, from, error);
  if (!session) fail(error);
  const lab::TrainConfig& c = session->config();
  // Checkpoints continue as the run started them unless flags say otherwise.
  lab::CheckpointOptions options = checkpointOptions(ck, dir);
  if (!ck.given() && !lab::readCheckpointOptions(dir, options, error)) fail(error);
  if (!quiet)
    std::printf("resuming %s at episode %zu of %d\n", dir.c_str(), from.episodes.size(),
                c.episodes);
  const bool bar = !quiet && Progress::isTerminal();
  lab::TrainResult result = trainWithProgress(*session, std::move(from), bar, options);
  lab::removeInterruptedWrites(dir);
  if (!lab::writeRunFolder(dir, *session, result, error)) fail(error);
  lab::removeCheckpoint(dir);
  if (!quiet) std::printf("%s\n", lab::summaryLine(result, session->config()).c_str());
}

}  // namespace

void runTrain(const TrainRequest& request) {
  const ConfigRequest& flags = request.config;
  const CheckpointRequest& ck = request.checkpoint;
  std::string out = request.out;
  const int runs = request.runs, threads = request.threads;
  const bool quiet = request.quiet, force = request.force;
  const std::string &init = request.init, &from = request.from;
  if (!ck.resume.empty()) {
    if (!out.empty() || runs > 1 || !init.empty() || !from.empty() || force)
      fail("--resume DIR goes without --out, --runs, --init, --from and --force");
    runResume(flags, ck, quiet);
    return;
  }
  // Reuse of an earlier run (book ch. 5): --init and/or --method sitsa with --from DIR.
  lab::ReuseOptions reuse;
  reuse.from = from;
  if (!init.empty() && !lab::parseReuseInit(init, reuse.init))
    fail("--init: unknown '" + init + "' (apsst, structure or table)");
  reuse.sitsa = flags.method == "sitsa";
  const bool reusing = reuse.init != lab::ReuseInit::kNone || reuse.sitsa;
  if (reusing == from.empty())
    fail("--from DIR goes with --init apsst|structure|table or --method sitsa");
  if (reusing && runs > 1) fail("--from works with a single run (no --runs)");
  if (ck.given() && (runs > 1 || reusing))
    fail("--checkpoint-every and --checkpoint-minutes work with a single run that reuses none "
         "(no --runs, no --from)");
  ConfigRequest own = flags;
  if (reuse.sitsa) own.method.clear();  // SITSA learns with the configured method on Theta(O)
  lab::TrainConfig c = own.build();
  reuse.sitsaConfig = c.sitsa;
  if (out.empty()) out = defaultOut(c);
  engine::Map map = loadMapOrFail(c.map);
  std::string error;
  if (!lab::prepareRunFolder(out, force, error)) fail(error);
  bool bar = !quiet && Progress::isTerminal();
  if (runs > 1) {
    Progress progress(bar, static_cast<long>(runs) * c.episodes);
    std::vector<long> done(static_cast<size_t>(runs), 0);
    std::vector<lab::TrainResult> results;
    long total = 0;
    if (!lab::trainRuns(c, map, runs, threads, out, results, error, [&](int run, int ep) {
          total += ep - done[static_cast<size_t>(run)];
          done[static_cast<size_t>(run)] = ep;
          progress.update(total, std::to_string(runs) + " runs");
        }))
      fail(error);
    progress.finish();
    // The experiment's own config (seed = first seed) beside the runs.
    if (!engine::writeFileAtomic((fs::path(out) / "experiment.json").string(),
                                 lab::configToJson(c), error))
      fail(error);
    if (!quiet) {
      for (int i = 0; i < runs; ++i) {
        lab::TrainConfig ci = c;
        ci.seed = c.seed + static_cast<uint64_t>(i);
        std::printf("run %d: %s\n", i, lab::summaryLine(results[static_cast<size_t>(i)], ci).c_str());
      }
      std::printf("wrote %s/run-0..%d and %s/eval_summary.csv (mean and spread over %d runs)\n",
                  out.c_str(), runs - 1, out.c_str(), runs);
    }
    return;
  }
  lab::ReuseReport reused;
  auto session = reusing ? lab::startReuseRun(map, c, reuse, reused, error)
                         : lab::startRun(map, c, error);
  if (!session || (reusing && !lab::writeStartTable(out, session->agent(), error))) fail(error);
  // A checkpointed run writes config.json, map.json and its checkpoint options first, so that
  // --resume finds them.
  const lab::CheckpointOptions ckOptions = checkpointOptions(ck, out);
  if (force || ckOptions.enabled()) lab::removeCheckpoint(out);  // never resume a replaced run
  if (ckOptions.enabled() && (!lab::writeRunStart(out, *session, error) ||
                              !lab::writeCheckpointOptions(ckOptions, error)))
    fail(error);
  lab::TrainResult result = trainWithProgress(*session, {}, bar, ckOptions);
  if (!lab::writeRunFolder(out, *session, result, error)) fail(error);
  if (ckOptions.enabled()) lab::removeCheckpoint(out);
  if (reusing && !engine::writeFileAtomic((fs::path(out) / "reuse.json").string(),
                                          lab::reuseJson(reuse, reused), error))
    fail(error);
  if (!quiet) {
    std::printf("%s\n", lab::summaryLine(result, session->config()).c_str());
    if (reuse.sitsa)
      std::printf("SITSA from %s: %zu non-decision structures; %zu distinct observations of "
                  "Theta(O)\n",
                  from.c_str(), reused.nonDecision, result.statesSeen);
    std::printf("wrote %s/{config.json,episodes.csv,eval.csv,agent.bin,agent.csv,summary.json}\n",
                out.c_str());
  }
}

namespace {

// Shares of a trace's decision counts as JSON (each field over the decisions).
nlohmann::ordered_json traceJson(const lab::TraceCounts& c) {
  auto share = [&](long k) { return lab::share(k, c.decisions); };
  nlohmann::ordered_json j;
  j["decisions"] = c.decisions;
  j["turn_share"] = share(c.turns);
  j["unseen_share"] = share(c.unseen);
  j["rare_share"] = share(c.rare);
  j["tie_share"] = share(c.ties);
  j["open_share"] = share(c.open);
  j["open_turn_share"] = lab::share(c.openTurns, c.open);
  j["task_override_share"] = share(c.taskOverrides);
  j["revisit_share"] = share(c.revisits);
  return j;
}

void printTrace(const char* what, const lab::TraceCounts& c) {
  auto pct = [&](long k) { return 100.0 * lab::share(k, c.decisions); };
  std::printf("  %s: %ld decisions; turns %.1f %%, unseen %.1f %%, visited < %llu times %.1f %%, "
              "ties %.1f %%, open (no wall within d_near) %.1f %% (turning there %.1f %%), task "
              "part overrides structure %.1f %%, revisits %.1f %%\n",
              what, c.decisions, pct(c.turns), pct(c.unseen),
              static_cast<unsigned long long>(lab::kRareVisits), pct(c.rare), pct(c.ties),
              pct(c.open), 100.0 * lab::share(c.openTurns, c.open), pct(c.taskOverrides),
              pct(c.revisits));
}

}  // namespace

void runEval(const EvalRequest& request) {
  const std::string &runDir = request.run, &mapPath = request.map, &tracePath = request.trace;
  const int starts = request.starts;
  const long long seed = request.seed;
  const bool json = request.json, quiet = request.quiet;
  lab::RunOverrides overrides;
  overrides.map = mapPath;
  if (starts > 0) overrides.evalStarts = starts;
  if (seed >= 0) overrides.evalSeed = static_cast<uint64_t>(seed);
  std::string error;
  auto session = lab::openRun(runDir, overrides, error);
  if (!session) fail(error);
  const lab::TrainConfig& c = session->config();
  std::ostringstream csv;
  lab::Tracer tracer(*session, &csv);
  lab::EvalRecord e = session->evaluate(session->testStarts(), {},
                                        tracePath.empty() ? lab::EvalStepFn{} : tracer.callback());
  if (!tracePath.empty() && !engine::writeFileAtomic(tracePath, csv.str(), error)) fail(error);
  const lab::TraceSummary& t = tracer.summary();
  if (json) {
    nlohmann::ordered_json j;
    j["run"] = runDir;
    j["map"] = c.map;
    j["starts"] = c.eval.starts;
    j.update(lab::evalJson(e));
    if (!tracePath.empty()) {
      j["trace"]["file"] = tracePath;
      j["trace"]["all"] = traceJson(t.all);
      j["trace"]["successful"] = traceJson(t.successful);
      for (double q : {0.25, 0.5, 0.75, 0.9})
        j["trace"]["path_ratio_quantiles"][std::to_string(q).substr(0, 4)] =
            lab::quantile(t.pathRatios, q);
    }
    std::printf("%s\n", j.dump(2).c_str());
  } else if (!quiet) {
    std::string quality = "no successful episode";
    char buf[128];
    if (e.meanSteps) {
      std::snprintf(buf, sizeof buf, "mean steps %.1f", *e.meanSteps);
      quality = buf;
    }
    if (e.meanPathRatio) {
      std::snprintf(buf, sizeof buf, ", path %.2f x shortest", *e.meanPathRatio);
      quality += buf;
    }
    std::printf("%s on %s, %d test starts: success %.1f %% (%d), collisions %.1f %%, %s\n",
                runDir.c_str(), c.map.c_str(), c.eval.starts, 100.0 * e.successRate, e.successes,
                100.0 * e.collisionRate, quality.c_str());
    if (!tracePath.empty()) {
      std::printf("trace (%s):\n", tracePath.c_str());
      printTrace("all episodes", t.all);
      printTrace("successful episodes", t.successful);
      std::printf("  path ratio of the successful episodes: quartiles %.2f, %.2f, %.2f; 90 %% "
                  "below %.2f\n",
                  lab::quantile(t.pathRatios, 0.25), lab::quantile(t.pathRatios, 0.5),
                  lab::quantile(t.pathRatios, 0.75), lab::quantile(t.pathRatios, 0.9));
    }
  }
}


void addTrainCommands(CLI::App& app) {
  auto r = std::make_shared<TrainRequest>();
  CLI::App* train = app.add_subcommand("train", "train an agent and write a run folder");
  r->config.add(train);
  train->add_option("--out", r->out, "run folder (default runs/<repr>-<seed>)");
  train->add_option("--runs", r->runs, "train K seeds (seed, seed+1, ...) and report mean and spread")
      ->check(CLI::Range(1, 1000));
  train->add_option("--threads", r->threads, "parallel runs (default: cores)")->check(CLI::Range(1, 256));
  train->add_flag("--quiet", r->quiet, "print nothing but errors");
  train->add_flag("--force", r->force, "replace an existing run folder");
  train->add_option("--init", r->init,
                    "the table to begin with, from --from's run: apsst (seeded by its structure "
                    "policy), structure (its TSTC table, task part cleared) or table (as it is)")
      ->check(CLI::IsMember({"apsst", "structure", "table"}));
  train->add_option("--from", r->from, "earlier run for --init or --method sitsa");
  CheckpointRequest& ck = r->checkpoint;
  train->add_option("--resume", ck.resume,
                    "continue a killed run in this folder from its checkpoint");
  train->add_option("--checkpoint-every", ck.every,
                    "write a checkpoint every N episodes (single runs; 0: by time only)")
      ->check(CLI::Range(0, 1000000000));
  train->add_option("--checkpoint-minutes", ck.minutes,
                    "write a checkpoint every M minutes (single runs; 0: by episodes only)")
      ->check(CLI::Range(0.0, 1e6));
  train->callback([r] { runTrain(*r); });

  auto e = std::make_shared<EvalRequest>();
  CLI::App* eval = app.add_subcommand("eval", "evaluate a learned table greedily (also on another map)");
  eval->add_option("--run", e->run, "run folder")->required();
  eval->add_option("--map", e->map, "evaluate on this map instead (transfer without learning)");
  eval->add_option("--starts", e->starts, "number of test starts (default: the run's)")
      ->check(CLI::Range(1, 1000000));
  eval->add_option("--seed", e->seed, "seed of the test starts (default: the run's)");
  eval->add_flag("--json", e->json, "print JSON");
  eval->add_flag("--quiet", e->quiet, "print nothing but errors");
  eval->add_option("--trace", e->trace,
                   "write one CSV row per greedy decision (pose, action, Q, task and structure "
                   "part, visits) and print where the decisions go");
  eval->callback([e] { runEval(*e); });
}

}  // namespace cli
