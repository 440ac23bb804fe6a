#include "app/lab/transfer.h"

#include <algorithm>
#include <filesystem>
#include <optional>
#include <utility>
#include <nlohmann/json.hpp>

#include "app/lab/eval_json.h"
#include "engine/io/atomic_file.h"
#include "engine/sim/episode.h"
#include "engine/sim/sensors.h"
#include "engine/sim/world.h"
#include "rl/table_io.h"

namespace fs = std::filesystem;

namespace lab {

RunAnalysis analyzeAgent(const rl::Agent& agent, const rl::SitsaConfig& sitsa) {
  rl::ApsstResult r = rl::sitsaStatistics(agent, sitsa);
  RunAnalysis a;
  a.conf = r.conf;
  a.skipped = r.skipped;
  a.rare = r.rare;
  a.distinctObservations = agent.distinctObservations();
  a.structures = r.structures;
  // Most visited first; equal visits keep the index order so the listing is reproducible.
  std::stable_sort(a.structures.begin(), a.structures.end(),
                   [](const rl::StructureStats& x, const rl::StructureStats& y) {
                     return x.visits > y.visits;
                   });
  for (const rl::StructureStats& s : a.structures) {
    a.visits += s.visits;
    if (rl::certainty(s, sitsa) >= sitsa.certThreshold)
      ++a.nonDecision;
    else
      ++a.decision;
  }
  return a;
}

std::string analysisJson(const RunAnalysis& a, const rl::Schema& schema,
                         const rl::SitsaConfig& sitsa) {
  nlohmann::ordered_json j;
  j["conf"] = a.conf;
  j["structures"] = a.structures.size();
  j["decision_structures"] = a.decision;
  j["non_decision_structures"] = a.nonDecision;
  j["cert_threshold"] = sitsa.certThreshold;
  j["min_samples"] = sitsa.minSamples;
  j["min_visits"] = sitsa.minVisits;
  j["distinct_observations"] = a.distinctObservations;
  j["skipped_observations"] = a.skipped;
  j["rare_observations"] = a.rare;
  j["visits"] = a.visits;
  nlohmann::ordered_json names = nlohmann::ordered_json::array();
  for (int d : schema.structureDims) names.push_back(schema.names[static_cast<size_t>(d)]);
  j["structure_dims"] = names;
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const rl::StructureStats& s : a.structures) {
    nlohmann::ordered_json e;
    std::vector<int> values(s.structure.v.begin(), s.structure.v.begin() + s.structure.n);
    e["structure"] = values;
    e["action"] = s.action;
    e["conf"] = s.conf;
    e["cert"] = rl::certainty(s, sitsa);
    e["samples"] = s.samples;
    e["visits"] = s.visits;
    e["decision"] = rl::certainty(s, sitsa) < sitsa.certThreshold;
    list.push_back(e);
  }
  j["per_structure"] = list;
  return j.dump(2) + "\n";
}

namespace {

std::string paletteText(const engine::Rgb& c) {
  return "(" + std::to_string(c[0]) + ", " + std::to_string(c[1]) + ", " + std::to_string(c[2]) +
         ")";
}

}  // namespace

std::string transferIncompatibility(const TrainConfig& source, const engine::Map& sourceMap,
                                    const TrainConfig& target, const engine::Map& targetMap) {
  if (source.repr != target.repr)
    return std::string("different representations: the source run uses repr ") +
           rl::observerName(source.repr) + ", the target uses " + rl::observerName(target.repr);
  const std::string from = source.map + " (" + sourceMap.name + ")";
  const std::string to = target.map + " (" + targetMap.name + ")";
  if (sourceMap.palette.size() != targetMap.palette.size())
    return "different palette sizes: " + from + " has " +
           std::to_string(sourceMap.palette.size()) + " colours, " + to + " has " +
           std::to_string(targetMap.palette.size());
  for (size_t i = 0; i < sourceMap.palette.size(); ++i)
    if (sourceMap.palette[i] != targetMap.palette[i])
      return "different palettes: colour " + std::to_string(i + 1) + " is " +
             paletteText(sourceMap.palette[i]) + " in " + from + " but " +
             paletteText(targetMap.palette[i]) + " in " + to;
  // The same repr can still observe differently (colour views, RLPR variant): compare schemas.
  TrainConfig s = source, t = target;
  std::string error;
  if (!resolveConfig(s, error) || !resolveConfig(t, error)) return error;
  auto os = rl::makeObserver(s.repr, s.observer, error);
  if (!os) return "source run: " + error;
  auto ot = rl::makeObserver(t.repr, t.observer, error);
  if (!ot) return "target: " + error;
  std::string diff = rl::schemaDifference(ot->schema(), os->schema());
  if (!diff.empty()) return "different observation schemas: " + diff;
  return {};
}

