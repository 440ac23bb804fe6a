#include "app/lab/views/plot_data.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <sstream>

#include "app/lab/config.h"
#include "app/lab/training.h"
#include "engine/io/atomic_file.h"

namespace fs = std::filesystem;

namespace lab::views {

bool parsePlotMetric(const std::string& name, PlotMetric& metric) {
  if (name == "success") metric = PlotMetric::kSuccess;
  else if (name == "collision") metric = PlotMetric::kCollision;
  else if (name == "steps") metric = PlotMetric::kSteps;
  else if (name == "return") metric = PlotMetric::kReturn;
  else return false;
  return true;
}

const std::vector<std::string>& plotMetricNames() {
  static const std::vector<std::string> names = {"success", "collision", "steps", "return"};
  return names;
}

std::string metricTitle(PlotMetric metric) {
  switch (metric) {
    case PlotMetric::kSuccess: return "greedy success rate";
    case PlotMetric::kCollision: return "greedy collision rate";
    case PlotMetric::kSteps: return "mean steps to goal";
    case PlotMetric::kReturn: return "mean return";
  }
  return "";
}

bool metricIsRate(PlotMetric metric) {
  return metric == PlotMetric::kSuccess || metric == PlotMetric::kCollision;
}

namespace {

std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) out.push_back(cell);
  if (!line.empty() && line.back() == ',') out.emplace_back();  // a trailing empty cell
  return out;
}

bool requireColumn(const CsvTable& t, const std::string& path, const std::string& name, int& col,
                   std::string& error) {
  col = t.column(name);
  if (col < 0) error = path + ": no column '" + name + "'";
  return col >= 0;
}

// The eval.csv column of a metric.
std::string evalColumn(PlotMetric m) {
  switch (m) {
    case PlotMetric::kSuccess: return "success_rate";
    case PlotMetric::kCollision: return "collision_rate";
    case PlotMetric::kSteps: return "mean_steps";
    case PlotMetric::kReturn: return "mean_return";
  }
  return "";
}

// The eval_summary.csv prefix of a metric ("" if the summary does not hold it).
std::string summaryPrefix(PlotMetric m) {
  switch (m) {
    case PlotMetric::kSuccess: return "success";
    case PlotMetric::kCollision: return "collision";
    case PlotMetric::kSteps: return "steps";
    case PlotMetric::kReturn: return "";
  }
  return "";
}

// "<repr>, <method>" from a run's config.json (the method it resolves to: tstc for le-RLPR's
// auto, ...), "" if it cannot be read.
std::string configLabel(const fs::path& configPath) {
  TrainConfig c;
  std::string ignored;
  if (!readRunConfig(configPath.string(), c, nullptr, ignored) || !resolveConfig(c, ignored))
    return "";
  return std::string(rl::observerName(c.repr)) + ", " + rl::methodName(c.agent.method);
}

// Mean ± sd over several runs' eval.csv (rows aligned by index, as eval_summary.csv), over the
// runs that have the value; where no run has one the curve has a gap (NaN).
bool aggregateRuns(const std::vector<fs::path>& files, PlotMetric metric, Series& s,
                   std::string& error) {
  std::vector<std::vector<double>> ys;
  std::vector<double> x;
  for (const fs::path& f : files) {
    CsvTable t;
    int ce, cv;
    if (!readCsvTable(f.string(), t, error) ||
        !requireColumn(t, f.string(), "episode", ce, error) ||
        !requireColumn(t, f.string(), evalColumn(metric), cv, error))
      return false;
    std::vector<double> y;
    std::vector<double> xs;
    for (const auto& r : t.rows) {
      xs.push_back(r[static_cast<size_t>(ce)]);
      y.push_back(r[static_cast<size_t>(cv)]);
    }
    if (x.empty() || xs.size() < x.size()) x = xs;
    ys.push_back(std::move(y));
  }
  size_t rows = x.size();
  for (const auto& y : ys) rows = std::min(rows, y.size());
  s.runs = static_cast<int>(ys.size());
  for (size_t i = 0; i < rows; ++i) {
    double sum = 0.0, sq = 0.0, n = 0.0;
    for (const auto& y : ys) {
      if (std::isnan(y[i])) continue;
      sum += y[i];
      sq += y[i] * y[i];
      n += 1.0;
    }
    s.x.push_back(x[i]);
    if (n == 0.0) {
      const double gap = std::numeric_limits<double>::quiet_NaN();
      s.y.push_back(gap);
      if (ys.size() > 1) {
        s.lo.push_back(gap);
        s.hi.push_back(gap);
      }
      continue;
    }
    double mean = sum / n;
    double sd = n > 1 ? std::sqrt(std::max(0.0, (sq - n * mean * mean) / (n - 1))) : 0.0;
    s.y.push_back(mean);
    if (ys.size() > 1) {
      s.lo.push_back(mean - sd);
      s.hi.push_back(mean + sd);
    }
  }
  return true;
}

}  // namespace

int CsvTable::column(const std::string& name) const {
  auto it = std::find(header.begin(), header.end(), name);
  return it == header.end() ? -1 : static_cast<int>(it - header.begin());
}

