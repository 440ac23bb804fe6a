// The experiment runner (docs/experiments.md, "Running, resuming, status" and "Backends"): an
// experiment folder with experiment.json, cells.json and cells/KEY/ folders that are complete or
// absent; a local pool of worker processes or Slurm job arrays; status read from the folder.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "app/lab/experiment/cell_index.h"

namespace lab::experiment {

/// What `experiment run` was asked to do.
struct RunOptions {
  std::vector<std::string> files;          ///< experiment files (one, or every claim with `all`)
  std::string dir;                         ///< the experiment folder
  int seeds = 0;                           ///< seeds per condition (0: the file's)
  bool quick = false;                      ///< the files' quick blocks
  int jobs = 1;                            ///< local: worker processes
  std::string backend = "local";           ///< local | slurm
  std::string slurmArgs;                   ///< extra sbatch options, shell words
  bool quiet = false;                      ///< no estimate, progress or summary
  bool dryRun = false;                     ///< local: print the cells and the estimate, run nothing
  std::vector<std::string> calibrateFrom;  ///< more folders whose finished cells calibrate
  std::vector<std::string> only;           ///< condition filters (selectCells); empty: all
  std::string worker;  ///< the rlpr-lab executable workers run (`experiment cell`)
};

/// The folder of shipped experiments: experiments/ of the working directory, else of the data
/// folder (app/lab/data_dir.h).
std::string experimentsFolder();

/// The experiment files of experimentsFolder(), sorted: every *.json, or with claimsOnly the
/// claim*.json files; false with a message if there are none.
bool shippedExperimentFiles(bool claimsOnly, std::vector<std::string>& files, std::string& error);

/// NAME (a file of experimentsFolder() without .json), `all` (the claim*.json files there,
/// sorted) or a path -> experiment files; false with a message naming what was not found.
bool resolveExperimentFiles(const std::string& nameOrFile, std::vector<std::string>& files,
                            std::string& error);

/// Reads and expands every file into one index (seeds, quick as given).
bool buildIndex(const std::vector<std::string>& files, int seeds, bool quick, CellIndex& index,
                std::string& error);

/// Makes or checks DIR for `index`: refuses a folder made by other files or another program
/// version (naming both) and a cell running elsewhere; removes stale .part folders; writes
/// experiment.json (first time) and cells.json. `removed` counts the stale folders.
bool prepareFolder(const std::string& dir, const std::vector<std::string>& files,
                   const CellIndex& index, int& removed, std::string& error);

/// Runs cell `key` of DIR in this process (`experiment cell DIR KEY`): in
/// cells/KEY.part-HOST-PID, renamed to cells/KEY when complete. Nothing to do if it is done.
bool runCellInFolder(const std::string& dir, const std::string& key, std::string& error);

/// Estimated CPU seconds per cell: work units (episodes, test episodes) times a factor per kind,
/// map and representation, calibrated from the finished cells' timing.json when there are some.
class CostModel {
 public:
  /// Calibrates from the finished cells of `index` in `dir`.
  void calibrate(const std::string& dir, const CellIndex& index);
  /// Calibrates from the finished cells of `dir` and of the folders `others` (each with its own
  /// cells.json, e.g. a --quick run of the same files). False with a message if one of `others`
  /// is not an experiment folder.
  bool calibrate(const std::string& dir, const CellIndex& index,
                 const std::vector<std::string>& others, std::string& error);
  /// Estimated CPU seconds of `cell`.
  double estimate(const Cell& cell) const;
  /// Finished cells the factors come from.
  int calibratedFrom() const { return samples_; }

 private:
  std::map<std::string, double> factor_;  // "kind map repr" -> CPU seconds per unit
  double scale_ = 1.0;                    // measured / default, over every calibrated cell
  int samples_ = 0;
};

/// The part of `index` that `only` selects (every cell when it is empty). A filter
/// GROUP[/LEVEL...] selects the cells whose group and levels, in axis order, begin with its parts;
/// `*` stands for any name, and with several experiment files EXPERIMENT:GROUP[/LEVEL...] names
/// the experiment (without it, the filter looks in each). The cells a selected cell reads are
/// selected with it. False with a message naming a filter that selects nothing, or a malformed
/// one.
bool selectCells(const CellIndex& index, const std::vector<std::string>& only,
                 CellIndex& selected, std::string& error);

/// The cells still to run: one per key, not finished in `dir`, in index order; with them the
/// archived cells (archive.h, no table kept) that a cell still to run reads.
std::vector<const Cell*> pendingCells(const std::string& dir, const CellIndex& index);

/// An experiment's share of the cells to run.
struct ScheduledExperiment {
  std::string name;                ///< Spec::name
  std::vector<const Cell*> cells;  ///< longest first
};

/// The order the local workers take `cells` in, by experiment: the experiments of `index` with
/// the least estimated work left first, so that whole experiments finish (and can be reported) as
/// early as possible; within one, the longest cells first. A cell that several experiments share
/// goes with the first of them to run; experiments with nothing left are left out.
std::vector<ScheduledExperiment> scheduleByExperiment(const std::vector<const Cell*>& cells,
                                                      const CellIndex& index,
                                                      const CostModel& model);

/// scheduleByExperiment's cells, one list.
std::vector<const Cell*> scheduleOrder(const std::vector<const Cell*>& cells,
                                       const CellIndex& index, const CostModel& model);

/// Estimated wall time (s) of running `cells` on `jobs` workers: each free worker takes the first
/// cell, in the order given, whose source is done (list scheduling with the model's estimates).
double estimateWall(const std::vector<const Cell*>& cells, const CostModel& model, int jobs);

/// Local backend: `options.jobs` worker processes run the cells of `index` that `options.only`
/// selects (selectCells); every finished cell of the folder calibrates the estimate. False if
/// a cell failed (the others still run, except those that read a failed cell).
bool runLocal(const RunOptions& options, const CellIndex& index, std::string& error);

/// Slurm backend: one sbatch job array per stage of the pending cells (those `options.only`
/// selects), each after the last, then a job that runs `experiment status`. `submitted` receives the job ids.
bool submitSlurm(const RunOptions& options, const CellIndex& index,
                 std::vector<std::string>& submitted, std::string& error);

/// Counts of one folder.
struct FolderStatus {
  size_t cells = 0;    ///< distinct keys in cells.json
  size_t done = 0;     ///< cells/KEY present
  size_t running = 0;  ///< .part folder with a heartbeat in the last 2 minutes
  size_t killed = 0;   ///< .part folder without one (removed and redone by the next run)
  size_t failed = 0;   ///< .part folder whose worker wrote error.txt
  std::vector<std::string> errors;  ///< "KEY (condition): message" of the failed cells
};

/// Reads `dir` (cells.json and cells/) into `status`, and a table per experiment and group into
/// `text`.
bool folderStatus(const std::string& dir, FolderStatus& status, std::string& text,
                  std::string& error);

}  // namespace lab::experiment