namespace {

// config.json records the method as asked for ("auto" too): the one it resolved to.
std::string resolvedMethod(const TrainConfig& config) {
  TrainConfig resolved = config;
  std::string ignored;
  resolveConfig(resolved, ignored);
  return rl::methodName(resolved.agent.method);
}

// The success level whose first crossing transfer.json reports.
constexpr double kReportLevel = 0.8;

// transfer.json: what was transferred where, the zero-shot numbers and both runs' learning.
std::string transferJson(const LoadedRun& source, const TrainConfig& target,
                         const TransferOptions& options, size_t testStarts,
                         const TransferOutcome& out) {
  nlohmann::ordered_json j;
  j["method"] = options.method;
  j["from_map"] = source.config.map;
  j["map"] = target.map;
  j["seed"] = target.seed;
  j["episodes"] = target.episodes;
  j["test_starts"] = testStarts;
  j["zero_shot"]["transferred"] = evalJson(out.zeroShot);
  j["zero_shot"]["untrained"] = evalJson(out.untrained);
  j["episodes_to_80"]["transfer"] = out.transferTo80;
  j["episodes_to_80"]["scratch"] = out.scratchTo80;
  j["episodes_to_80_sustained"]["window"] = kSustainWindow;
  j["episodes_to_80_sustained"]["transfer"] = out.transferTo80Sustained;
  j["episodes_to_80_sustained"]["scratch"] = out.scratchTo80Sustained;
  j["mean_success"]["transfer"] = meanSuccess(out.transfer.evals);
  j["mean_success"]["scratch"] = meanSuccess(out.scratch.evals);
  return j.dump(2) + "\n";
}

}  // namespace

bool runTransfer(LoadedRun& source, const engine::Map& sourceMap, const TrainConfig& target,
                 const engine::Map& targetMap, const TransferOptions& options,
                 const std::string& outDir, TransferOutcome& out, std::string& error) {
  std::string diff = transferIncompatibility(source.config, sourceMap, target, targetMap);
  if (!diff.empty()) {
    error = "cannot transfer: " + diff;
    return false;
  }
  if (options.method != "apsst" && options.method != "tstc") {
    error = "transfer method " + options.method + " is unknown (apsst or tstc)";
    return false;
  }
  if (options.method == "apsst" && rl::metricMethod(source.agent->method())) {
    error = "cannot transfer with apsst: the source run learned on (x, y, θ) with " +
            resolvedMethod(source.config) + " (no structure space)";
    return false;
  }
  // TSTC starts from the source's table with theta_F reset; APSST seeds a fresh agent below.
  std::unique_ptr<rl::Agent> table;
  if (options.method == "tstc" && !(table = structureKnowledge(source, error))) return false;
  auto transfer = startRun(targetMap, target, error, std::move(table));
  if (!transfer) return false;
  auto scratch = startRun(targetMap, target, error);
  if (!scratch) return false;
  const std::vector<engine::Pose>& starts = transfer->testStarts();

  // Zero shot: the untrained agent first (a fresh session agent), then the transferred policy.
  out.untrained = scratch->evaluate(starts);
  if (options.method == "apsst") {
    rl::ApsstResult apsst = rl::computeApsst(*source.agent);
    out.zeroShot = transfer->evaluate(starts, structurePolicy(apsst, options.apsst));
    if (!rl::initFromStructure(transfer->agent(), apsst, options.apsst)) {
      error = std::string("cannot seed the new agent from the structure statistics (method ") +
              rl::methodName(transfer->config().agent.method) + ")";
      return false;
    }
  } else {
    out.zeroShot = transfer->evaluate(starts);
  }

  // Continued learning against learning from scratch, same seed and budget. The transfer's
  // folder keeps the table it began from, so that its learning can be replayed.
  const std::string tDir = (fs::path(outDir) / "transfer").string();
  const std::string sDir = (fs::path(outDir) / "scratch").string();
  if (!prepareRunFolder(tDir, true, error) || !prepareRunFolder(sDir, true, error) ||
      !writeStartTable(tDir, transfer->agent(), error))
    return false;
  out.transfer = train(*transfer);
  out.scratch = train(*scratch);
  out.transferTo80 = episodesTo(out.transfer.evals, kReportLevel);
  out.scratchTo80 = episodesTo(out.scratch.evals, kReportLevel);
  out.transferTo80Sustained = episodesTo(out.transfer.evals, kReportLevel, kSustainWindow);
  out.scratchTo80Sustained = episodesTo(out.scratch.evals, kReportLevel, kSustainWindow);

  if (!writeRunFolder(tDir, *transfer, out.transfer, error) ||
      !writeRunFolder(sDir, *scratch, out.scratch, error))
    return false;
  return engine::writeFileAtomic((fs::path(outDir) / "transfer.json").string(),
                                 transferJson(source, target, options, starts.size(), out), error);
}

