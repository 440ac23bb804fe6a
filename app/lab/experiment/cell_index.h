// cells.json of an experiment folder (docs/experiments.md, "The experiment folder"): which
// experiments made it, with which seeds, and every cell of every condition with its key and
// resolved configuration. The runner writes it; the report and `status` read it.
#pragma once

#include <string>
#include <vector>

#include "app/lab/experiment/spec.h"

namespace lab::experiment {

/// One experiment file behind a folder.
struct ExperimentFile {
  std::string name;  ///< Spec::name
  std::string file;  ///< the path as given on the command line
  std::string hash;  ///< fnv1aHex of the file's bytes
};

/// The contents of cells.json.
struct CellIndex {
  std::string programVersion;  ///< lab::version() of the runner that wrote it
  std::vector<ExperimentFile> experiments;
  int seeds = 0;       ///< seeds per condition (1 ... seeds)
  bool quick = false;  ///< made with --quick
  /// One entry per experiment, condition and seed (a key shared by two conditions appears twice;
  /// its folder is cells/KEY once).
  std::vector<Cell> cells;
};

/// cells.json text (2-space indentation, cells in expansion order).
std::string cellIndexJson(const CellIndex& index);

/// Writes DIR/cells.json atomically.
bool writeCellIndex(const std::string& dir, const CellIndex& index, std::string& error);

/// Reads DIR/cells.json; false with "DIR/cells.json: json.path: what is wrong" otherwise.
bool loadCellIndex(const std::string& dir, CellIndex& index, std::string& error);

/// The first cell with `key`, or nullptr.
const Cell* findCell(const CellIndex& index, const std::string& key);

/// DIR/cells/KEY, the folder of a finished cell.
std::string cellDir(const std::string& dir, const std::string& key);

}  // namespace lab::experiment
