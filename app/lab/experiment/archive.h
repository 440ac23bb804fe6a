// What of an experiment folder is kept in version control (docs/experiments.md, "Keeping
// results"): the finished cells' measures, curves and summaries, without the learned tables and
// per-episode logs, so that a long experiment can be carried from one machine to the next and
// resumed there, and reported on without rerunning anything.
#pragma once

#include <string>
#include <vector>

namespace lab::experiment {

/// The marker an archived cell folder holds (`archived.json`: the files left out).
inline constexpr const char* kArchivedMarker = "archived.json";

/// Whether FILE (a name in a finished cell's folder) is left out of an archive: learned tables
/// (`*.bin`, `agent.csv`), the per-episode log (`episodes.csv`), the map copy (`map.json`:
/// `config.json` keeps the map's path and hash) and per-decision traces (`trace*.csv`).
bool leftOutOfArchive(const std::string& file);

/// Whether the finished cell folder CELL_DIR was archived (holds kArchivedMarker): its
/// measures and curves are there, its table and map copy are not.
bool isArchivedCell(const std::string& cellDir);

/// What archiveFolder did.
struct ArchiveStats {
  size_t cells = 0;    ///< finished cells copied
  size_t files = 0;    ///< files copied
  size_t bytes = 0;    ///< bytes copied
  size_t dropped = 0;  ///< files left out
  size_t skipped = 0;  ///< unfinished cell folders (.part) not copied
};

/// Makes OUT a copy of the experiment folder DIR (experiment.json, cells.json and every finished
/// cell, without what leftOutOfArchive names; each cell gets kArchivedMarker). OUT is written
/// next to itself and renamed into place, replacing an older archive only once the new one is
/// complete. DIR may itself be an archive, or a copy of one with more cells. False with a
/// message naming the folder or file at fault.
bool archiveFolder(const std::string& dir, const std::string& out, ArchiveStats& stats,
                   std::string& error);

}  // namespace lab::experiment
