// Running single cells in-process: the files and measures of each kind, reuse, progress.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "app/lab/experiment/cell_index.h"
#include "app/lab/experiment/run_cell.h"
#include "app/lab/experiment/runner.h"
#include "app/lab/experiment/spec.h"
#include "app/lab/training.h"
#include "engine/io/atomic_file.h"

namespace {

namespace ex = lab::experiment;
namespace fs = std::filesystem;
using nlohmann::json;
using nlohmann::ordered_json;

// Everything a small experiment can hold, on the small room with short budgets.
const char* kSpec = R"({
  "format": "rlpr-experiment", "version": 1, "name": "cells", "title": "cells", "seeds": 1,
  "set": {"map": "tests/app/data/small_room.json", "episodes": 250, "eval.every": 50,
          "eval.starts": 6},
  "groups": [
    {"name": "learn", "set": {"method": "tstc"}},
    {"name": "plain", "set": {"method": "plain"}},
    {"name": "greedy", "kind": "eval", "from": "learn", "set": {"motion.zeta": 0.2}},
    {"name": "apsst-policy", "kind": "eval", "from": "learn", "policy": "structure-apsst"},
    {"name": "tstc-policy", "kind": "eval", "from": "learn", "policy": "structure-tstc"},
    {"name": "untrained", "kind": "eval", "policy": "untrained"},
    {"name": "sitsa", "from": "learn", "reuse": "sitsa", "set": {"episodes": 60, "eval.every": 30}},
    {"name": "apsst", "from": "learn", "reuse": "apsst", "set": {"episodes": 60, "eval.every": 30}},
    {"name": "tstc", "from": "learn", "reuse": "tstc", "set": {"episodes": 60, "eval.every": 30}},
    {"name": "table", "from": "learn", "reuse": "table", "set": {"episodes": 60, "eval.every": 30}},
    {"name": "tstc-from-plain", "from": "plain", "reuse": "tstc",
     "set": {"method": "plain", "episodes": 10}},
    {"name": "count", "kind": "census", "cell": 0.5, "headings": 4},
    {"name": "agree", "kind": "agreement", "set": {"sensors.laser_range_noise": 0.05},
     "cell": 0.5, "headings": 4}
  ]
})";

ordered_json readJson(const fs::path& p) {
  std::string error;
  auto text = engine::readFile(p.string(), error);
  EXPECT_TRUE(text) << error;
  return text ? ordered_json::parse(*text) : ordered_json();
}

std::vector<std::string> keysOf(const ordered_json& j) {
  std::vector<std::string> k;
  for (auto it = j.begin(); it != j.end(); ++it) k.push_back(it.key());
  return k;
}

// Expands kSpec once and runs cells on demand into one experiment folder, sources first.
class ExperimentCells : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // Per process: ctest runs the tests of this suite in parallel processes.
    dir_ = new std::string(::testing::TempDir() + "/experiment_cells_" + std::to_string(getpid()));
    fs::remove_all(*dir_);
    fs::create_directories(*dir_ + "/cells");
    ex::Spec spec;
    std::string error;
    ASSERT_TRUE(ex::parseSpec(kSpec, "cells.json", spec, error)) << error;
    cells_ = new std::vector<ex::Cell>();
    ASSERT_TRUE(ex::expandCells(spec, 0, false, *cells_, error)) << error;
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete dir_;
    delete cells_;
  }
  static const ex::Cell& cell(const std::string& group) {
    for (const ex::Cell& c : *cells_)
      if (c.group == group) return c;
    throw std::runtime_error("no group " + group);
  }
  // Runs the group's cell (and its source) unless done; returns its folder.
  static fs::path run(const std::string& group, std::string* failure = nullptr) {
    const ex::Cell& c = cell(group);
    const fs::path out = ex::cellDir(*dir_, c.key);
    if (fs::exists(out)) return out;
    if (!c.fromKey.empty())
      for (const ex::Cell& s : *cells_)
        if (s.key == c.fromKey) run(s.group);
    const fs::path part = out.string() + ".part-test";
    fs::remove_all(part);
    fs::create_directories(part);
    std::string error;
    const bool ok = ex::runCell(c, *dir_, part.string(), {}, error);
    if (failure) {
      *failure = error;
      return {};
    }
    EXPECT_TRUE(ok) << error;
    fs::rename(part, out);
    return out;
  }
  static std::string* dir_;
  static std::vector<ex::Cell>* cells_;
};
std::string* ExperimentCells::dir_ = nullptr;
std::vector<ex::Cell>* ExperimentCells::cells_ = nullptr;

