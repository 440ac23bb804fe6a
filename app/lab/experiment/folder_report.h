// `rlpr-lab experiment report DIR`: the reports of an experiment folder from what it holds
// (experiment.json for the files, cells.json for the cells, cells/KEY/measures.json), one
// report.md for a single experiment, or reports/NAME/report.md and an index for several.
#pragma once

#include <string>
#include <vector>

#include "app/lab/experiment/cell_index.h"
#include "app/lab/experiment/report.h"

namespace lab::experiment {

/// Writes the report(s) of folder `dir` (docs/experiments.md, The report) and, with
/// options.docs set, the results page. `reports` receives each experiment's report. False with
/// a message naming the file at fault.
bool writeFolderReport(const std::string& dir, const ReportOptions& options,
                       std::vector<ExperimentReport>& reports, std::string& error);

/// The command that reproduces a folder of `index` ("rlpr-lab experiment run NAME --seeds N").
std::string reproduceCommand(const CellIndex& index);

}  // namespace lab::experiment