PolicyFn structurePolicy(rl::ApsstResult apsst, const rl::ApsstConfig& config) {
  auto policy = std::make_shared<const rl::StructurePolicy>(std::move(apsst), config);
  return [policy](const rl::Observation& o, std::mt19937_64& rng) { return policy->act(o, rng); };
}

std::unique_ptr<rl::Agent> structureKnowledge(LoadedRun& source, std::string& error) {
  if (source.agent->method() != rl::Method::kTstc) {
    error = "cannot transfer with tstc: the source run learned with method " +
            resolvedMethod(source.config) + ", which has no structure part";
    return nullptr;
  }
  source.agent->resetTaskPart();
  return std::move(source.agent);
}

bool loadReuseSource(const std::string& dir, const TrainConfig& target,
                     const engine::Map& targetMap, LoadedRun& source, std::string& error) {
  if (!loadRunFolder(dir, source, error)) return false;
  std::string diff = transferIncompatibility(source.config, source.map, target, targetMap);
  if (!diff.empty()) {
    error = "cannot reuse " + dir + ": " + diff;
    return false;
  }
  if (rl::metricMethod(source.agent->method())) {
    error = "cannot reuse " + dir + ": it learned on (x, y, θ) with " +
            resolvedMethod(source.config) + " (no structure space)";
    return false;
  }
  return true;
}

namespace {

constexpr std::pair<ReuseInit, const char*> kReuseInitNames[] = {
    {ReuseInit::kNone, "none"},
    {ReuseInit::kApsst, "apsst"},
    {ReuseInit::kStructure, "structure"},
    {ReuseInit::kTable, "table"},
};

}  // namespace

const char* reuseInitName(ReuseInit init) {
  for (const auto& [value, name] : kReuseInitNames)
    if (value == init) return name;
  return "?";
}

bool parseReuseInit(const std::string& name, ReuseInit& init) {
  for (const auto& [value, n] : kReuseInitNames)
    if (name == n) {
      init = value;
      return true;
    }
  return false;
}

std::unique_ptr<Session> startReuseRun(const engine::Map& map, const TrainConfig& config,
                                       const ReuseOptions& options, ReuseReport& report,
                                       std::string& error) {
  LoadedRun source;
  if (!loadReuseSource(options.from, config, map, source, error)) return nullptr;
  const rl::ApsstResult apsst = rl::computeApsst(*source.agent);
  report.sourceStructures = apsst.structures.size();
  report.sourceConf = apsst.conf;
  // Decision certainty counts only well-visited observations (n_visit); seeding uses all.
  std::optional<rl::ApsstResult> wellVisited;
  if (options.sitsa && options.sitsaConfig.minVisits > 1)
    wellVisited = rl::sitsaStatistics(*source.agent, options.sitsaConfig);
  std::unique_ptr<rl::Agent> table;
  if (options.init == ReuseInit::kStructure) {
    table = structureKnowledge(source, error);
    if (!table) return nullptr;
  } else if (options.init == ReuseInit::kTable) {
    table = std::move(source.agent);
  }
  auto session = startRun(map, config, error, std::move(table));
  if (!session) return nullptr;
  if (options.init == ReuseInit::kApsst &&
      !rl::initFromStructure(session->agent(), apsst, options.apsst)) {
    error = std::string("cannot seed method ") +
            rl::methodName(session->config().agent.method) + " from structure statistics";
    return nullptr;
  }
  if (options.sitsa) {
    auto theta = std::make_shared<const rl::SitsaTransform>(
        session->observer().schema(), wellVisited ? *wellVisited : apsst, options.sitsaConfig);
    report.nonDecision = theta->nonDecision().size();
    session->setObservationTransform(std::move(theta));
  }
  return session;
}

std::string reuseJson(const ReuseOptions& options, const ReuseReport& report) {
  nlohmann::ordered_json j;
  j["from"] = options.from;
  j["init"] = reuseInitName(options.init);
  j["sitsa"] = options.sitsa;
  j["seed_scale"] = options.apsst.seedScale;
  j["cert_threshold"] = options.sitsaConfig.certThreshold;
  j["min_samples"] = options.sitsaConfig.minSamples;
  j["min_visits"] = options.sitsaConfig.minVisits;
  j["source_structures"] = report.sourceStructures;
  j["source_conf"] = report.sourceConf;
  j["non_decision_structures"] = report.nonDecision;
  return j.dump(2) + "\n";
}

}  // namespace lab