TEST_F(ExperimentCells, TrainCellIsARunFolderWithMeasures) {
  const fs::path d = run("learn");
  for (const char* f : {"cell.json", "config.json", "episodes.csv", "eval.csv", "agent.bin",
                        "agent.csv", "summary.json", "measures.json"})
    EXPECT_TRUE(fs::exists(d / f)) << f;
  // The folder says what it holds: the definition its key hashes.
  const ex::Cell& c = cell("learn");
  const json definition = json::parse(readJson(d / "cell.json").dump());
  EXPECT_EQ(definition.dump(), ex::cellDefinitionJson(c));
  EXPECT_EQ(ex::fnv1aHex(definition.dump()), c.key);
  ordered_json m = readJson(d / "measures.json");
  EXPECT_EQ(keysOf(m),
            (std::vector<std::string>{"final_success", "final_collisions", "final_path_ratio",
                                      "final_steps", "final_successes", "episodes_to_80_sustained",
                                      "episodes_to_80", "mean_success", "distinct_observations",
                                      "actions", "cpu_seconds", "actions_per_s"}));
  ordered_json summary = readJson(d / "summary.json");
  EXPECT_DOUBLE_EQ(m["final_success"].get<double>(), summary["success_rate"].get<double>());
  EXPECT_EQ(m["final_successes"], summary["successes"]);
  EXPECT_EQ(m["final_path_ratio"], summary["path_ratio"]);
  EXPECT_EQ(m["actions"].get<long>(), summary["actions"].get<long>());
  EXPECT_GT(m["cpu_seconds"].get<double>(), 0.0);
  EXPECT_GT(m["distinct_observations"].get<long>(), 10);
  // The run folder works like any other.
  lab::LoadedRun loaded;
  std::string error;
  EXPECT_TRUE(lab::loadRunFolder(d.string(), loaded, error)) << error;
}

TEST_F(ExperimentCells, MeasuresCensorAndLeaveOutUndefinedValues) {
  std::vector<lab::EvalRecord> evals(5);
  const double success[] = {0.0, 0.5, 0.9, 0.7, 0.9};
  for (int i = 0; i < 5; ++i) {
    evals[i].episode = 100 * i;
    evals[i].starts = 10;
    evals[i].successes = static_cast<int>(std::lround(10 * success[i]));
    evals[i].successRate = success[i];
    evals[i].meanPathRatio = 1.3;
    evals[i].meanSteps = 40;
  }
  json m = json::parse(ex::trainMeasuresJson(evals, 400, 7, 1000, 2.0));
  EXPECT_EQ(m["episodes_to_80"], 200);
  EXPECT_EQ(m["episodes_to_80_sustained"], 200);  // (0.9 + 0.7 + 0.9) / 3 >= 0.8
  EXPECT_EQ(m["final_successes"], 9);
  EXPECT_DOUBLE_EQ(m["final_path_ratio"].get<double>(), 1.3);
  EXPECT_DOUBLE_EQ(m["mean_success"].get<double>(), 3.0 / 5.0);
  EXPECT_DOUBLE_EQ(m["actions_per_s"].get<double>(), 500.0);
  evals[3].successRate = 0.5;  // 0.9 twice, never sustained
  m = json::parse(ex::trainMeasuresJson(evals, 400, 7, 1000, 2.0));
  EXPECT_EQ(m["episodes_to_80"], 200);
  EXPECT_EQ(m["episodes_to_80_sustained"], json({{"censored_above", 400}}));
  for (auto& e : evals) {
    e.successRate = 0.0;
    e.successes = 0;
  }
  evals.back().meanPathRatio.reset();
  evals.back().meanSteps.reset();
  m = json::parse(ex::trainMeasuresJson(evals, 400, 7, 1000, 2.0));
  EXPECT_EQ(m["episodes_to_80"], json({{"censored_above", 400}}));
  EXPECT_TRUE(m["final_path_ratio"].is_null());
  EXPECT_TRUE(m["final_steps"].is_null());
  EXPECT_EQ(m["final_successes"], 0);
}

