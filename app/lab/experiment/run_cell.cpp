#include "app/lab/experiment/run_cell.h"

#include <time.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "app/lab/agreement.h"
#include "app/lab/eval_json.h"
#include "app/lab/experiment/cell_index.h"
#include "app/lab/training.h"
#include "app/lab/transfer.h"
#include "engine/io/atomic_file.h"
#include "rl/apsst.h"

namespace fs = std::filesystem;

namespace lab::experiment {
namespace {

using nlohmann::ordered_json;

// CPU time of the calling thread (s): a cell runs on one thread, and CPU time is what the cost
// model and the speed measures need on a shared machine.
double threadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// A measure that may not have happened within the budget.
ordered_json censoredOr(int value, int budget) {
  if (value >= 0) return value;
  return {{"censored_above", budget}};
}

void addEvalMeasures(ordered_json& j, const EvalRecord& e) {
  j["final_success"] = e.successRate;
  j["final_collisions"] = e.collisionRate;
  // Path ratio and steps come from successful episodes only: undefined without one.
  j["final_path_ratio"] = optionalJson(e.meanPathRatio);
  j["final_steps"] = optionalJson(e.meanSteps);
  j["final_successes"] = e.successes;
}

// The folder of the cell this one reads, relative to its own folder (so files that name it are
// the same wherever the experiment folder lives).
std::string sourceName(const Cell& cell) { return "../" + cell.fromKey; }

bool loadMap(const Cell& cell, engine::Map& map, std::string& error) {
  if (loadConfigMap(cell.config.map, map, error)) return true;
  error = "cell " + cell.key + " (" + conditionName(cell) + "): " + error;
  return false;
}

bool writeMeasures(const std::string& dir, const std::string& json, std::string& error) {
  return engine::writeFileAtomic((fs::path(dir) / "measures.json").string(), json, error);
}

// The reuse of `cell` (not kNone) from the source run in `sourceDir`.
ReuseOptions reuseOptions(const Cell& cell, const std::string& sourceDir) {
  ReuseOptions options;
  options.from = sourceDir;
  options.sitsa = cell.reuse == Reuse::kSitsa;
  options.sitsaConfig = cell.config.sitsa;
  if (cell.reuse == Reuse::kApsst) options.init = ReuseInit::kApsst;
  if (cell.reuse == Reuse::kTstc) options.init = ReuseInit::kStructure;
  if (cell.reuse == Reuse::kTable) options.init = ReuseInit::kTable;
  return options;
}

bool runTrainCell(const Cell& cell, const std::string& sourceDir, const std::string& partDir,
                  const CellProgress& progress, std::string& error) {
  engine::Map map;
  if (!loadMap(cell, map, error)) return false;
  const double cpu0 = threadCpuSeconds();
  // A cell that reuses its source run begins from the source's table as `train --from` does,
  // and keeps that table (start.bin) and what reuse did (reuse.json) in its folder.
  std::string reuseText;
  std::unique_ptr<Session> session;
  if (cell.reuse == Reuse::kNone) {
    session = startRun(map, cell.config, error);
  } else {
    ReuseOptions options = reuseOptions(cell, sourceDir);
    ReuseReport report;
    session = startReuseRun(map, cell.config, options, report, error);
    if (session && !writeStartTable(partDir, session->agent(), error)) return false;
    options.from = sourceName(cell);
    reuseText = reuseJson(options, report);
  }
  if (!session) return false;
  const long total = cell.config.episodes;
  if (progress) progress(0, total);
  TrainResult result = train(*session, [&](int ep, const EpisodeRecord&, const EvalRecord*) {
    if (progress && ep % kProgressEvery == 0) progress(ep, total);
  });
  const double cpu = threadCpuSeconds() - cpu0;
  if (!writeRunFolder(partDir, *session, result, error)) return false;
  if (!reuseText.empty() &&
      !engine::writeFileAtomic((fs::path(partDir) / "reuse.json").string(), reuseText, error))
    return false;
  if (progress) progress(total, total);
  return writeMeasures(
      partDir,
      trainMeasuresJson(result.evals, cell.config.episodes, result.statesSeen, result.actions, cpu),
      error);
}

// The agent an eval cell evaluates greedily (the source cell's table, its structure knowledge for
// tstc, or a fresh agent), or the structure policy of the source's statistics for apsst.
bool evaluatedPolicy(const Cell& cell, const std::string& sourceDir, const Perception& perception,
                     std::unique_ptr<rl::Agent>& agent, PolicyFn& policy, std::string& error) {
  agent = freshAgent(perception, error);
  if (!agent) return false;
  if (cell.policy == EvalPolicy::kUntrained && cell.fromKey.empty()) return true;
  LoadedRun source;
  if (!loadReuseSource(sourceDir, perception.config(), perception.map(), source, error))
    return false;
  switch (cell.policy) {
    case EvalPolicy::kGreedy:
      agent = std::move(source.agent);
      break;
    case EvalPolicy::kStructureApsst:
      policy = structurePolicy(rl::computeApsst(*source.agent));
      break;
    case EvalPolicy::kStructureTstc:
      agent = structureKnowledge(source, error);
      break;
    case EvalPolicy::kUntrained:
      break;  // the fresh agent; the source only checked compatibility
  }
  return agent != nullptr;
}

// An eval cell evaluates a finished cell's table (or none): an evaluator, no training run.
bool runEvalCell(const Cell& cell, const std::string& sourceDir, const std::string& partDir,
                 const CellProgress& progress, std::string& error) {
  engine::Map map;
  if (!loadMap(cell, map, error)) return false;
  std::shared_ptr<const Perception> perception = Perception::create(map, cell.config, error);
  if (!perception) return false;
  auto evaluator = Evaluator::create(perception, error);
  if (!evaluator) return false;
  const long starts = static_cast<long>(evaluator->testStarts().size());
  if (progress) progress(0, starts);
  std::unique_ptr<rl::Agent> agent;
  PolicyFn policy;
  if (!evaluatedPolicy(cell, sourceDir, *perception, agent, policy, error)) return false;
  const EvalRecord e =
      evaluator->evaluate(EvaluatedPolicy{agent.get(), policy}, evaluator->testStarts());
  ordered_json j;
  j["policy"] = policyName(cell.policy);
  j["from"] = cell.fromKey.empty() ? ordered_json(nullptr) : ordered_json(sourceName(cell));
  j["map"] = cell.config.map;
  j.update(evalJson(e));
  if (!engine::writeFileAtomic((fs::path(partDir) / "eval.json").string(), j.dump(2) + "\n", error))
    return false;
  if (progress) progress(starts, starts);
  return writeMeasures(partDir, evalMeasuresJson(e), error);
}

bool runCensusCell(const Cell& cell, const std::string& partDir, const CellProgress& progress,
                   std::string& error) {
  engine::Map map;
  if (!loadMap(cell, map, error)) return false;
  auto perception = Perception::create(map, cell.config, error);
  if (!perception) return false;
  if (progress) progress(0, 1);
  ObservationCensus c;
  if (!observationCensus(*perception, cell.cell, cell.headings, c, error)) return false;
  ordered_json j;
  j["poses"] = c.poses;
  j["distinct"] = c.distinct;
  j["poses_per_observation"] =
      c.distinct > 0 ? static_cast<double>(c.poses) / static_cast<double>(c.distinct) : 0.0;
  j["distinct_task"] = c.distinctTask;
  j["distinct_structure"] = c.distinctStructure;
  if (progress) progress(1, 1);
  return writeMeasures(partDir, j.dump(2) + "\n", error);
}

// Ground-truth RLPR against RLPR from laser-extracted lines (book §7.5), laser noise seeded with
// the cell's seed.
bool runAgreementCell(const Cell& cell, const std::string& partDir, const CellProgress& progress,
                      std::string& error) {
  engine::Map map;
  if (!loadMap(cell, map, error)) return false;
  if (progress) progress(0, 1);
  AgreementResult a;
  if (!rlprAgreement(map, cell.config, cell.cell, cell.headings, cell.seed, a, error)) return false;
  ordered_json j;
  j["rlpr_equal"] = a.allEqualShare;
  // Bits the RLPR variant drops (rlpr.far_only, rlpr.no_back) are undefined.
  for (int bit = 1; bit <= 13; ++bit) {
    ordered_json share = nullptr;
    for (size_t d = 0; d < a.names.size(); ++d)
      if (a.names[d] == "R" + std::to_string(bit)) share = a.bitShare[d];
    j["rlpr_bit_" + std::to_string(bit)] = share;
  }
  j["poses"] = a.poses;
  // The details beside the measures: where the two sources disagree.
  ordered_json details;
  details["poses"] = a.poses;
  details["all_equal"] = a.allEqual;
  details["dims"] = ordered_json::array();
  for (size_t d = 0; d < a.names.size(); ++d)
    details["dims"].push_back({{"name", a.names[d]},
                               {"equal_share", a.bitShare[d]},
                               {"laser_only", a.laserOnly[d]},
                               {"truth_only", a.truthOnly[d]}});
  if (!engine::writeFileAtomic((fs::path(partDir) / "agreement.json").string(),
                               details.dump(2) + "\n", error))
    return false;
  if (progress) progress(1, 1);
  return writeMeasures(partDir, j.dump(2) + "\n", error);
}

}  // namespace

std::string trainMeasuresJson(const std::vector<EvalRecord>& evals, int budget,
                              size_t distinctObservations, long actions, double cpuSeconds) {
  ordered_json j;
  addEvalMeasures(j, evals.back());
  j["episodes_to_80_sustained"] = censoredOr(episodesTo(evals, 0.8, kSustainWindow), budget);
  j["episodes_to_80"] = censoredOr(episodesTo(evals, 0.8), budget);
  j["mean_success"] = meanSuccess(evals);
  j["distinct_observations"] = distinctObservations;
  j["actions"] = actions;
  j["cpu_seconds"] = cpuSeconds;
  j["actions_per_s"] = cpuSeconds > 0.0 ? static_cast<double>(actions) / cpuSeconds : 0.0;
  return j.dump(2) + "\n";
}

std::string evalMeasuresJson(const EvalRecord& e) {
  ordered_json j;
  addEvalMeasures(j, e);
  return j.dump(2) + "\n";
}

bool writeProgress(const std::string& dir, long done, long total, double seconds,
                   std::string& error) {
  ordered_json j;
  j["done"] = done;
  j["total"] = total;
  j["seconds"] = seconds;
  return engine::writeFileAtomic((fs::path(dir) / "progress.json").string(), j.dump() + "\n",
                                 error);
}

bool runCell(const Cell& cell, const std::string& experimentDir, const std::string& partDir,
             const CellProgress& progress, std::string& error) {
  // The definition the key hashes, so a folder says what it holds.
  if (!engine::writeFileAtomic((fs::path(partDir) / "cell.json").string(),
                               nlohmann::json::parse(cellDefinitionJson(cell)).dump(2) + "\n",
                               error))
    return false;
  const std::string sourceDir = cell.fromKey.empty() ? "" : cellDir(experimentDir, cell.fromKey);
  if (!sourceDir.empty() && !fs::is_directory(sourceDir)) {
    error = "cell " + cell.key + " (" + conditionName(cell) + ") reads cell " + cell.fromKey +
            ", which is not finished (" + sourceDir + " is missing)";
    return false;
  }
  bool ok = false;
  switch (cell.kind) {
    case CellKind::kTrain:
      ok = runTrainCell(cell, sourceDir, partDir, progress, error);
      break;
    case CellKind::kEval:
      ok = runEvalCell(cell, sourceDir, partDir, progress, error);
      break;
    case CellKind::kCensus:
      ok = runCensusCell(cell, partDir, progress, error);
      break;
    case CellKind::kAgreement:
      ok = runAgreementCell(cell, partDir, progress, error);
      break;
  }
  if (!ok && error.rfind("cell ", 0) != 0)
    error = "cell " + cell.key + " (" + conditionName(cell) + "): " + error;
  return ok;
}

}  // namespace lab::experiment
