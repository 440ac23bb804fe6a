// Reports of a folder with several experiments (`experiment run all`) and the project's results
// page: an index report with every verdict, and docs/results.md regenerated from the reports
// (their figures copied beside it), so that no number in it is typed by hand.
#pragma once

#include <string>
#include <vector>

#include "app/lab/experiment/report.h"

namespace lab::experiment {

/// The FolderTime of the experiments of one folder (their cells matched by key).
FolderTime folderTime(const std::vector<ExperimentResults>& results);

/// The index report.md of a suite: what made the folder, and per experiment its title, book
/// section, cells, verdict lines and a link to its report (`paths`: relative to the index).
std::string suiteIndex(const std::vector<ExperimentReport>& reports,
                       const std::vector<std::string>& paths, const RunInfo& info,
                       const FolderTime& time);

/// The results page from the reports: a summary table of every verdict, then each report with
/// its headings one level down and its figures copied to FIGURES/NAME-FIGURE.png, where FIGURES
/// is the folder `figures` beside `docsFile`. `command` is the command that regenerates the
/// page, `time` what the whole folder cost. Written atomically; false with a message naming the
/// file that failed.
bool writeResultsPage(const std::vector<ExperimentReport>& reports, const FolderTime& time,
                      const std::string& docsFile, const std::string& command, std::string& error);

}  // namespace lab::experiment