bool readCsvTable(const std::string& path, CsvTable& table, std::string& error) {
  auto text = engine::readFile(path, error);
  if (!text) return false;
  std::stringstream in(*text);
  std::string line;
  int lineNo = 0;
  table = CsvTable{};
  while (std::getline(in, line)) {
    ++lineNo;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    std::vector<std::string> cells = splitCsv(line);
    if (table.header.empty()) {
      table.header = cells;
      continue;
    }
    if (cells.size() != table.header.size()) {
      error = path + ":" + std::to_string(lineNo) + ": expected " +
              std::to_string(table.header.size()) + " values, got " +
              std::to_string(cells.size());
      return false;
    }
    std::vector<double> row;
    for (const std::string& c : cells) {
      // An empty cell is a missing value (e.g. mean steps when no test episode succeeded).
      if (c.empty()) {
        row.push_back(std::numeric_limits<double>::quiet_NaN());
        continue;
      }
      char* end = nullptr;
      double v = std::strtod(c.c_str(), &end);
      if (end != c.c_str() + c.size()) {
        error = path + ":" + std::to_string(lineNo) + ": '" + c + "' is not a number";
        return false;
      }
      row.push_back(v);
    }
    table.rows.push_back(std::move(row));
  }
  if (table.header.empty()) {
    error = path + ": empty file";
    return false;
  }
  return true;
}

bool loadRunSeries(const std::string& dir, PlotMetric metric, Series& s, std::string& error) {
  s = Series{};
  fs::path d(dir);
  std::error_code ec;
  if (!fs::is_directory(d, ec)) {
    error = dir + ": not a run folder (no such directory)";
    return false;
  }
  std::vector<fs::path> runs;
  for (const auto& e : fs::directory_iterator(d, ec))
    if (e.is_directory() && e.path().filename().string().rfind("run-", 0) == 0 &&
        fs::exists(e.path() / "eval.csv"))
      runs.push_back(e.path() / "eval.csv");
  std::sort(runs.begin(), runs.end());
  s.label = configLabel(d / "config.json");
  if (s.label.empty() && !runs.empty()) s.label = configLabel(runs[0].parent_path() / "config.json");
  if (s.label.empty()) s.label = d.filename().empty() ? dir : d.filename().string();

  fs::path summary = d / "eval_summary.csv";
  std::string prefix = summaryPrefix(metric);
  if (fs::exists(summary) && (!prefix.empty() || runs.empty())) {
    CsvTable t;
    int ce, cm, cs, cr;
    if (!readCsvTable(summary.string(), t, error)) return false;
    if (prefix.empty()) {
      error = summary.string() + ": holds no '" + evalColumn(metric) +
              "' summary and the folder has no run-*/eval.csv to compute it from";
      return false;
    }
    if (!requireColumn(t, summary.string(), "episode", ce, error) ||
        !requireColumn(t, summary.string(), prefix + "_mean", cm, error) ||
        !requireColumn(t, summary.string(), prefix + "_sd", cs, error))
      return false;
    cr = t.column("runs");
    for (const auto& r : t.rows) {
      double m = r[static_cast<size_t>(cm)], sd = r[static_cast<size_t>(cs)];
      s.x.push_back(r[static_cast<size_t>(ce)]);
      s.y.push_back(m);
      s.lo.push_back(m - sd);
      s.hi.push_back(m + sd);
      if (cr >= 0) s.runs = static_cast<int>(r[static_cast<size_t>(cr)]);
    }
  } else if (fs::exists(d / "eval.csv")) {
    if (!aggregateRuns({d / "eval.csv"}, metric, s, error)) return false;
  } else if (!runs.empty()) {
    if (!aggregateRuns(runs, metric, s, error)) return false;
  } else {
    error = dir + ": no eval.csv, eval_summary.csv or run-*/eval.csv (not a run folder)";
    return false;
  }
  // Missing values are gaps (NaN: no successful test episode); a curve needs one value at least.
  if (std::none_of(s.y.begin(), s.y.end(), [](double y) { return std::isfinite(y); })) {
    error = dir + ": the evaluation table has no rows with a " + evalColumn(metric) + " value";
    return false;
  }
  // Rates cannot leave [0, 1], whatever mean ± sd says.
  if (metricIsRate(metric))
    for (size_t i = 0; i < s.lo.size(); ++i) {
      s.lo[i] = std::max(0.0, s.lo[i]);
      s.hi[i] = std::min(1.0, s.hi[i]);
    }
  if (s.runs > 1) s.label += " (" + std::to_string(s.runs) + " runs)";
  return true;
}

bool loadRunPlot(const std::vector<std::string>& dirs, PlotMetric metric, Plot& plot,
                 std::string& error) {
  plot = Plot{};
  plot.yLabel = metricTitle(metric);
  plot.unitRange = metricIsRate(metric);
  plot.title = metricTitle(metric);
  plot.title[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(plot.title[0])));
  if (dirs.empty()) {
    error = "no run folder given";
    return false;
  }
  for (const std::string& d : dirs) {
    Series s;
    if (!loadRunSeries(d, metric, s, error)) return false;
    plot.series.push_back(std::move(s));
  }
  // Equal labels (e.g. two seeds of one setting) are told apart by their folder names.
  for (size_t i = 0; i < plot.series.size(); ++i)
    for (size_t k = 0; k < plot.series.size(); ++k)
      if (i != k && plot.series[i].label == plot.series[k].label) {
        for (size_t m = 0; m < plot.series.size(); ++m) {
          std::string name = fs::path(dirs[m]).filename().string();
          if (name.empty()) name = fs::path(dirs[m]).parent_path().filename().string();
          if (plot.series[m].label.find(" [" + name + "]") == std::string::npos)
            plot.series[m].label += " [" + name + "]";
        }
        return true;
      }
  return true;
}

}  // namespace lab::views
