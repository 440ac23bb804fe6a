// The report of an experiment folder (docs/experiments.md, The report): report.md with a table
// per group (IQM [95 % CI] over seeds), the figures as PNG, every claim's rule, statistics and
// verdict, and the discussion with its placeholders filled from the data.
#pragma once

#include <string>
#include <vector>

#include "app/lab/experiment/results.h"
#include "app/lab/experiment/verdict.h"

namespace lab::experiment {

/// How the report is written.
struct ReportOptions {
  bool figures = true;   ///< render the figures as PNG (headless EGL)
  int panelWidth = 800;  ///< figure panel size, pixels
  int panelHeight = 500;
  std::string docs;  ///< if set: also regenerate this results file (docs/results.md) and copy
                     ///< the figures into a figures/ folder beside it
};

/// What the folder was made with, for the header.
struct RunInfo {
  std::string programVersion;  ///< the version that made the cells
  int seeds = 0;               ///< seeds per condition (1 … seeds)
  bool quick = false;
  std::string command;  ///< the command that reproduces the folder
};

/// One claim's verdict, for index reports and results.md.
struct Verdict {
  std::string claim;
  Outcome outcome = Outcome::kInconclusive;
  std::string line;  ///< "claimN: holds (…the numbers…)"
};

/// A figure written beside a report.
struct FigureFile {
  std::string name;  ///< Figure::name
  std::string path;  ///< relative to the report ("figures/curves.png")
};

/// One experiment's report text and verdicts.
struct ExperimentReport {
  std::string name, title, book;
  std::string dir;  ///< the folder report.md was written to (figure paths are relative to it)
  std::string markdown;
  std::vector<Verdict> verdicts;
  std::vector<FigureFile> figures;
};

/// A duration as the reports print it: "8.4 s", "41 s", "41.4 min", "2.27 h".
std::string formatDuration(double seconds);

/// The table rows of one group: "| condition | seeds | measure… |" with IQM [95 % CI] cells.
bool groupTable(const ExperimentResults& results, const Group& group, std::string& out,
                std::string& error);

/// The claim section (rule, statistics per level, verdict line) and its verdict.
bool claimSection(const ExperimentResults& results, const Claim& claim, std::string& out,
                  Verdict& verdict, std::string& error);

/// The whole report.md text; `figures` are embedded by their paths.
bool composeReport(const ExperimentResults& results, const RunInfo& info,
                   const std::vector<FigureFile>& figures, ExperimentReport& out,
                   std::string& error);

/// Renders the figures of `results` into outDir/figures/NAME.png and writes outDir/report.md.
bool writeExperimentReport(const ExperimentResults& results, const RunInfo& info,
                           const ReportOptions& options, const std::string& outDir,
                           ExperimentReport& out, std::string& error);

}  // namespace lab::experiment