TEST_F(ExperimentCells, ProgressIsReportedEveryHundredEpisodes) {
  const ex::Cell& c = cell("plain");
  const fs::path part = *dir_ + "/progress-test";
  fs::remove_all(part);
  fs::create_directories(part);
  std::vector<std::pair<long, long>> calls;
  std::string error;
  ASSERT_TRUE(ex::runCell(
      c, *dir_, part.string(), [&](long done, long total) { calls.emplace_back(done, total); },
      error))
      << error;
  EXPECT_EQ(calls,
            (std::vector<std::pair<long, long>>{{0, 250}, {100, 250}, {200, 250}, {250, 250}}));
  ASSERT_TRUE(ex::writeProgress(part.string(), 100, 250, 1.5, error)) << error;
  EXPECT_EQ(readJson(part / "progress.json").dump(), R"({"done":100,"total":250,"seconds":1.5})");
}

TEST_F(ExperimentCells, EvalCellsEvaluateTheSourceOrItsStructurePolicy) {
  const fs::path learn = run("learn");
  const ordered_json summary = readJson(learn / "summary.json");
  std::map<std::string, ordered_json> evals;
  for (const char* g : {"greedy", "apsst-policy", "tstc-policy", "untrained"}) {
    const fs::path d = run(g);
    evals[g] = readJson(d / "eval.json");
    ordered_json m = readJson(d / "measures.json");
    EXPECT_EQ(keysOf(m),
              (std::vector<std::string>{"final_success", "final_collisions", "final_path_ratio",
                                        "final_steps", "final_successes"}))
        << g;
    EXPECT_DOUBLE_EQ(m["final_success"].get<double>(), evals[g]["success_rate"].get<double>());
    EXPECT_EQ(evals[g]["starts"], 6);
    EXPECT_EQ(evals[g]["policy"], g == std::string("greedy")         ? "greedy"
                                  : g == std::string("untrained")    ? "untrained"
                                  : g == std::string("apsst-policy") ? "structure-apsst"
                                                                     : "structure-tstc");
  }
  EXPECT_EQ(evals["greedy"]["from"], "../" + cell("learn").key);
  EXPECT_TRUE(evals["untrained"]["from"].is_null());
  // The same agent, map and starts but motion noise: a different evaluation than training's
  // last one would be a coincidence; without noise it is the same.
  ex::Cell quiet = cell("greedy");
  quiet.config.motion.zeta = lab::TrainConfig{}.motion.zeta;
  const fs::path part = *dir_ + "/quiet-eval";
  fs::remove_all(part);
  fs::create_directories(part);
  std::string error;
  ASSERT_TRUE(ex::runCell(quiet, *dir_, part.string(), {}, error)) << error;
  EXPECT_DOUBLE_EQ(readJson(part / "eval.json")["success_rate"].get<double>(),
                   summary["success_rate"].get<double>());
  EXPECT_DOUBLE_EQ(readJson(part / "eval.json")["mean_return"].get<double>(),
                   summary["mean_return"].get<double>());
}

TEST_F(ExperimentCells, TrainCellsReuseTheirSource) {
  const size_t sourceObservations =
      readJson(run("learn") / "measures.json")["distinct_observations"].get<size_t>();
  for (const char* g : {"sitsa", "apsst", "tstc", "table"}) {
    const fs::path d = run(g);
    ordered_json reuse = readJson(d / "reuse.json");
    EXPECT_EQ(reuse["from"], "../" + cell("learn").key) << g;
    EXPECT_TRUE(fs::exists(d / "measures.json")) << g;
  }
  EXPECT_EQ(readJson(run("sitsa") / "reuse.json")["sitsa"], true);
  EXPECT_EQ(readJson(run("apsst") / "reuse.json")["init"], "apsst");
  // table keeps every learned observation and goes on; tstc keeps only the structure part.
  EXPECT_GE(readJson(run("table") / "measures.json")["distinct_observations"].get<size_t>(),
            sourceObservations);
  EXPECT_LT(readJson(run("tstc") / "measures.json")["distinct_observations"].get<size_t>(),
            sourceObservations);
  std::string failure;
  run("tstc-from-plain", &failure);
  EXPECT_EQ(failure, "cell " + cell("tstc-from-plain").key +
                         " (tstc-from-plain): cannot transfer with tstc: the source run learned "
                         "with method plain, which has no structure part");
}

