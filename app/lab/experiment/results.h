// The measured results of an experiment folder (docs/experiments.md, measures.json): every
// condition of the file with the measures of its finished seeds, and the samples that
// selectors name, ready for the statistics of app/lab/stats.h.
#pragma once

#include <cstdint>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "app/lab/experiment/spec.h"
#include "app/lab/stats.h"

namespace lab::experiment {

/// The measures of one cell (one seed of a condition).
struct SeedResult {
  uint64_t seed = 1;
  std::string key;    ///< the cell's key (its folder is cells/KEY)
  bool done = false;  ///< cells/KEY/measures.json exists
  std::map<std::string, stats::Value> measures;
  double finishedAt = 0.0;  ///< measures.json's modification time (s since the epoch)
  double seconds = 0.0;     ///< the cell's run time (timing.json, progress.json), 0 if unknown
};

/// A group and one level of each of its axes, with its seeds.
struct Condition {
  std::string group;
  CellKind kind = CellKind::kTrain;
  std::vector<std::string> axes;    ///< the group's axes, in order
  std::vector<std::string> levels;  ///< one per axis, in axis order
  std::vector<SeedResult> seeds;    ///< in seed order
  /// Seeds whose cell is not finished.
  int missing() const;
  /// "group/level/level", as in placeholders and messages.
  std::string name() const;
  /// The level of `axis`, or nullptr if the group has no such axis.
  const std::string* level(const std::string& axis) const;
};

/// What a set of cells cost: the distinct cells (a cell that several conditions or experiments
/// share counts once), their CPU time summed, and the wall time from the first cell's start to
/// the last's end.
struct FolderTime {
  int cellsDone = 0, cellsTotal = 0;
  double cpuSeconds = 0.0;   ///< sum of cpu_seconds over the distinct finished cells
  double wallSeconds = 0.0;  ///< 0 if unknown
};

/// Adds up cells into a FolderTime, each key once.
class CellTimes {
 public:
  /// Counts cell `s` unless its key was counted before.
  void add(const SeedResult& s);
  /// The cells added so far.
  FolderTime total() const;

 private:
  std::set<std::string> all_, done_;
  double cpuSeconds_ = 0.0;
  double first_ = std::numeric_limits<double>::infinity(), last_ = 0.0;
};

/// All conditions of one experiment with what its folder holds.
struct ExperimentResults {
  Spec spec;
  std::string dir;                    ///< the experiment folder
  std::vector<Condition> conditions;  ///< group order, then the last axis fastest
  int cellsDone = 0;                  ///< distinct cells finished
  int cellsTotal = 0;                 ///< distinct cells of the experiment
  double cpuSeconds = 0.0;            ///< sum of the finished cells' cpu_seconds
  double wallSeconds = 0.0;           ///< first cell start to last cell end (0 if unknown)
};

/// Parses measures.json text: an object of numbers, nulls and {"censored_above": B}. False with
/// "SOURCE: NAME: what is wrong" otherwise.
bool parseMeasures(const std::string& text, const std::string& source,
                   std::map<std::string, stats::Value>& out, std::string& error);

/// When the finished cell in CELL_DIR finished, in seconds since 1970: timing.json's
/// `finished_at`, else (a cell written before the runner kept it) its measures.json's
/// modification time; 0 if neither can be read.
double cellFinishedAt(const std::string& cellDir);

/// Builds the conditions of `spec` and reads DIR/cells/KEY/measures.json of each of `cells`
/// (the experiment's cells, as cells.json lists them; absent folders are unfinished cells).
/// False with a message naming the file.
bool loadResults(const Spec& spec, const std::vector<Cell>& cells, const std::string& dir,
                 ExperimentResults& out, std::string& error);

/// The conditions `selector` names (axes it does not name are spanned), in order. False with a
/// message if the group or an axis or level does not exist or nothing is selected.
bool selectConditions(const ExperimentResults& results, const Selector& selector,
                      std::vector<const Condition*>& out, std::string& error);

/// One stratum per condition: the measure of each finished seed. False with a message naming
/// the measures.json that lacks it.
bool sampleOf(const ExperimentResults& results, const std::vector<const Condition*>& conditions,
              const std::string& measure, stats::Sample& out, std::string& error);

/// The group named `name`, or nullptr.
const Group* findGroup(const Spec& spec, const std::string& name);

/// The axis `axis` of `group`, or nullptr.
const Axis* findAxis(const Group& group, const std::string& axis);

/// The label of a level (its name when it has none).
std::string levelLabel(const Axis& axis, const std::string& level);

/// Unfinished cells among the conditions.
int missingCells(const std::vector<const Condition*>& conditions);

}  // namespace lab::experiment
