// The figures of an experiment report (docs/experiments.md, Figures) as plots of the project's
// plot view: learning curves with 95 % bootstrap bands, IQM against a level value with 95 %
// intervals, and bars of IQMs with their intervals; rendered headless to PNG.
#pragma once

#include <string>
#include <vector>

#include "app/lab/experiment/report.h"
#include "app/lab/experiment/results.h"
#include "app/lab/views/plot_data.h"

namespace lab::experiment {

/// Reads one eval.csv column of a training cell as a curve over its `episode` column; metric
/// is success, collision, steps or path_ratio (steps and path ratio of 0 mean "no successful
/// episode" and become gaps). False with a message naming the file.
bool loadCellCurve(const std::string& cellDir, const std::string& metric, std::vector<double>& x,
                   std::vector<double>& y, std::string& error);

/// A bar plot of one category whose series outnumber the palette's colours (an axis of many
/// levels, like the ablations) becomes one unnamed series with a bar per level, the level names
/// under the bars and `axis` as the x title, instead of a legend of repeated colours; any other
/// plot is left as it is. `levels` are the series' level names, in order.
void oneBarPerLevel(views::Plot& plot, const std::vector<std::string>& levels,
                    const std::string& axis);

/// The panels of one figure (curve: one per level of `panels`, else one). False with a
/// message naming the figure if an axis does not exist or a file cannot be read.
bool figurePlots(const ExperimentResults& results, const Figure& figure,
                 std::vector<views::Plot>& panels, std::string& error);

/// Draws panels side by side (each panelWidth x panelHeight pixels) into a PNG.
bool renderPanels(const std::vector<views::Plot>& panels, int panelWidth, int panelHeight,
                  const std::string& path, std::string& error);

/// Renders every figure of the spec to outDir/figures/NAME.png and lists them.
bool renderFigures(const ExperimentResults& results, int panelWidth, int panelHeight,
                   const std::string& outDir, std::vector<FigureFile>& files, std::string& error);

}  // namespace lab::experiment