TEST_F(ExperimentCells, CensusCountsObservations) {
  ordered_json m = readJson(run("count") / "measures.json");
  EXPECT_EQ(keysOf(m), (std::vector<std::string>{"poses", "distinct", "poses_per_observation",
                                                 "distinct_task", "distinct_structure"}));
  EXPECT_GT(m["poses"].get<size_t>(), 50u);
  EXPECT_GT(m["distinct"].get<size_t>(), 5u);
  EXPECT_DOUBLE_EQ(m["poses_per_observation"].get<double>(),
                   m["poses"].get<double>() / m["distinct"].get<double>());
}

TEST_F(ExperimentCells, AgreementComparesLaserAndGroundTruthBits) {
  const fs::path d = run("agree");
  ordered_json m = readJson(d / "measures.json");
  std::vector<std::string> keys = {"rlpr_equal"};
  for (int b = 1; b <= 13; ++b) keys.push_back("rlpr_bit_" + std::to_string(b));
  keys.push_back("poses");
  EXPECT_EQ(keysOf(m), keys);
  ordered_json details = readJson(d / "agreement.json");
  EXPECT_EQ(m["poses"], details["poses"]);
  EXPECT_GT(m["poses"].get<size_t>(), 50u);
  EXPECT_DOUBLE_EQ(m["rlpr_equal"].get<double>(),
                   details["all_equal"].get<double>() / details["poses"].get<double>());
  ASSERT_EQ(details["dims"].size(), 13u);
  EXPECT_EQ(m["rlpr_bit_7"], details["dims"][6]["equal_share"]);
  for (int b = 1; b <= 13; ++b) {
    const double share = m["rlpr_bit_" + std::to_string(b)].get<double>();
    EXPECT_GE(share, m["rlpr_equal"].get<double>()) << b;  // all bits equal implies this one
    EXPECT_LE(share, 1.0) << b;
  }
}

TEST_F(ExperimentCells, MissingSourceIsAnError) {
  ex::Cell c = cell("greedy");
  c.fromKey = "0000000000000000";
  const fs::path part = *dir_ + "/no-source";
  fs::remove_all(part);
  fs::create_directories(part);
  std::string error;
  EXPECT_FALSE(ex::runCell(c, *dir_, part.string(), {}, error));
  EXPECT_EQ(error, "cell " + c.key +
                       " (greedy) reads cell 0000000000000000, which is not "
                       "finished (" +
                       *dir_ + "/cells/0000000000000000 is missing)");
}

}  // namespace

