#include "app/lab/experiment/figures.h"

#include <cmath>
#include <filesystem>
#include <limits>

#include "app/lab/experiment/verdict.h"
#include "app/lab/views/offscreen.h"
#include "app/lab/views/plot_view.h"
#include "app/lab/views/view_common.h"

namespace fs = std::filesystem;

namespace lab::experiment {
namespace {

// The eval.csv column and the axis title of a curve metric.
bool curveMetric(const std::string& metric, std::string& column, std::string& title, bool& rate) {
  rate = metric == "success" || metric == "collision";
  if (metric == "success")
    column = "success_rate", title = "greedy success rate";
  else if (metric == "collision")
    column = "collision_rate", title = "greedy collision rate";
  else if (metric == "steps")
    column = "mean_steps", title = "mean steps to goal";
  else if (metric == "path_ratio")
    column = "path_ratio", title = "path ratio (path / shortest)";
  else
    return false;
  return true;
}

// The levels of an axis of the figure's group, or one empty level for no axis.
bool axisLevels(const Group& g, const std::string& axis, const std::string& where,
                std::vector<std::string>& levels, const Axis*& found, std::string& error) {
  levels.clear();
  found = nullptr;
  if (axis.empty()) {
    levels.push_back("");
    return true;
  }
  found = findAxis(g, axis);
  if (!found) {
    error = where + ": group " + g.name + " has no axis \"" + axis + "\"";
    return false;
  }
  for (const Level& l : found->levels) levels.push_back(l.name);
  return true;
}

// The conditions of group g with the given levels on the named axes (empty names skipped).
bool conditionsAt(const ExperimentResults& r, const Group& g,
                  const std::vector<std::pair<std::string, std::string>>& at,
                  std::vector<const Condition*>& out, std::string& error) {
  Selector s;
  s.group = g.name;
  for (const auto& [axis, level] : at)
    if (!axis.empty()) s.levels[axis] = level;
  return selectConditions(r, s, out, error);
}

std::string seedsNote(int n) { return " (" + std::to_string(n) + (n == 1 ? " seed)" : " seeds)"); }

bool curvePlots(const ExperimentResults& r, const Figure& f, const Group& g,
                std::vector<views::Plot>& panels, std::string& error) {
  std::string where = r.spec.source + ": figure " + f.name;
  std::string column, title;
  bool rate = false;
  if (!curveMetric(f.metric, column, title, rate)) {
    error = where + ": unknown metric \"" + f.metric + "\"";
    return false;
  }
  std::vector<std::string> panelLevels, seriesLevels;
  const Axis *panelAxis = nullptr, *seriesAxis = nullptr;
  if (!axisLevels(g, f.panels, where, panelLevels, panelAxis, error) ||
      !axisLevels(g, f.series, where, seriesLevels, seriesAxis, error))
    return false;
  for (const std::string& p : panelLevels) {
    views::Plot plot;
    plot.title = panelAxis ? levelLabel(*panelAxis, p) : r.spec.title;
    plot.yLabel = title + " (mean, 95 % CI)";
    plot.unitRange = rate;
    plot.bandLegend = "";
    for (const std::string& s : seriesLevels) {
      std::vector<const Condition*> conds;
      if (!conditionsAt(r, g, {{f.panels, p}, {f.series, s}}, conds, error)) return false;
      std::vector<std::vector<double>> runs;
      std::vector<double> x;
      for (const Condition* c : conds)
        for (const SeedResult& seed : c->seeds) {
          if (!seed.done) continue;
          std::vector<double> xs, ys;
          std::string dir = (fs::path(r.dir) / "cells" / seed.key).string();
          if (!loadCellCurve(dir, f.metric, xs, ys, error)) return false;
          if (x.empty() || xs.size() < x.size()) x = xs;
          runs.push_back(std::move(ys));
        }
      views::Series series;
      series.label = (seriesAxis ? levelLabel(*seriesAxis, s) : g.name) +
                     seedsNote(static_cast<int>(runs.size()));
      series.runs = static_cast<int>(runs.size());
      if (!runs.empty()) {
        stats::Band band = stats::meanBand(runs, kVerdictBootstrap);
        series.x.assign(x.begin(), x.begin() + static_cast<long>(band.mean.size()));
        series.y = band.mean;
        series.lo = band.lo;
        series.hi = band.hi;
      }
      plot.series.push_back(std::move(series));
    }
    panels.push_back(std::move(plot));
  }
  return true;
}

// Appends to `plot` one series of IQMs against x's level values per level of f.series in group
// g (one series named by the group if g has no such axis).
bool appendLevelSeries(const ExperimentResults& r, const Figure& f, const Group& g,
                       const std::string& where, views::Plot& plot, std::string& error) {
  std::vector<std::string> xLevels, seriesLevels;
  const Axis *xAxis = nullptr, *seriesAxis = nullptr;
  const std::string seriesName = g.name == f.group || findAxis(g, f.series) ? f.series : "";
  if (!axisLevels(g, f.x, where, xLevels, xAxis, error) ||
      !axisLevels(g, seriesName, where, seriesLevels, seriesAxis, error))
    return false;
  if (!xAxis) {
    error = where + ": a level figure needs x";
    return false;
  }
  for (const std::string& s : seriesLevels) {
    views::Series series;
    series.style = views::SeriesStyle::kPoints;
    series.label = seriesAxis ? levelLabel(*seriesAxis, s) : g.name;
    for (const Level& l : xAxis->levels) {
      if (!l.value) {
        error = where + ": level " + l.name + " of axis " + f.x + " has no value";
        return false;
      }
      std::vector<const Condition*> conds;
      stats::Sample sample;
      if (!conditionsAt(r, g, {{f.x, l.name}, {seriesName, s}}, conds, error) ||
          !sampleOf(r, conds, f.measure, sample, error))
        return false;
      stats::Estimate e = stats::estimateIqm(sample, kVerdictBootstrap);
      double nan = std::numeric_limits<double>::quiet_NaN();
      series.x.push_back(*l.value);
      series.y.push_back(e.defined ? e.value : nan);
      series.lo.push_back(e.defined ? e.lo : nan);
      series.hi.push_back(e.defined ? e.hi : nan);
    }
    plot.series.push_back(std::move(series));
  }
  return true;
}

bool levelPlot(const ExperimentResults& r, const Figure& f, const Group& g,
               std::vector<views::Plot>& panels, std::string& error) {
  std::string where = r.spec.source + ": figure " + f.name;
  views::Plot plot;
  plot.title = f.name;
  plot.xLabel = f.x;
  plot.yLabel = f.measure + " (IQM, 95 % CI)";
  if (!appendLevelSeries(r, f, g, where, plot, error)) return false;
  for (const std::string& name : f.with) {
    const Group* other = findGroup(r.spec, name);
    if (!other) {
      error = where + ": no group \"" + name + "\" (with)";
      return false;
    }
    if (!appendLevelSeries(r, f, *other, where, plot, error)) return false;
  }
  panels.push_back(std::move(plot));
  return true;
}

bool barPlot(const ExperimentResults& r, const Figure& f, const Group& g,
             std::vector<views::Plot>& panels, std::string& error) {
  std::string where = r.spec.source + ": figure " + f.name;
  std::vector<std::string> seriesLevels;
  const Axis* seriesAxis = nullptr;
  if (!axisLevels(g, f.series, where, seriesLevels, seriesAxis, error)) return false;
  views::Plot plot;
  plot.title = f.name;
  plot.xLabel = "";
  plot.yLabel = f.measure + " (IQM, 95 % CI)";
  // Categories: the levels of the other axes; one bar per series level in each.
  std::vector<std::vector<const Condition*>> byCategory;
  for (const Condition& c : r.conditions) {
    if (c.group != g.name) continue;
    std::string label;
    for (size_t i = 0; i < c.axes.size(); ++i)
      if (c.axes[i] != f.series)
        label += (label.empty() ? "" : " · ") + levelLabel(g.axes[i], c.levels[i]);
    if (label.empty()) label = g.name;
    auto it = std::find(plot.categories.begin(), plot.categories.end(), label);
    if (it == plot.categories.end()) {
      plot.categories.push_back(label);
      byCategory.emplace_back();
      it = plot.categories.end() - 1;
    }
    byCategory[static_cast<size_t>(it - plot.categories.begin())].push_back(&c);
  }
  for (const std::string& s : seriesLevels) {
    views::Series series;
    series.label = seriesAxis ? levelLabel(*seriesAxis, s) : f.measure;
    for (size_t i = 0; i < byCategory.size(); ++i) {
      std::vector<const Condition*> conds;
      for (const Condition* c : byCategory[i])
        if (!seriesAxis || *c->level(f.series) == s) conds.push_back(c);
      stats::Sample sample;
      if (!sampleOf(r, conds, f.measure, sample, error)) return false;
      stats::Estimate e = stats::estimateIqm(sample, kVerdictBootstrap);
      double nan = std::numeric_limits<double>::quiet_NaN();
      series.x.push_back(static_cast<double>(i));
      series.y.push_back(e.defined ? e.value : nan);
      series.lo.push_back(e.defined ? e.lo : nan);
      series.hi.push_back(e.defined ? e.hi : nan);
    }
    plot.series.push_back(std::move(series));
  }
  if (seriesAxis) oneBarPerLevel(plot, seriesLevels, f.series);
  panels.push_back(std::move(plot));
  return true;
}

}  // namespace

void oneBarPerLevel(views::Plot& plot, const std::vector<std::string>& levels,
                    const std::string& axis) {
  if (plot.categories.size() != 1 || plot.series.size() <= views::kSeriesColors ||
      levels.size() != plot.series.size())
    return;
  views::Series bars;
  for (size_t k = 0; k < plot.series.size(); ++k) {
    bars.x.push_back(static_cast<double>(k));
    bars.y.push_back(plot.series[k].y[0]);
    bars.lo.push_back(plot.series[k].lo[0]);
    bars.hi.push_back(plot.series[k].hi[0]);
  }
  plot.categories = levels;
  plot.series = {bars};
  plot.xLabel = axis;
}

bool loadCellCurve(const std::string& cellDir, const std::string& metric, std::vector<double>& x,
                   std::vector<double>& y, std::string& error) {
  std::string column, title;
  bool rate = false;
  if (!curveMetric(metric, column, title, rate)) {
    error = "unknown curve metric \"" + metric + "\"";
    return false;
  }
  std::string path = (fs::path(cellDir) / "eval.csv").string();
  views::CsvTable t;
  if (!views::readCsvTable(path, t, error)) return false;
  int ce = t.column("episode"), cv = t.column(column);
  if (ce < 0 || cv < 0) {
    error = path + ": no column '" + (ce < 0 ? "episode" : column) + "'";
    return false;
  }
  x.clear();
  y.clear();
  bool zeroIsGap = metric == "steps" || metric == "path_ratio";
  for (const auto& row : t.rows) {
    double v = row[static_cast<size_t>(cv)];
    x.push_back(row[static_cast<size_t>(ce)]);
    y.push_back(zeroIsGap && v <= 0.0 ? std::numeric_limits<double>::quiet_NaN() : v);
  }
  return true;
}

bool figurePlots(const ExperimentResults& results, const Figure& figure,
                 std::vector<views::Plot>& panels, std::string& error) {
  panels.clear();
  const Group* g = findGroup(results.spec, figure.group);
  if (!g) {
    error = results.spec.source + ": figure " + figure.name + ": no group \"" + figure.group + "\"";
    return false;
  }
  if (figure.kind == "curve") return curvePlots(results, figure, *g, panels, error);
  if (figure.kind == "level") return levelPlot(results, figure, *g, panels, error);
  if (figure.kind == "bars") return barPlot(results, figure, *g, panels, error);
  error =
      results.spec.source + ": figure " + figure.name + ": unknown kind \"" + figure.kind + "\"";
  return false;
}

bool renderPanels(const std::vector<views::Plot>& panels, int panelWidth, int panelHeight,
                  const std::string& path, std::string& error) {
  int n = static_cast<int>(std::max<size_t>(1, panels.size()));
  int w = panelWidth * n, h = panelHeight;
  views::Offscreen screen;
  if (!screen.init(w, h, error)) return false;
  views::ViewStyle style;
  engine::DrawList list;
  for (size_t i = 0; i < panels.size(); ++i) {
    double x0 = static_cast<double>(panelWidth) * static_cast<double>(i);
    views::drawPlot(panels[i], engine::Vec2(x0, 0), engine::Vec2(x0 + panelWidth, h), style, list);
  }
  engine::Camera camera(engine::Vec2::Zero(), 1.0, w, h);
  return screen.renderPng(list, camera, style.background, path, error);
}

bool renderFigures(const ExperimentResults& results, int panelWidth, int panelHeight,
                   const std::string& outDir, std::vector<FigureFile>& files, std::string& error) {
  files.clear();
  if (results.spec.figures.empty()) return true;
  fs::path dir = fs::path(outDir) / "figures";
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) {
    error = dir.string() + ": cannot create folder (" + ec.message() + ")";
    return false;
  }
  for (const Figure& f : results.spec.figures) {
    std::vector<views::Plot> panels;
    if (!figurePlots(results, f, panels, error)) return false;
    std::string file = f.name + ".png";
    if (!renderPanels(panels, panelWidth, panelHeight, (dir / file).string(), error)) return false;
    files.push_back({f.name, "figures/" + file});
  }
  return true;
}

}  // namespace lab::experiment
