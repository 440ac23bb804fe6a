// Experiment reports on a tiny hand-made folder (tests/app/data/experiment_tiny: 2 maps x 2
// methods x 3 seeds of training cells with hand-chosen measures, and a census group): reading
// measures.json, verdicts (holds / does not hold / inconclusive, for_each, all / any, missing
// cells), the table lines, the claim lines, placeholders and the figures' data.
#include "app/lab/experiment/report.h"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>

#include "app/lab/experiment/figures.h"
#include "app/lab/experiment/placeholders.h"
#include "app/lab/experiment/suite_report.h"
#include "app/lab/views/view_common.h"
#include "rlpr_paths.h"

namespace fs = std::filesystem;

namespace lab::experiment {
namespace {

Level level(const std::string& name, const std::string& label = "",
            std::optional<double> value = std::nullopt) {
  Level l;
  l.name = name;
  l.label = label;
  l.value = value;
  return l;
}

Selector sel(const std::string& group, std::map<std::string, std::string> levels = {}) {
  return Selector{group, std::move(levels)};
}

Check check(Statistic s, const std::string& measure, Selector a, Selector b, Rule holds, Rule fails,
            bool lower = true) {
  Check c;
  c.statistic = s;
  c.measure = measure;
  c.a = std::move(a);
  c.b = std::move(b);
  c.holdsIf = holds;
  c.failsIf = fails;
  c.lowerIsBetter = lower;
  c.where = "claims[0].checks[0]";
  return c;
}

constexpr Rule::Kind kAbove = Rule::Kind::kLowerAbove;
constexpr Rule::Kind kBelow = Rule::Kind::kUpperBelow;

// The experiment behind the fixture, as parseSpec would give it.
Spec tinySpec() {
  Spec s;
  s.source = "experiments/tiny.json";
  s.name = "tiny";
  s.title = "a tiny experiment";
  s.claim = "le-RLPR learns sooner";
  s.book = "§7.2";
  s.seeds = 3;
  Group learn;
  learn.name = "learn";
  learn.axes = {Axis{"map", {level("office", "", 1.0), level("real-office", "real office", 2.0)}},
                Axis{"method", {level("tstc", "le-RLPR + TSTC"), level("metric", "metric")}}};
  Group census;
  census.name = "census";
  census.kind = CellKind::kCensus;
  s.groups = {learn, census};
  Claim c1;
  c1.name = "claim1";
  c1.text = "TSTC reaches 80 % sooner than the metric baseline";
  c1.forEach = "map";
  c1.checks = {check(Statistic::kProbabilityOfImprovement, "episodes_to_80_sustained",
                     sel("learn", {{"method", "tstc"}}), sel("learn", {{"method", "metric"}}),
                     {kAbove, 0.5}, {kBelow, 0.5})};
  Claim c2;
  c2.name = "claim2";
  c2.text = "TSTC succeeds on both maps";
  c2.checks = {check(Statistic::kIqm, "final_success", sel("learn", {{"method", "tstc"}}), {},
                     {kAbove, 0.8}, {kBelow, 0.8})};
  Claim c3;
  c3.name = "claim3";
  c3.text = "the metric baseline succeeds more often";
  c3.checks = {check(Statistic::kIqmDifference, "final_success",
                     sel("learn", {{"method", "metric"}}), sel("learn", {{"method", "tstc"}}),
                     {kAbove, 0.0}, {kBelow, 0.0})};
  s.claims = {c1, c2, c3};
  Figure curves;
  curves.name = "curves";
  curves.kind = "curve";
  curves.group = "learn";
  curves.panels = "map";
  curves.series = "method";
  curves.metric = "success";
  Figure lv;
  lv.name = "by-map";
  lv.kind = "level";
  lv.group = "learn";
  lv.x = "map";
  lv.series = "method";
  lv.measure = "final_success";
  Figure bars;
  bars.name = "distinct";
  bars.kind = "bars";
  bars.group = "learn";
  bars.series = "method";
  bars.measure = "distinct_observations";
  s.figures = {curves, lv, bars};
  s.discussion = {
      "TSTC ends at {{iqm learn/office/tstc final_success}} on the office "
      "({{n learn/office/tstc}} seeds); claim1 {{verdict claim1}}."};
  return s;
}

// The cells of the fixture, as cells.json lists them.
std::vector<Cell> tinyCells() {
  std::vector<Cell> cells;
  for (const char* map : {"office", "real-office"})
    for (const char* method : {"tstc", "metric"})
      for (int seed = 1; seed <= 3; ++seed) {
        Cell c;
        c.experiment = "tiny";
        c.group = "learn";
        c.levels = {{"map", map}, {"method", method}};
        c.seed = static_cast<uint64_t>(seed);
        c.key = std::string("learn-") + map + "-" + method + "-" + std::to_string(seed);
        cells.push_back(c);
      }
  for (int seed = 1; seed <= 2; ++seed) {
    Cell c;
    c.experiment = "tiny";
    c.group = "census";
    c.kind = CellKind::kCensus;
    c.seed = static_cast<uint64_t>(seed);
    c.key = "census-" + std::to_string(seed);
    cells.push_back(c);
  }
  return cells;
}

// A copy of the fixture under the build tree, cells finishing 100 s apart from a fixed time.
fs::path tinyFolder(const std::string& name) {
  fs::path d = fs::path(RLPR_BINARY_DIR) / "test-output" / "report" / name;
  fs::remove_all(d);
  fs::create_directories(d);
  fs::copy(fs::path(RLPR_SOURCE_DIR) / "tests/app/data/experiment_tiny", d,
           fs::copy_options::recursive);
  auto t0 = fs::file_time_type::clock::now() - std::chrono::hours(24);
  int i = 0;
  for (const Cell& c : tinyCells()) {
    fs::path m = d / "cells" / c.key / "measures.json";
    fs::last_write_time(m, t0 + std::chrono::seconds(100 * i++));
  }
  return d;
}

ExperimentResults load(const fs::path& dir, const Spec& spec = tinySpec()) {
  ExperimentResults r;
  std::string error;
  EXPECT_TRUE(loadResults(spec, tinyCells(), dir.string(), r, error)) << error;
  return r;
}

TEST(Results, ReadsEveryConditionAndCountsCellsAndTime) {
  ExperimentResults r = load(tinyFolder("read"));
  ASSERT_EQ(r.conditions.size(), 5u);  // 2 x 2 train conditions and the census
  EXPECT_EQ(r.conditions[1].name(), "learn/office/metric");
  EXPECT_EQ(r.conditions[4].name(), "census");
  EXPECT_EQ(r.cellsDone, 14);
  EXPECT_EQ(r.cellsTotal, 14);
  EXPECT_DOUBLE_EQ(r.cpuSeconds, 330 + 630 + 480 + 780 + 7);
  // The first cell started 105 s (progress.json) before it finished; the last finished 1300 s
  // after the first; the census cells have no progress.json: their cpu_seconds is the span.
  EXPECT_NEAR(r.wallSeconds, 1300 + 105, 1.0);
  const SeedResult& s = r.conditions[3].seeds[1];  // real-office, metric, seed 2
  EXPECT_EQ(s.measures.at("episodes_to_80_sustained").kind, stats::Value::Kind::kCensored);
  EXPECT_EQ(s.measures.at("episodes_to_80_sustained").x, 5000.0);
  EXPECT_FALSE(s.measures.at("final_path_ratio").used());
}

TEST(Results, AnAbsentCellFolderIsAnUnfinishedCell) {
  fs::path d = tinyFolder("missing");
  fs::remove_all(d / "cells" / "learn-office-metric-2");
  ExperimentResults r = load(d);
  EXPECT_EQ(r.cellsDone, 13);
  EXPECT_EQ(r.conditions[1].missing(), 1);
  ClaimOutcome co;
  std::string error;
  ASSERT_TRUE(decideClaim(r, r.spec.claims[0], co, error)) << error;
  EXPECT_EQ(co.checks[0].outcome, Outcome::kInconclusive);
  EXPECT_EQ(co.checks[0].reason, "missing 1 cell");
  EXPECT_EQ(co.checks[0].estimate.b.used, 2);  // computed from what is there
}

TEST(Results, MeasuresErrorsNameTheFileAndMeasure) {
  std::map<std::string, stats::Value> m;
  std::string error;
  EXPECT_FALSE(parseMeasures(R"({"final_success": "high"})", "x/measures.json", m, error));
  EXPECT_EQ(error,
            "x/measures.json: final_success: expected a number, null or "
            "{\"censored_above\": B}, got \"high\"");
  EXPECT_FALSE(parseMeasures("[1]", "x/measures.json", m, error));
  EXPECT_EQ(error, "x/measures.json: not a JSON object");
  ASSERT_TRUE(parseMeasures(R"({"a": 1, "b": null, "c": {"censored_above": 7}})", "m", m, error));
  EXPECT_TRUE(m["c"].censored());
  // A finished cell without a measure the report needs.
  fs::path d = tinyFolder("lacking");
  std::ofstream(d / "cells" / "census-2" / "measures.json") << R"({"poses": 1000})";
  ExperimentResults r = load(d);
  std::string table;
  EXPECT_FALSE(groupTable(r, r.spec.groups[1], table, error));
  EXPECT_EQ(error, (d / "cells" / "census-2" / "measures.json").string() +
                       ": no measure \"distinct\" (census, seed 2)");
}

TEST(Verdict, RulesRespectTheBoundOfACensoredStatistic) {
  stats::Estimate e;
  e.defined = true;
  e.value = 0.7;
  e.lo = 0.6;
  e.hi = 0.8;
  EXPECT_TRUE(meetsRule(e, {kAbove, 0.5}));
  EXPECT_FALSE(meetsRule(e, {kAbove, 0.6}));  // strictly above
  EXPECT_TRUE(meetsRule(e, {kBelow, 0.9}));
  e.bound = stats::Bound::kLower;  // the true values are higher still
  EXPECT_TRUE(meetsRule(e, {kAbove, 0.5}));
  EXPECT_FALSE(meetsRule(e, {kBelow, 0.9}));
  e.bound = stats::Bound::kUpper;
  EXPECT_FALSE(meetsRule(e, {kAbove, 0.5}));
  EXPECT_TRUE(meetsRule(e, {kBelow, 0.9}));
  e.bound = stats::Bound::kUnknown;
  EXPECT_FALSE(meetsRule(e, {kAbove, 0.5}));
  EXPECT_FALSE(meetsRule(e, {kBelow, 0.9}));
  e.bound = stats::Bound::kExact;
  e.defined = false;
  EXPECT_FALSE(meetsRule(e, {kAbove, 0.5}));
}

TEST(Verdict, CombineAllAndAny) {
  using O = Outcome;
  EXPECT_EQ(combineOutcomes({O::kHolds, O::kHolds}, true), O::kHolds);
  EXPECT_EQ(combineOutcomes({O::kHolds, O::kInconclusive}, true), O::kInconclusive);
  EXPECT_EQ(combineOutcomes({O::kHolds, O::kFails, O::kInconclusive}, true), O::kFails);
  EXPECT_EQ(combineOutcomes({O::kFails, O::kInconclusive}, false), O::kInconclusive);
  EXPECT_EQ(combineOutcomes({O::kFails, O::kHolds}, false), O::kHolds);
  EXPECT_EQ(combineOutcomes({O::kFails, O::kFails}, false), O::kFails);
  EXPECT_EQ(combineOutcomes({}, true), O::kInconclusive);
}

TEST(Verdict, ForEachDecidesEveryLevelAndAllCombinesThem) {
  ExperimentResults r = load(tinyFolder("foreach"));
  ClaimOutcome co;
  std::string error;
  ASSERT_TRUE(decideClaim(r, r.spec.claims[0], co, error)) << error;
  ASSERT_EQ(co.checks.size(), 2u);
  // Office: every TSTC seed reaches 80 % before every metric seed: P = 1, interval [1, 1].
  EXPECT_EQ(co.checks[0].level, "office");
  EXPECT_DOUBLE_EQ(co.checks[0].estimate.value, 1.0);
  EXPECT_DOUBLE_EQ(co.checks[0].estimate.lo, 1.0);
  EXPECT_EQ(co.checks[0].outcome, Outcome::kHolds);
  EXPECT_EQ(co.checks[0].reason, "lower end 1.00 > 0.5");
  // Real office: TSTC 2000 2500 >5000 against metric 2200 >5000 >5000; pairs
  // 1 1 1 / 0 1 1 / 0 ½ ½ -> 6 / 9, and the interval reaches below 0.5.
  EXPECT_EQ(co.checks[1].level, "real-office");
  EXPECT_DOUBLE_EQ(co.checks[1].estimate.value, 6.0 / 9.0);
  EXPECT_EQ(co.checks[1].estimate.bound, stats::Bound::kExact);  // same budget: exact
  EXPECT_LT(co.checks[1].estimate.lo, 0.5);
  EXPECT_EQ(co.checks[1].outcome, Outcome::kInconclusive);
  EXPECT_EQ(co.outcome, Outcome::kInconclusive);
  // With combine any the office decides.
  Claim any = r.spec.claims[0];
  any.combineAll = false;
  ASSERT_TRUE(decideClaim(r, any, co, error));
  EXPECT_EQ(co.outcome, Outcome::kHolds);
}

TEST(Verdict, IqmHoldsAndDifferenceFails) {
  ExperimentResults r = load(tinyFolder("iqm"));
  ClaimOutcome co;
  std::string error;
  // TSTC's final success over both maps: .7 .85 .9 .93 .95 .97 -> (.425 + .9 + .93 + .475) / 3.
  ASSERT_TRUE(decideClaim(r, r.spec.claims[1], co, error)) << error;
  EXPECT_NEAR(co.checks[0].estimate.value, 0.91, 1e-12);
  EXPECT_GT(co.checks[0].estimate.lo, 0.8);
  EXPECT_EQ(co.outcome, Outcome::kHolds);
  // metric - TSTC on final success is clearly negative: fails_if upper end < 0 is met.
  ASSERT_TRUE(decideClaim(r, r.spec.claims[2], co, error)) << error;
  EXPECT_LT(co.checks[0].estimate.hi, 0.0);
  EXPECT_EQ(co.outcome, Outcome::kFails);
}

TEST(Verdict, SelectorErrorsNameTheCheck) {
  ExperimentResults r = load(tinyFolder("selector"));
  Claim c = r.spec.claims[1];
  c.checks[0].a.levels["method"] = "tsc";
  ClaimOutcome co;
  std::string error;
  EXPECT_FALSE(decideClaim(r, c, co, error));
  EXPECT_EQ(error, "claims[0].checks[0].a: no level \"tsc\" on axis method of group learn");
  c = r.spec.claims[0];
  c.forEach = "noise";
  EXPECT_FALSE(decideClaim(r, c, co, error));
  EXPECT_EQ(error, "claims[0].checks[0].a: group learn has no axis \"noise\" (for_each)");
}

TEST(Report, TableLinesAreIqmWithIntervalsCensoringAndCounts) {
  ExperimentResults r = load(tinyFolder("table"));
  std::string table, error;
  ASSERT_TRUE(groupTable(r, r.spec.groups[0], table, error)) << error;
  std::vector<std::string> lines;
  std::stringstream ss(table);
  for (std::string l; std::getline(ss, l);) lines.push_back(l);
  ASSERT_EQ(lines.size(), 6u);
  EXPECT_EQ(lines[0],
            "| condition | seeds | final success | collisions | episodes to 80 % sustained | "
            "mean success | path ratio | distinct observations |");
  // Three seeds: the interval is [min, max] (all three resampled equal has probability 1/27,
  // more than 2.5 %); the IQM weights the middle value 1 and the outer ones 1/4 each.
  EXPECT_EQ(lines[2],
            "| office · le-RLPR + TSTC | 3 | 0.950 [0.930, 0.970] | 0.020 [0.010, 0.030] | "
            "1200 [1000, 1400] | 0.600 [0.550, 0.650] | 1.25 [1.20, 1.30] (285 episodes) | "
            "310 [300, 320] |");
  // (0.25 * 3000 + 3500 + 0.25 * 5000) / 1.5 with the censored budget weighted: a lower bound.
  EXPECT_EQ(lines[3],
            "| office · metric | 3 | 0.775 [0.600, 0.850] | 0.065 [0.050, 0.100] | "
            "≥ 3667 [3000, 5000]; 1 of 3 > 5000 | 0.333 [0.200, 0.400] | 1.15 [1.10, 1.20] "
            "(225 episodes) | 5000 [4800, 5200] |");
  // One seed without a successful episode: its path ratio is left out and counted.
  EXPECT_EQ(lines[5],
            "| real office · metric | 3 | 0.470 [0.000, 0.820] | 0.367 [0.100, 0.900] | "
            "≥ 4533 [2200, 5000]; 2 of 3 > 5000 | 0.242 [0.000, 0.450] | 1.27 [1.25, 1.30] "
            "(n = 2) (132 episodes) | 6100 [6000, 6200] |");
}

TEST(Report, ClaimLineNamesTheNumbersThatDecided) {
  ExperimentResults r = load(tinyFolder("claim"));
  std::string section, error;
  Verdict v;
  ASSERT_TRUE(claimSection(r, r.spec.claims[1], section, v, error)) << error;
  EXPECT_EQ(v.outcome, Outcome::kHolds);
  EXPECT_EQ(v.line.rfind("claim2: holds (check 1: 0.910 [", 0), 0u) << v.line;
  EXPECT_NE(section.find("\n" + v.line + "\n"), std::string::npos);
  EXPECT_NE(section.find("1. IQM of final_success over learn, method = tstc (pooled over every "
                         "map); holds if the interval's lower end > 0.8, does not hold if its "
                         "upper end < 0.8.\n"),
            std::string::npos)
      << section;
  ASSERT_TRUE(claimSection(r, r.spec.claims[0], section, v, error)) << error;
  EXPECT_NE(section.find("Rule: the claim holds if every check holds for every map; it does not "
                         "hold if any check fails for some map.\n"),
            std::string::npos)
      << section;
  EXPECT_EQ(v.outcome, Outcome::kInconclusive);
  // Only the level that did not hold is named.
  EXPECT_EQ(v.line.rfind("claim1: inconclusive (check 1 real-office: 0.667 [", 0), 0u) << v.line;
  EXPECT_EQ(v.line.find("check 1 office"), std::string::npos);
}

TEST(Report, WholeReportHasHeaderVerdictsAndDiscussion) {
  fs::path d = tinyFolder("whole");
  ExperimentResults r = load(d);
  RunInfo info{"0.9.0", 3, false, "rlpr-lab experiment run tiny --seeds 3"};
  ExperimentReport rep;
  std::string error;
  ASSERT_TRUE(composeReport(r, info, {{"curves", "figures/curves.png"}}, rep, error)) << error;
  const std::string& md = rep.markdown;
  for (const char* s :
       {"# tiny: a tiny experiment\n", "| program | rlpr-lab 0.9.0 |\n",
        "| cells | 14 of 14 done |\n", "| CPU time | 37.1 min (sum over the cells) |",
        "| reproduce | `rlpr-lab experiment run tiny --seeds 3` |",
        "- `claim1: inconclusive`\n- `claim2: holds`\n- `claim3: does not hold`\n",
        "![curves](figures/curves.png)",
        "TSTC ends at 0.950 on the office (3 seeds); claim1 inconclusive.\n"})
    EXPECT_NE(md.find(s), std::string::npos) << s << "\n---\n" << md;
  ASSERT_EQ(rep.verdicts.size(), 3u);
  EXPECT_EQ(rep.verdicts[2].outcome, Outcome::kFails);
}

TEST(Placeholders, FillFromTheDataAndRefuseUnknownOnes) {
  ExperimentResults r = load(tinyFolder("placeholders"));
  std::map<std::string, Outcome> verdicts = {{"claim2", Outcome::kHolds}};
  std::string out, error;
  auto fill = [&](const std::string& text) {
    out.clear();
    return fillPlaceholders(r, verdicts, text, "discussion[0]", out, error);
  };
  ASSERT_TRUE(fill("{{iqm learn/office/tstc final_success}}")) << error;
  EXPECT_EQ(out, "0.950");
  ASSERT_TRUE(fill("a {{iqm learn/office/metric episodes_to_80_sustained}} b")) << error;
  EXPECT_EQ(out, "a ≥ 3667 b");
  ASSERT_TRUE(fill("{{ci learn/office/tstc final_success}}")) << error;
  EXPECT_EQ(out, "0.950 [0.930, 0.970]");
  ASSERT_TRUE(fill("{{poi learn/office/tstc learn/office/metric episodes_to_80_sustained}}"));
  EXPECT_EQ(out, "1.00 [1.00, 1.00]");
  // The spanned map axis pairs office with office: the claim's real-office value comes out.
  ASSERT_TRUE(
      fill("{{poi learn/real-office/tstc learn/real-office/metric "
           "episodes_to_80_sustained}}"));
  EXPECT_EQ(out.rfind("0.667 [", 0), 0u) << out;
  ASSERT_TRUE(fill("{{n learn/*/tstc}} {{n census}} {{verdict claim2}}")) << error;
  EXPECT_EQ(out, "6 2 holds");
  ASSERT_TRUE(fill("{{diff learn/*/tstc learn/*/metric final_success}}")) << error;
  EXPECT_EQ(out.rfind("0.", 0), 0u) << out;

  EXPECT_FALSE(fill("x {{median learn final_success}}"));
  EXPECT_EQ(error,
            "discussion[0]: {{median learn final_success}}: unknown placeholder (known: "
            "iqm, ci, diff, ratio, poi, n, verdict)");
  EXPECT_FALSE(fill("{{iqm learn/office/tsc final_success}}"));
  EXPECT_EQ(error,
            "discussion[0]: {{iqm learn/office/tsc final_success}}: no level \"tsc\" on "
            "axis method of group learn");
  EXPECT_FALSE(fill("{{iqm learn final_success extra}}"));
  EXPECT_EQ(error,
            "discussion[0]: {{iqm learn final_success extra}}: expected {{iqm CONDITION "
            "MEASURE}}");
  EXPECT_FALSE(fill("{{poi learn/*/tstc learn/*/metric distinct_observations}}"));
  EXPECT_EQ(error,
            "discussion[0]: {{poi learn/*/tstc learn/*/metric distinct_observations}}: "
            "say whether lower or higher distinct_observations is better: {{poi A B "
            "distinct_observations lower|higher}}");
  EXPECT_FALSE(fill("{{verdict claim9}}"));
  // No value is shown as such: a condition with no finished cell (a suite still running) or a
  // measure no seed has (no path ratio without a success).
  fs::path d = tinyFolder("placeholders-unfinished");
  for (int seed = 1; seed <= 3; ++seed)
    fs::remove_all(d / "cells" / ("learn-office-tstc-" + std::to_string(seed)));
  ExperimentResults unfinished = load(d);
  out.clear();
  ASSERT_TRUE(fillPlaceholders(unfinished, verdicts, "{{iqm learn/office/tstc final_success}}",
                               "discussion[0]", out, error))
      << error;
  EXPECT_EQ(out, "– (no finished cell yet)");
  out.clear();
  ASSERT_TRUE(fillPlaceholders(unfinished, verdicts,
                               "{{diff learn/office/tstc learn/office/metric final_success}}",
                               "discussion[0]", out, error))
      << error;
  EXPECT_EQ(out.rfind("– (", 0), 0u) << out;
  EXPECT_FALSE(fill("{{iqm learn final_success"));
  EXPECT_EQ(error, "discussion[0]: \"{{\" without \"}}\"");
}

TEST(Figures, CurvePanelsAreMeansOverSeedsWithBands) {
  ExperimentResults r = load(tinyFolder("curves"));
  std::vector<views::Plot> panels;
  std::string error;
  ASSERT_TRUE(figurePlots(r, r.spec.figures[0], panels, error)) << error;
  ASSERT_EQ(panels.size(), 2u);
  EXPECT_EQ(panels[1].title, "real office");
  ASSERT_EQ(panels[0].series.size(), 2u);
  const views::Series& s = panels[0].series[0];
  EXPECT_EQ(s.label, "le-RLPR + TSTC (3 seeds)");
  EXPECT_EQ(s.x, (std::vector<double>{0, 1000, 2000, 3000}));
  EXPECT_NEAR(s.y[3], (0.95 + 0.97 + 0.93) / 3.0, 1e-9);  // the last evaluation
  EXPECT_LE(s.lo[3], s.y[3]);
  EXPECT_GE(s.hi[3], s.y[3]);
  EXPECT_GE(s.lo[3], 0.93);
  EXPECT_LE(s.hi[3], 0.97 + 1e-12);
  EXPECT_TRUE(panels[0].unitRange);
}

TEST(Figures, LevelAndBarPlotsShowIqmsWithIntervals) {
  ExperimentResults r = load(tinyFolder("levelbars"));
  std::vector<views::Plot> panels;
  std::string error;
  ASSERT_TRUE(figurePlots(r, r.spec.figures[1], panels, error)) << error;
  ASSERT_EQ(panels.size(), 1u);
  const views::Series& s = panels[0].series[0];
  EXPECT_EQ(s.style, views::SeriesStyle::kPoints);
  EXPECT_EQ(s.x, (std::vector<double>{1.0, 2.0}));  // the levels' values
  EXPECT_NEAR(s.y[0], 0.95, 1e-12);
  ASSERT_TRUE(figurePlots(r, r.spec.figures[2], panels, error)) << error;
  EXPECT_EQ(panels[0].categories, (std::vector<std::string>{"office", "real office"}));
  ASSERT_EQ(panels[0].series.size(), 2u);
  EXPECT_EQ(panels[0].series[1].label, "metric");
  EXPECT_NEAR(panels[0].series[1].y[1], 6100.0, 1e-9);
  Figure bad = r.spec.figures[0];
  bad.series = "noise";
  EXPECT_FALSE(figurePlots(r, bad, panels, error));
  EXPECT_EQ(error, "experiments/tiny.json: figure curves: group learn has no axis \"noise\"");
}

// A bar plot with one category and more series than colours (13 ablations) becomes one bar per
// level, named under it; with as many series as colours, or two categories, it stays.
TEST(Figures, ManyLevelsInOneCategoryBecomeOneBarEach) {
  views::Plot plot;
  plot.categories = {"learn"};
  std::vector<std::string> levels;
  for (size_t k = 0; k < views::kSeriesColors + 1; ++k) {
    levels.push_back("level-" + std::to_string(k));
    double v = 100.0 * static_cast<double>(k);
    plot.series.push_back(
        views::Series{"label " + std::to_string(k), {0}, {v}, {v - 1}, {v + 1}, 1});
  }
  views::Plot kept = plot;
  kept.series.pop_back();
  oneBarPerLevel(plot, levels, "ablation");
  EXPECT_EQ(plot.categories, levels);
  ASSERT_EQ(plot.series.size(), 1u);
  EXPECT_EQ(plot.series[0].label, "");
  EXPECT_EQ(plot.series[0].x, (std::vector<double>{0, 1, 2, 3, 4, 5, 6, 7, 8}));
  EXPECT_DOUBLE_EQ(plot.series[0].y[8], 800.0);
  EXPECT_DOUBLE_EQ(plot.series[0].lo[3], 299.0);
  EXPECT_DOUBLE_EQ(plot.series[0].hi[3], 301.0);
  EXPECT_EQ(plot.xLabel, "ablation");
  std::vector<std::string> fewer(levels.begin(), levels.end() - 1);
  oneBarPerLevel(kept, fewer, "ablation");
  EXPECT_EQ(kept.categories, (std::vector<std::string>{"learn"}));
  EXPECT_EQ(kept.series.size(), views::kSeriesColors);
}

TEST(Figures, ALevelPlotDrawsTheSeriesOfItsFurtherGroups) {
  // A group "again" over the same maps (no method axis) whose cells are learn's TSTC cells.
  Spec spec = tinySpec();
  Group again;
  again.name = "again";
  again.axes = {spec.groups[0].axes[0]};
  spec.groups.push_back(again);
  std::vector<Cell> cells = tinyCells();
  for (const Cell& c : tinyCells())
    if (c.group == "learn" && c.levels[1].second == "tstc") {
      Cell copy = c;
      copy.group = "again";
      copy.levels.pop_back();  // the map only
      cells.push_back(copy);
    }
  Figure f = spec.figures[1];
  f.with = {"again"};
  ExperimentResults r;
  std::string error;
  ASSERT_TRUE(loadResults(spec, cells, tinyFolder("with").string(), r, error)) << error;
  std::vector<views::Plot> panels;
  ASSERT_TRUE(figurePlots(r, f, panels, error)) << error;
  ASSERT_EQ(panels.size(), 1u);
  ASSERT_EQ(panels[0].series.size(), 3u);  // learn's two methods, then again
  EXPECT_EQ(panels[0].series[1].label, "metric");
  EXPECT_EQ(panels[0].series[2].label, "again");
  EXPECT_EQ(panels[0].series[2].x, panels[0].series[0].x);
  EXPECT_EQ(panels[0].series[2].y, panels[0].series[0].y);
  EXPECT_NEAR(panels[0].series[2].y[0], 0.95, 1e-12);
  f.with = {"nowhere"};
  EXPECT_FALSE(figurePlots(r, f, panels, error));
  EXPECT_EQ(error, "experiments/tiny.json: figure by-map: no group \"nowhere\" (with)");
}

}  // namespace
}  // namespace lab::experiment