namespace {

ex::Cell costCell(const std::string& key, int episodes, const std::string& from = "") {
  ex::Cell c;
  c.key = key;
  c.fromKey = from;
  c.config.episodes = episodes;
  c.config.eval.every = 0;  // evaluations: the first and the last
  c.config.eval.starts = 10;
  return c;
}

TEST(ExperimentCost, WallTimeTakesCellsInTheOrderGivenAfterTheirSources) {
  ex::CostModel model;  // uncalibrated: 1 ms per episode for le-RLPR
  const ex::Cell a = costCell("a", 9980), b = costCell("b", 4980), c = costCell("c", 4980);
  EXPECT_NEAR(model.estimate(a), 10.0, 1e-9);  // 9980 + 2 evaluations x 10 test episodes
  EXPECT_NEAR(model.estimate(b), 5.0, 1e-9);
  // Two workers, longest first: a on one, b then c on the other.
  EXPECT_NEAR(ex::estimateWall({&a, &b, &c}, model, 2), 10.0, 1e-9);
  // The order matters: b and c first, a after b.
  EXPECT_NEAR(ex::estimateWall({&b, &c, &a}, model, 2), 15.0, 1e-9);
  EXPECT_NEAR(ex::estimateWall({&b, &c, &a}, model, 1), 20.0, 1e-9);
  // c reads a: it starts when a is done, whatever the workers.
  const ex::Cell after = costCell("c", 4980, "a");
  EXPECT_NEAR(ex::estimateWall({&after, &b, &a}, model, 3), 15.0, 1e-9);
  // A source that is not pending (finished already) does not wait.
  const ex::Cell done = costCell("d", 4980, "finished");
  EXPECT_NEAR(ex::estimateWall({&done}, model, 1), 5.0, 1e-9);
}

TEST(ExperimentCost, ScheduleFinishesTheExperimentWithLeastWorkFirst) {
  ex::CostModel model;
  ex::CellIndex index;
  index.experiments = {{"big", "big.json", "0"}, {"small", "small.json", "0"}};
  auto add = [&](const std::string& key, int episodes, const std::string& experiment) {
    ex::Cell c = costCell(key, episodes);
    c.experiment = experiment;
    index.cells.push_back(c);
  };
  add("x", 9980, "big");    // 10 s
  add("s", 2980, "big");    // 3 s, shared with small
  add("y", 4980, "big");    // 5 s
  add("z", 980, "small");   // 1 s
  add("s", 2980, "small");  // the shared cell again
  add("w", 1980, "small");  // 2 s
  // One entry per key, as pendingCells gives them.
  const std::vector<const ex::Cell*> pending = {&index.cells[0], &index.cells[1], &index.cells[2],
                                                &index.cells[3], &index.cells[5]};
  // small (1 + 3 + 2 s) before big (10 + 3 + 5 s); the shared cell goes with small.
  const auto by = ex::scheduleByExperiment(pending, index, model);
  ASSERT_EQ(by.size(), 2u);
  EXPECT_EQ(by[0].name, "small");
  EXPECT_EQ(by[1].name, "big");
  std::string keys;
  for (const ex::Cell* c : ex::scheduleOrder(pending, index, model)) keys += c->key;
  EXPECT_EQ(keys, "swzxy");
  // Once small is done, only big is left, longest first.
  const auto rest = ex::scheduleByExperiment({&index.cells[0], &index.cells[2]}, index, model);
  ASSERT_EQ(rest.size(), 1u);
  EXPECT_EQ(rest[0].name, "big");
  EXPECT_EQ(rest[0].cells[0]->key, "x");
}

TEST(ExperimentCost, CalibratesFromFinishedCells) {
  const std::string dir = ::testing::TempDir() + "/experiment_cost_" + std::to_string(getpid());
  fs::remove_all(dir);
  ex::CellIndex index;
  index.cells = {costCell("k1", 980), costCell("k2", 1980)};
  index.cells[1].config.map = "maps/other.json";
  ex::Cell metric = costCell("k3", 980);
  metric.config.repr = rl::ObserverKind::kMetric;
  index.cells.push_back(metric);
  std::string error;
  // k1 took 4 s of CPU for 1000 units: 4 ms per unit on its map (4x the default).
  fs::create_directories(ex::cellDir(dir, "k1"));
  ASSERT_TRUE(engine::writeFileAtomic(ex::cellDir(dir, "k1") + "/timing.json",
                                      R"({"cpu_seconds": 4.0})", error));
  ex::CostModel model;
  model.calibrate(dir, index);
  EXPECT_EQ(model.calibratedFrom(), 1);
  EXPECT_NEAR(model.estimate(index.cells[0]), 4.0, 1e-9);
  // Other maps and representations: their default scaled by what the measured cells showed.
  EXPECT_NEAR(model.estimate(index.cells[1]), 4.0 * 2.0, 1e-9);
  EXPECT_NEAR(model.estimate(metric), 4.0 * 2.0, 1e-9);  // metric's default is twice le-RLPR's
  // Another folder (its own cells.json) calibrates too: k2's map at 3 ms per unit.
  const std::string other = dir + "-other";
  fs::remove_all(other);
  ex::CellIndex otherIndex;
  otherIndex.cells = {index.cells[1]};
  ex::Cell& k2 = otherIndex.cells[0];
  k2.key = ex::fnv1aHex(ex::cellDefinitionJson(k2));  // cells.json keys are checked on load
  fs::create_directories(ex::cellDir(other, k2.key));
  ASSERT_TRUE(ex::writeCellIndex(other, otherIndex, error)) << error;
  ASSERT_TRUE(engine::writeFileAtomic(ex::cellDir(other, k2.key) + "/timing.json",
                                      R"({"cpu_seconds": 6.0})", error));
  ex::CostModel both;
  ASSERT_TRUE(both.calibrate(dir, index, {other}, error)) << error;
  EXPECT_EQ(both.calibratedFrom(), 2);
  EXPECT_NEAR(both.estimate(index.cells[0]), 4.0, 1e-9);
  EXPECT_NEAR(both.estimate(index.cells[1]), 6.0, 1e-9);
  EXPECT_FALSE(both.calibrate(dir, index, {dir + "-nowhere"}, error));
  EXPECT_NE(error.find("-nowhere/cells.json"), std::string::npos) << error;
  fs::remove_all(dir);
  fs::remove_all(other);
}

}  // namespace
