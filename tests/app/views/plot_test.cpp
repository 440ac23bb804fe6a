// Learning curves: reading run folders (eval.csv, eval_summary.csv, run-*/eval.csv), errors
// naming the file and line, and the axis ranges of the plot.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "app/lab/training.h"
#include "app/lab/views/plot_data.h"
#include "app/lab/views/plot_view.h"
#include "rlpr_paths.h"

namespace fs = std::filesystem;

namespace lab::views {
namespace {

// A fresh folder under the build tree for one test.
fs::path testDir(const std::string& name) {
  fs::path d = fs::path(RLPR_BINARY_DIR) / "test-output" / "views" / "plot" / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

// A run folder's config.json of representation repr and method.
std::string runConfig(const std::string& repr, const std::string& method) {
  TrainConfig c;
  std::string error;
  EXPECT_TRUE(setConfigValue(c, "repr", repr, error)) << error;
  EXPECT_TRUE(setConfigValue(c, "method", method, error)) << error;
  return runConfigJson(c, "0");
}

const char* kEvalHeader = "episode,success_rate,collision_rate,mean_steps,mean_return,states_seen\n";

TEST(PlotData, ReadsOneRunsEvalCsvWithItsConfigLabel) {
  fs::path d = testDir("one");
  write(d / "eval.csv", std::string(kEvalHeader) +
                            "0,0,1,0,-100,3\n500,0.5,0.25,120,-10,40\n1000,0.9,0.1,80,60,55\n");
  write(d / "config.json", runConfig("le-rlpr", "auto"));
  Series s;
  std::string error;
  ASSERT_TRUE(loadRunSeries(d.string(), PlotMetric::kSuccess, s, error)) << error;
  EXPECT_EQ(s.label, "le-rlpr, tstc");
  EXPECT_EQ(s.x, (std::vector<double>{0, 500, 1000}));
  EXPECT_EQ(s.y, (std::vector<double>{0, 0.5, 0.9}));
  EXPECT_TRUE(s.lo.empty());  // one run: no band
  ASSERT_TRUE(loadRunSeries(d.string(), PlotMetric::kReturn, s, error)) << error;
  EXPECT_EQ(s.y, (std::vector<double>{-100, -10, 60}));
}

TEST(PlotData, SummaryGivesMeanAndSdBandClampedForRates) {
  fs::path d = testDir("summary");
  write(d / "eval_summary.csv",
        "episode,runs,success_mean,success_sd,success_min,success_max,collision_mean,"
        "collision_sd,steps_mean,steps_sd,states_mean\n"
        "0,3,0.05,0.1,0,0.2,0.9,0.05,0,0,3\n"
        "500,3,0.95,0.1,0.8,1,0.02,0.01,90,12,300\n");
  Series s;
  std::string error;
  ASSERT_TRUE(loadRunSeries(d.string(), PlotMetric::kSuccess, s, error)) << error;
  EXPECT_EQ(s.runs, 3);
  EXPECT_EQ(s.label, "summary (3 runs)");  // no config.json: the folder name
  EXPECT_EQ(s.y, (std::vector<double>{0.05, 0.95}));
  EXPECT_DOUBLE_EQ(s.lo[0], 0.0);  // 0.05 - 0.1 clamped
  EXPECT_DOUBLE_EQ(s.hi[1], 1.0);  // 0.95 + 0.1 clamped
  ASSERT_TRUE(loadRunSeries(d.string(), PlotMetric::kSteps, s, error)) << error;
  EXPECT_DOUBLE_EQ(s.lo[1], 78.0);
  EXPECT_DOUBLE_EQ(s.hi[1], 102.0);
  // The summary has no return column and there are no run folders to compute it from.
  EXPECT_FALSE(loadRunSeries(d.string(), PlotMetric::kReturn, s, error));
  EXPECT_EQ(error, (d / "eval_summary.csv").string() +
                       ": holds no 'mean_return' summary and the folder has no run-*/eval.csv to "
                       "compute it from");
}

TEST(PlotData, RunFoldersAreAveragedWhenTheSummaryLacksTheMetric) {
  fs::path d = testDir("runs");
  write(d / "run-0" / "eval.csv", std::string(kEvalHeader) + "0,0,1,0,-100,3\n10,1,0,50,100,9\n");
  write(d / "run-1" / "eval.csv", std::string(kEvalHeader) + "0,0,1,0,-60,3\n10,0,1,0,-100,9\n");
  write(d / "run-0" / "config.json", runConfig("metric", "auto"));
  Series s;
  std::string error;
  ASSERT_TRUE(loadRunSeries(d.string(), PlotMetric::kReturn, s, error)) << error;
  EXPECT_EQ(s.label, "metric, tiles (2 runs)");  // "auto" resolved
  EXPECT_EQ(s.y, (std::vector<double>{-80, 0}));
  // Sample sd of {-100, -60} is 28.28…
  EXPECT_NEAR(s.hi[0] - s.y[0], std::sqrt(800.0), 1e-9);
}

// Missing values (empty cells: no successful test episode) are gaps in the curve (NaN), and a
// mean over runs takes the runs that have the value.
TEST(PlotData, MissingStepsAreLeftOutOfTheCurve) {
  const std::string header =
      "episode,success_rate,collision_rate,mean_steps,mean_return,states_seen,path_ratio,"
      "successes,starts\n";
  fs::path d = testDir("missing");
  write(d / "eval.csv", header + "0,0,1,,-100,3,,0,10\n500,0.5,0.2,120,-10,40,1.4,5,10\n");
  Series s;
  std::string error;
  ASSERT_TRUE(loadRunSeries(d.string(), PlotMetric::kSteps, s, error)) << error;
  EXPECT_EQ(s.x, (std::vector<double>{0, 500}));
  ASSERT_EQ(s.y.size(), 2u);
  EXPECT_TRUE(std::isnan(s.y[0]));
  EXPECT_EQ(s.y[1], 120);
  ASSERT_TRUE(loadRunSeries(d.string(), PlotMetric::kSuccess, s, error)) << error;
  EXPECT_EQ(s.x, (std::vector<double>{0, 500}));
  fs::path runs = testDir("missing-runs");
  write(runs / "run-0" / "eval.csv", header + "0,0,1,,-100,3,,0,10\n10,1,0,50,100,9,1.2,10,10\n");
  write(runs / "run-1" / "eval.csv", header + "0,0,1,,-60,3,,0,10\n10,0.1,0,70,-80,9,1.3,1,10\n");
  ASSERT_TRUE(loadRunSeries(runs.string(), PlotMetric::kSteps, s, error)) << error;
  EXPECT_EQ(s.x, (std::vector<double>{0, 10}));
  EXPECT_TRUE(std::isnan(s.y[0]) && std::isnan(s.lo[0]) && std::isnan(s.hi[0]));
  EXPECT_EQ(s.y[1], 60);
  fs::path summary = testDir("missing-summary");
  write(summary / "eval_summary.csv",
        "episode,runs,success_mean,success_sd,success_min,success_max,collision_mean,"
        "collision_sd,steps_mean,steps_sd,states_mean,path_ratio_mean,path_ratio_sd,steps_runs,"
        "path_ratio_runs\n"
        "0,2,0,0,0,0,1,0,,,3,,,0,0\n10,2,0.5,0.3,0.1,1,0,0,60,14,9,1.25,0.07,2,2\n");
  ASSERT_TRUE(loadRunSeries(summary.string(), PlotMetric::kSteps, s, error)) << error;
  EXPECT_EQ(s.x, (std::vector<double>{0, 10}));
  EXPECT_TRUE(std::isnan(s.y[0]));
  EXPECT_EQ(s.y[1], 60);
  // Only missing values: an error, not a curve at zero.
  write(d / "eval.csv", header + "0,0,1,,-100,3,,0,10\n");
  EXPECT_FALSE(loadRunSeries(d.string(), PlotMetric::kSteps, s, error));
  EXPECT_EQ(error, d.string() + ": the evaluation table has no rows with a mean_steps value");
}

TEST(PlotData, ErrorsNameTheFileAndLine) {
  fs::path d = testDir("broken");
  write(d / "eval.csv", std::string(kEvalHeader) + "0,0,1,0,-100,3\n10,abc,0,50,100,9\n");
  Series s;
  std::string error;
  EXPECT_FALSE(loadRunSeries(d.string(), PlotMetric::kSuccess, s, error));
  EXPECT_EQ(error, (d / "eval.csv").string() + ":3: 'abc' is not a number");
  write(d / "eval.csv", std::string(kEvalHeader) + "0,0,1\n");
  EXPECT_FALSE(loadRunSeries(d.string(), PlotMetric::kSuccess, s, error));
  EXPECT_EQ(error, (d / "eval.csv").string() + ":2: expected 6 values, got 3");
  fs::path empty = testDir("empty");
  EXPECT_FALSE(loadRunSeries(empty.string(), PlotMetric::kSuccess, s, error));
  EXPECT_EQ(error, empty.string() +
                       ": no eval.csv, eval_summary.csv or run-*/eval.csv (not a run folder)");
  EXPECT_FALSE(loadRunSeries((d / "nope").string(), PlotMetric::kSuccess, s, error));
  EXPECT_EQ(error, (d / "nope").string() + ": not a run folder (no such directory)");
}

TEST(PlotData, EqualLabelsGetTheFolderNames) {
  fs::path a = testDir("seed-a"), b = testDir("seed-b");
  for (const fs::path& d : {a, b}) {
    write(d / "eval.csv", std::string(kEvalHeader) + "0,0,1,0,-100,3\n");
    write(d / "config.json", runConfig("le-rlpr", "plain"));
  }
  Plot plot;
  std::string error;
  ASSERT_TRUE(loadRunPlot({a.string(), b.string()}, PlotMetric::kCollision, plot, error));
  ASSERT_EQ(plot.series.size(), 2u);
  EXPECT_EQ(plot.series[0].label, "le-rlpr, plain [seed-a]");
  EXPECT_EQ(plot.series[1].label, "le-rlpr, plain [seed-b]");
  EXPECT_EQ(plot.title, "Greedy collision rate");
  EXPECT_TRUE(plot.unitRange);
}

TEST(PlotAxes, RatesSpanZeroToOne) {
  Plot plot;
  plot.unitRange = true;
  plot.series.push_back(Series{"a", {0, 500, 20000}, {0.1, 0.4, 0.55}, {}, {}, 1});
  PlotAxes ax = plotAxes(plot);
  EXPECT_EQ(ax.xMin, 0.0);
  EXPECT_EQ(ax.xMax, 20000.0);
  EXPECT_EQ(ax.yMin, 0.0);
  EXPECT_EQ(ax.yMax, 1.0);
  ASSERT_EQ(ax.yTicks.size(), 6u);
  for (size_t i = 0; i < 6; ++i) EXPECT_NEAR(ax.yTicks[i], 0.2 * static_cast<double>(i), 1e-12);
  EXPECT_EQ(ax.xTicks.front(), 0.0);
  EXPECT_EQ(ax.xTicks.back(), 20000.0);
}

TEST(PlotAxes, CountsStartAtZeroAndEndOnATickIncludingTheBand) {
  Plot plot;
  plot.series.push_back(Series{"a", {100, 200}, {37, 300}, {30, 280}, {44, 412}, 2});
  PlotAxes ax = plotAxes(plot);
  EXPECT_EQ(ax.xMin, 100.0);
  EXPECT_EQ(ax.xMax, 200.0);
  EXPECT_EQ(ax.yMin, 0.0);
  EXPECT_EQ(ax.yMax, 500.0);  // band top 412, step 100
  // Returns below zero: the range reaches down to whole ticks.
  plot.series[0] = Series{"r", {0, 10}, {-100, 63}, {}, {}, 1};
  ax = plotAxes(plot);
  EXPECT_EQ(ax.yMin, -100.0);
  EXPECT_EQ(ax.yMax, 100.0);
}

}  // namespace
}  // namespace lab::views
