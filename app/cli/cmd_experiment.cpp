// rlpr-lab experiment run / status / report / list / compare / cell: the book's claims by one
// command (docs/experiments.md).
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <set>
#include <thread>

#include "app/cli/commands.h"
#include "app/cli/common.h"
#include "app/lab/experiment/archive.h"
#include "app/lab/experiment/compare.h"
#include "app/lab/experiment/folder_report.h"
#include "app/lab/experiment/runner.h"
#include "engine/io/atomic_file.h"

namespace fs = std::filesystem;

namespace cli {
namespace {

namespace ex = lab::experiment;

struct RunFlags {
  std::string experiment;
  int seeds = 0;
  int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  bool quick = false;
  std::string backend = "local";
  std::string slurmArgs;
  std::string out;
  bool quiet = false;
  bool dryRun = false;
  std::vector<std::string> calibrateFrom;
  std::vector<std::string> only;
};

// This program, for the workers (an absolute path, so Slurm tasks find it too).
std::string selfPath() {
  std::error_code ec;
  fs::path p = fs::read_symlink("/proc/self/exe", ec);
  if (ec) fail("cannot find the rlpr-lab executable (/proc/self/exe: " + ec.message() + ")");
  return p.string();
}

void runExperiment(const RunFlags& f) {
  ex::RunOptions o;
  std::string error;
  if (!ex::resolveExperimentFiles(f.experiment, o.files, error)) fail(error);
  ex::CellIndex index;
  if (!ex::buildIndex(o.files, f.seeds, f.quick, index, error)) fail(error);
  std::string name = f.experiment;
  if (name != "all") name = index.experiments.front().name;
  o.dir = f.out.empty() ? "runs/experiments/" + name + (f.quick ? "-quick" : "") : f.out;
  o.seeds = f.seeds;
  o.quick = f.quick;
  o.jobs = f.jobs;
  o.backend = f.backend;
  o.slurmArgs = f.slurmArgs;
  o.quiet = f.quiet;
  o.worker = selfPath();
  o.dryRun = f.dryRun;
  o.calibrateFrom = f.calibrateFrom;
  // The folder keeps every cell (cells.json); the backends run the selected ones. A filter
  // that selects nothing is refused before the folder is made.
  o.only = f.only;
  ex::CellIndex selected;
  if (!ex::selectCells(index, f.only, selected, error)) fail(error);
  if (f.dryRun) {
    // The count and the estimate (calibrated on the folder's finished cells, if it exists).
    if (!ex::runLocal(o, index, error)) fail(error);
    return;
  }
  int removed = 0;
  if (!ex::prepareFolder(o.dir, o.files, index, removed, error)) fail(error);
  if (!f.quiet && removed > 0)
    std::printf("removed %d stopped cell folder(s) (killed or failed runs): they are redone\n",
                removed);
  if (f.backend == "slurm") {
    std::vector<std::string> jobs;
    if (!ex::submitSlurm(o, index, jobs, error)) fail(error);
    return;
  }
  if (!ex::runLocal(o, index, error)) fail(error);
  if (!f.quiet)
    std::printf("cells in %s/cells (rlpr-lab experiment status %s)\n", o.dir.c_str(),
                o.dir.c_str());
}

void showStatus(const std::string& dir) {
  ex::FolderStatus s;
  std::string text, error;
  if (!ex::folderStatus(dir, s, text, error)) fail(error);
  std::printf("%s", text.c_str());
}

void writeReports(const std::string& dir, const std::string& docs, bool figures) {
  ex::ReportOptions options;
  options.docs = docs;
  options.figures = figures;
  std::vector<ex::ExperimentReport> reports;
  std::string error;
  if (!ex::writeFolderReport(dir, options, reports, error)) fail(error);
  for (const ex::ExperimentReport& r : reports)
    for (const ex::Verdict& v : r.verdicts) std::printf("%s\n", v.line.c_str());
  std::printf("report: %s/report.md%s%s\n", dir.c_str(), docs.empty() ? "" : ", ", docs.c_str());
}

void archiveExperiment(const std::string& dir, const std::string& out) {
  ex::ArchiveStats stats;
  std::string error;
  if (!ex::archiveFolder(dir, out, stats, error)) fail(error);
  std::printf(
      "archived %zu finished cells of %s to %s: %zu files, %.1f MB; left out %zu files (learned "
      "tables, per-episode logs, map copies)%s\n",
      stats.cells, dir.c_str(), out.c_str(), stats.files, static_cast<double>(stats.bytes) / 1e6,
      stats.dropped,
      stats.skipped ? (", and " + std::to_string(stats.skipped) + " unfinished cell folders").c_str()
                    : "");
  std::printf("report: rlpr-lab experiment report %s; resume: copy it to a run folder and run "
              "the experiment with --out there\n",
              out.c_str());
}

void listExperiments() {
  std::vector<std::string> files;
  std::string error;
  if (!ex::shippedExperimentFiles(false, files, error)) fail(error);
  std::printf("%-12s %6s %6s  %s\n", "name", "cells", "quick", "title");
  for (const std::string& file : files) {
    auto text = engine::readFile(file, error);
    if (!text) fail(error);
    ex::Spec spec;
    std::vector<ex::Cell> cells, quick;
    if (!ex::parseSpec(*text, file, spec, error) ||
        !ex::expandCells(spec, 0, false, cells, error) ||
        !ex::expandCells(spec, 0, true, quick, error))
      fail(error);
    auto distinct = [](const std::vector<ex::Cell>& c) {
      std::set<std::string> keys;
      for (const ex::Cell& x : c) keys.insert(x.key);
      return keys.size();
    };
    std::printf("%-12s %6zu %6zu  %s\n", spec.name.c_str(), distinct(cells), distinct(quick),
                spec.title.c_str());
  }
}

}  // namespace

void addExperimentCommands(CLI::App& app) {
  CLI::App* exp = app.add_subcommand(
      "experiment", "run an experiment file (a book claim) over seeds, resume it, show its status");
  exp->require_subcommand(1);

  auto f = std::make_shared<RunFlags>();
  CLI::App* run = exp->add_subcommand("run", "run or resume an experiment into a folder");
  run->add_option("experiment", f->experiment,
                  "NAME of experiments/ (claim1 ...), all, or an experiment FILE")
      ->required();
  run->add_option("--seeds", f->seeds, "seeds 1 ... N (default: the file's)")
      ->check(CLI::Range(1, 100000));
  run->add_option("--jobs", f->jobs, "local backend: parallel cells (default: one per core)")
      ->check(CLI::Range(1, 1024));
  run->add_flag("--quick", f->quick, "the file's quick block: fewer seeds, smaller budgets");
  run->add_option("--backend", f->backend, "local or slurm")
      ->check(CLI::IsMember({"local", "slurm"}));
  run->add_option("--slurm-args", f->slurmArgs, "options passed to every sbatch");
  run->add_option("--out", f->out, "experiment folder (default runs/experiments/NAME)");
  run->add_flag("--quiet", f->quiet, "print nothing but errors");
  run->add_option("--calibrate-from", f->calibrateFrom,
                  "estimate with the CPU times of these folders' finished cells too (e.g. the "
                  "--quick run)");
  run->add_option("--only", f->only,
                  "run only these conditions: GROUP[/LEVEL...] ('*' for any name; "
                  "EXPERIMENT:GROUP... with all), and the cells they read");
  run->add_flag("--dry-run", f->dryRun,
                "print the number of cells and the estimated CPU and wall time, run nothing");
  run->callback([f] { runExperiment(*f); });

  auto dir = std::make_shared<std::string>();
  CLI::App* status = exp->add_subcommand("status", "cells done, running, killed and left");
  status->add_option("dir", *dir, "experiment folder")->required();
  status->callback([dir] { showStatus(*dir); });

  auto reportDir = std::make_shared<std::string>();
  auto docs = std::make_shared<std::string>();
  auto noFigures = std::make_shared<bool>(false);
  CLI::App* report = exp->add_subcommand(
      "report", "tables, figures and a verdict per claim from the finished cells (report.md)");
  report->add_option("dir", *reportDir, "experiment folder")->required();
  report->add_option("--docs", *docs, "also write the results page (e.g. docs/results.md)");
  report->add_flag("--no-figures", *noFigures, "tables and verdicts only (no EGL needed)");
  report->callback([reportDir, docs, noFigures] { writeReports(*reportDir, *docs, !*noFigures); });

  auto archiveDir = std::make_shared<std::string>();
  auto archiveOut = std::make_shared<std::string>();
  CLI::App* archive = exp->add_subcommand(
      "archive",
      "copy a folder's finished cells without learned tables and per-episode logs (to commit)");
  archive->add_option("dir", *archiveDir, "experiment folder")->required();
  archive->add_option("out", *archiveOut, "the archive folder (replaced when complete)")
      ->required();
  archive->callback([archiveDir, archiveOut] { archiveExperiment(*archiveDir, *archiveOut); });

  CLI::App* list = exp->add_subcommand("list", "the shipped experiments with their cell counts");
  list->callback([] { listExperiments(); });

  auto a = std::make_shared<std::string>();
  auto b = std::make_shared<std::string>();
  CLI::App* compare = exp->add_subcommand(
      "compare", "check that two folders hold the same cells, apart from time measurements");
  compare->add_option("a", *a, "experiment folder")->required();
  compare->add_option("b", *b, "another experiment folder")->required();
  compare->callback([a, b] {
    std::vector<std::string> differences;
    std::string error;
    if (!ex::compareCellFolders(*a, *b, differences, error)) {
      if (!error.empty()) fail(error);
      for (const std::string& d : differences) std::printf("%s\n", d.c_str());
      fail(std::to_string(differences.size()) + " difference(s) between " + *a + " and " + *b);
    }
    std::printf("the cells of %s and %s are the same (time fields left out)\n", a->c_str(),
                b->c_str());
  });

  auto cellDir = std::make_shared<std::string>();
  auto key = std::make_shared<std::string>();
  CLI::App* cell =
      exp->add_subcommand("cell", "run one cell of a prepared folder (what the workers run)");
  cell->add_option("dir", *cellDir, "experiment folder")->required();
  cell->add_option("key", *key, "cell key (cells.json)")->required();
  cell->callback([cellDir, key] {
    std::string error;
    if (!ex::runCellInFolder(*cellDir, *key, error)) fail(error);
  });
}

}  // namespace cli
