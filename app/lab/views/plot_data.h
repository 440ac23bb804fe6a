// Learning curves read from run folders (docs/training.md): a run's eval.csv, an experiment's
// eval_summary.csv (mean ± spread over runs) or its run-*/eval.csv files; one series per folder.
#pragma once

#include <string>
#include <vector>

namespace lab::views {

/// The quantity a learning curve shows (columns of eval.csv).
enum class PlotMetric { kSuccess, kCollision, kSteps, kReturn };

/// Parses "success", "collision", "steps" or "return"; false if unknown.
bool parsePlotMetric(const std::string& name, PlotMetric& metric);

/// The metric names parsePlotMetric accepts, in documentation order.
const std::vector<std::string>& plotMetricNames();

/// Axis title of a metric ("greedy success rate", …).
std::string metricTitle(PlotMetric metric);

/// True for metrics that are rates in [0, 1].
bool metricIsRate(PlotMetric metric);

/// How a series is drawn.
enum class SeriesStyle {
  kLine,   ///< a thick line over a translucent band [lo, hi]
  kPoints  ///< markers joined by a thin line, each with a vertical interval bar [lo, hi]
};

/// One curve: y over x, with an optional band [lo, hi] (empty vectors: no band). Non-finite
/// y values are gaps.
struct Series {
  std::string label;
  std::vector<double> x;
  std::vector<double> y;
  std::vector<double> lo;
  std::vector<double> hi;
  int runs = 1;  ///< runs averaged into the curve
  SeriesStyle style = SeriesStyle::kLine;
};

/// A whole plot.
struct Plot {
  std::string title;
  std::string xLabel = "training episodes";
  std::string yLabel;
  bool unitRange = false;  ///< y axis fixed to [0, 1] (rates)
  std::vector<Series> series;
  /// Non-empty: a bar plot. Category i sits at x = i; each series draws one bar per category
  /// (series side by side) from 0 to y[i] with an interval whisker [lo[i], hi[i]].
  std::vector<std::string> categories;
  std::string bandLegend = "mean ± sd";  ///< legend note of series with a band ("": none)
};

/// A numeric CSV table with a header row.
struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  /// The index of a column, -1 if absent.
  int column(const std::string& name) const;
};

/// Reads a numeric CSV with a header row; false with "PATH:LINE: what is wrong".
bool readCsvTable(const std::string& path, CsvTable& table, std::string& error);

/// Reads the curve of `metric` from one folder: eval_summary.csv (mean ± sd band) if present,
/// else eval.csv (one run), else the run-*/eval.csv files (mean ± sd over them). The label is
/// "<repr>, <method>" from config.json. False with a message naming the file (and line).
bool loadRunSeries(const std::string& dir, PlotMetric metric, Series& series, std::string& error);

/// The plot of `metric` for several folders (one series each; equal labels get the folder name).
bool loadRunPlot(const std::vector<std::string>& dirs, PlotMetric metric, Plot& plot,
                 std::string& error);

}  // namespace lab::views