namespace lab::experiment {
namespace {

TEST(Report, WritesReportAndFiguresIntoTheFolder) {
  fs::path d = tinyFolder("write");
  ExperimentResults r = load(d);
  RunInfo info{"0.9.0", 3, false, "rlpr-lab experiment run tiny"};
  ReportOptions options;
  options.panelWidth = 480;
  options.panelHeight = 320;
  ExperimentReport rep;
  std::string error;
  ASSERT_TRUE(writeExperimentReport(r, info, options, d.string(), rep, error)) << error;
  ASSERT_EQ(rep.figures.size(), 3u);
  EXPECT_EQ(rep.figures[0].path, "figures/curves.png");
  for (const FigureFile& f : rep.figures) {
    EXPECT_TRUE(fs::exists(d / f.path)) << f.path;
    EXPECT_NE(rep.markdown.find("![" + f.name + "](" + f.path + ")"), std::string::npos);
  }
  std::ifstream in(d / "report.md");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text, rep.markdown);
}

}  // namespace
}  // namespace lab::experiment

namespace lab::experiment {
namespace {

TEST(SuiteReport, IndexListsEveryVerdictAndLinksTheReports) {
  ExperimentReport a;
  a.name = "claim1";
  a.title = "le-RLPR against coordinates";
  a.book = "§7.2.2";
  a.verdicts = {{"claim1", Outcome::kHolds, "claim1: holds (check 1 office: 0.9 [0.8, 1.0], …)"}};
  ExperimentReport b = a;
  b.name = "claim2";
  b.verdicts = {{"claim2", Outcome::kInconclusive, "claim2: inconclusive (missing 3 cells)"}};
  std::string md = suiteIndex({a, b}, {"reports/claim1/report.md", "reports/claim2/report.md"},
                              {"0.9.0", 10, false, "rlpr-lab experiment run all"},
                              {5, 6, 9000.0, 0.0});
  EXPECT_NE(md.find("| claim1: le-RLPR against coordinates | §7.2.2 | claim1: holds | "
                    "[reports/claim1/report.md](reports/claim1/report.md) |\n"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("- claim2: inconclusive (missing 3 cells)\n"), std::string::npos);
  EXPECT_NE(md.find("| reproduce | `rlpr-lab experiment run all` |"), std::string::npos);
  EXPECT_NE(md.find("| cells | 5 of 6 done (a cell shared by experiments counted once) |\n"
                    "| CPU time | 2.50 h (sum over the cells) |\n| wall time | – "),
            std::string::npos)
      << md;
}

// A cell two experiments share costs once; unfinished cells count in the total only; the wall
// time runs from the earliest start (end minus run time) to the latest end.
TEST(SuiteReport, FolderTimeCountsASharedCellOnce) {
  const auto cell = [](const std::string& key, bool done, double cpu, double end, double ran) {
    SeedResult s;
    s.key = key;
    s.done = done;
    if (done) s.measures["cpu_seconds"] = stats::Value::number(cpu);
    s.finishedAt = end;
    s.seconds = ran;
    return s;
  };
  ExperimentResults a, b;
  a.conditions.resize(1);
  a.conditions[0].seeds = {cell("k1", true, 100.0, 1000.0, 150.0), cell("k2", false, 0, 0, 0)};
  b.conditions.resize(2);
  b.conditions[0].seeds = {cell("k1", true, 100.0, 1000.0, 150.0)};
  b.conditions[1].seeds = {cell("k3", true, 40.0, 2000.0, 0.0)};
  const FolderTime t = folderTime({a, b});
  EXPECT_EQ(t.cellsDone, 2);
  EXPECT_EQ(t.cellsTotal, 3);
  EXPECT_DOUBLE_EQ(t.cpuSeconds, 140.0);
  EXPECT_DOUBLE_EQ(t.wallSeconds, 2000.0 - 850.0);
}

TEST(SuiteReport, ResultsPageEmbedsReportsAndCopiesTheirFigures) {
  fs::path d = tinyFolder("docs");
  ExperimentResults r = load(d);
  ReportOptions options;
  options.panelWidth = 320;
  options.panelHeight = 240;
  ExperimentReport rep;
  std::string error;
  ASSERT_TRUE(writeExperimentReport(r, {"0.9.0", 3, false, "rlpr-lab experiment run tiny"}, options,
                                    (d / "out").string(), rep, error))
      << error;
  fs::path page = d / "docs" / "results.md";
  ASSERT_TRUE(writeResultsPage({rep}, folderTime({r}), page.string(),
                               "rlpr-lab experiment report DIR --docs docs/results.md", error))
      << error;
  std::ifstream in(page);
  std::string md((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(md.find("Generated by `rlpr-lab experiment report DIR --docs docs/results.md`"),
            std::string::npos);
  EXPECT_NE(md.find("| [tiny](#tiny) a tiny experiment | §7.2 | claim1: inconclusive, claim2: "
                    "holds, claim3: does not hold |\n"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| CPU time | "), std::string::npos) << md;  // the whole folder's cost
  EXPECT_NE(md.find("\n## tiny: a tiny experiment\n"), std::string::npos);  // one level down
  EXPECT_NE(md.find("\n### Verdicts\n"), std::string::npos);
  EXPECT_NE(md.find("![curves](figures/tiny-curves.png)"), std::string::npos);
  EXPECT_EQ(md.find("](figures/curves.png)"), std::string::npos);
  for (const char* f : {"tiny-curves.png", "tiny-by-map.png", "tiny-distinct.png"})
    EXPECT_TRUE(fs::exists(d / "docs" / "figures" / f)) << f;
  // The same table line as the report: numbers come from the folder, not from a hand.
  EXPECT_NE(md.find("| office · le-RLPR + TSTC | 3 | 0.950 [0.930, 0.970] |"), std::string::npos);
}

}  // namespace
}  // namespace lab::experiment
