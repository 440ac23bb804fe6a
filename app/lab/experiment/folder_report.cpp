// Reports of an experiment folder: each experiment's spec from experiment.json (the files as they
// were run), its cells from cells.json, and the suite index when the folder holds several.
#include "app/lab/experiment/folder_report.h"

#include <filesystem>
#include <optional>
#include <nlohmann/json.hpp>

#include "app/lab/data_dir.h"
#include "app/lab/experiment/cell_index.h"
#include "app/lab/experiment/suite_report.h"
#include "engine/io/atomic_file.h"

namespace fs = std::filesystem;

namespace lab::experiment {
namespace {

// The discussion is the one part of an experiment file that computes nothing: when the file the
// folder was run from now differs from the folder's copy only there, the report takes the file's
// paragraphs, so a conclusion can be written after the cells are finished (docs/experiments.md).
void takeNewerDiscussion(const std::string& ranText, Spec& spec) {
  const std::string file = resolveDataPath(spec.source);
  std::string error;
  const std::optional<std::string> now = engine::readFile(file, error);
  if (!now || *now == ranText || !differOnlyInDiscussion(*now, ranText)) return;
  Spec newer;
  if (!parseSpec(*now, spec.source, newer, error)) return;
  spec.discussion = std::move(newer.discussion);
}

// The specs of experiment.json, in its order.
bool loadSpecs(const std::string& dir, std::vector<Spec>& specs, std::string& error) {
  const std::string stamp = (fs::path(dir) / "experiment.json").string();
  auto text = engine::readFile(stamp, error);
  if (!text) return false;
  nlohmann::json j = nlohmann::json::parse(*text, nullptr, false);
  if (j.is_discarded() || !j.is_object() || !j.contains("experiments") ||
      !j["experiments"].is_array()) {
    error = stamp + ": not an experiment folder's experiment.json";
    return false;
  }
  for (size_t i = 0; i < j["experiments"].size(); ++i) {
    const nlohmann::json& e = j["experiments"][i];
    if (!e.is_object() || !e.contains("text") || !e["text"].is_string() || !e.contains("file") ||
        !e["file"].is_string()) {
      error = stamp + ": experiments[" + std::to_string(i) + "]: needs \"file\" and \"text\"";
      return false;
    }
    Spec spec;
    if (!parseSpec(e["text"].get<std::string>(), e["file"].get<std::string>(), spec, error)) {
      error = stamp + ": " + error;
      return false;
    }
    takeNewerDiscussion(e["text"].get<std::string>(), spec);
    specs.push_back(std::move(spec));
  }
  return true;
}

}  // namespace

std::string reproduceCommand(const CellIndex& index) {
  std::string cmd = "rlpr-lab experiment run ";
  cmd += index.experiments.size() == 1 ? index.experiments.front().name : "all";
  cmd += " --seeds " + std::to_string(index.seeds);
  if (index.quick) cmd += " --quick";
  return cmd;
}

bool writeFolderReport(const std::string& dir, const ReportOptions& options,
                       std::vector<ExperimentReport>& reports, std::string& error) {
  CellIndex index;
  std::vector<Spec> specs;
  if (!loadCellIndex(dir, index, error) || !loadSpecs(dir, specs, error)) return false;
  const RunInfo info{index.programVersion, index.seeds, index.quick, reproduceCommand(index)};
  const bool suite = specs.size() > 1;
  std::vector<std::string> paths;
  std::vector<ExperimentResults> all;
  for (const Spec& spec : specs) {
    std::vector<Cell> cells;
    for (const Cell& c : index.cells)
      if (c.experiment == spec.name) cells.push_back(c);
    ExperimentResults results;
    if (!loadResults(spec, cells, dir, results, error)) return false;
    const fs::path out = suite ? fs::path(dir) / "reports" / spec.name : fs::path(dir);
    ExperimentReport report;
    ReportOptions one = options;
    one.docs.clear();  // the results page is written once, from every report
    if (!writeExperimentReport(results, info, one, out.string(), report, error)) return false;
    reports.push_back(std::move(report));
    paths.push_back("reports/" + spec.name + "/report.md");
    all.push_back(std::move(results));
  }
  const FolderTime time = folderTime(all);
  if (suite && !engine::writeFileAtomic((fs::path(dir) / "report.md").string(),
                                        suiteIndex(reports, paths, info, time), error))
    return false;
  if (!options.docs.empty() &&
      !writeResultsPage(reports, time, options.docs,
                        "rlpr-lab experiment report " + dir + " --docs " + options.docs, error))
    return false;
  return true;
}

}  // namespace lab::experiment
