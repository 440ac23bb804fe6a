// `rlpr-lab experiment` end to end: worker processes, resumption after a killed cell, refusal of
// another file or version, the same cells with 1 and 2 jobs, status, list.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <thread>

#include "app/lab/experiment/cell_index.h"
#include "app/lab/experiment/compare.h"
#include "app/lab/version.h"
#include "engine/io/atomic_file.h"
#include "tests/app/cli_run.h"

namespace {

namespace ex = lab::experiment;
namespace fs = std::filesystem;
using nlohmann::json;

// Two methods learning on the small room, each evaluated with motion noise: 2 seeds, 8 cells in
// two stages. The learning cells last long enough to be killed in the middle.
std::string specText(const std::string& title = "runner test") {
  return R"({
    "format": "rlpr-experiment", "version": 1, "name": "runner-test", "title": ")" +
         title + R"(",
    "seeds": 2,
    "set": {"map": "tests/app/data/small_room.json", "episodes": 5000, "eval.every": 1000,
            "eval.starts": 10},
    "groups": [
      {"name": "learn", "axes": [{"name": "method", "levels": [
        {"name": "tstc", "set": {"method": "tstc"}}, {"name": "plain", "set": {"method": "plain"}}]}]},
      {"name": "noisy", "kind": "eval", "from": "learn", "set": {"motion.zeta": 0.3},
       "axes": [{"name": "method", "levels": [{"name": "tstc"}, {"name": "plain"}]}]}
    ]
  })";
}

std::string tempDir(const std::string& name) {
  // Per process: ctest runs the tests of this file in parallel processes.
  const std::string d =
      ::testing::TempDir() + "/experiment_runner_" + std::to_string(getpid()) + "/" + name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string writeSpec(const std::string& dir, const std::string& text) {
  const std::string path = dir + "/runner-test.json";
  std::string error;
  EXPECT_TRUE(engine::writeFileAtomic(path, text, error)) << error;
  return path;
}

std::vector<std::string> differences(const std::string& a, const std::string& b) {
  std::vector<std::string> d;
  std::string error;
  ex::compareCellFolders(a, b, d, error);
  EXPECT_EQ(error, "");
  return d;
}

size_t finishedCells(const std::string& dir) {
  size_t n = 0;
  for (const auto& e : fs::directory_iterator(dir + "/cells"))
    n += e.is_directory() && e.path().filename().string().find(".part-") == std::string::npos;
  return n;
}

// One uninterrupted run with one job: the reference the other tests compare with.
class ExperimentRunner : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = new std::string(tempDir("reference"));
    spec_ = new std::string(writeSpec(*root_, specText()));
    clitest::CmdResult r =
        clitest::run("experiment run " + *spec_ + " --jobs 1 --out " + *root_ + "/one");
    ASSERT_EQ(r.code, 0) << r.out;
    output_ = new std::string(r.out);
  }
  static void TearDownTestSuite() {
    fs::remove_all(fs::path(*root_).parent_path());
    delete root_;
    delete spec_;
    delete output_;
  }
  static std::string reference() { return *root_ + "/one"; }
  static std::string* root_;
  static std::string* spec_;
  static std::string* output_;
};
std::string* ExperimentRunner::root_ = nullptr;
std::string* ExperimentRunner::spec_ = nullptr;
std::string* ExperimentRunner::output_ = nullptr;

TEST_F(ExperimentRunner, RunsEveryCellAndSaysSoFirst) {
  EXPECT_NE(output_->find("8 cells (0 done, 8 to run): estimated "), std::string::npos) << *output_;
  EXPECT_NE(output_->find("with 1 jobs (uncalibrated)"), std::string::npos) << *output_;
  EXPECT_NE(output_->find("runner overhead"), std::string::npos) << *output_;
  EXPECT_EQ(finishedCells(reference()), 8u);
  ex::CellIndex index;
  std::string error;
  ASSERT_TRUE(ex::loadCellIndex(reference(), index, error)) << error;
  EXPECT_EQ(index.cells.size(), 8u);
  EXPECT_EQ(index.programVersion, lab::version());
  for (const ex::Cell& c : index.cells) {
    const fs::path d = ex::cellDir(reference(), c.key);
    EXPECT_TRUE(fs::exists(d / "measures.json")) << c.key;
    EXPECT_TRUE(fs::exists(d / "timing.json")) << c.key;
    EXPECT_FALSE(fs::exists(d / "progress.json")) << c.key;
  }
  clitest::CmdResult s = clitest::run("experiment status " + reference());
  EXPECT_EQ(s.code, 0);
  EXPECT_NE(s.out.find("8 cells: 8 done, 0 running, 0 killed, 0 failed, 0 left"), std::string::npos)
      << s.out;
  EXPECT_NE(s.out.find("runner-test learn"), std::string::npos) << s.out;
  // A second run finds nothing to do and estimates from the finished cells.
  clitest::CmdResult again = clitest::run("experiment run " + *spec_ + " --out " + reference());
  EXPECT_EQ(again.code, 0) << again.out;
  EXPECT_NE(again.out.find("8 cells (8 done, 0 to run)"), std::string::npos) << again.out;
  EXPECT_NE(again.out.find("(calibrated on 8 cells)"), std::string::npos) << again.out;
}

TEST_F(ExperimentRunner, TwoJobsGiveTheSameCellsAsOne) {
  const std::string two = *root_ + "/two";
  clitest::CmdResult r =
      clitest::run("experiment run " + *spec_ + " --jobs 2 --quiet --out " + two);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(differences(reference(), two), std::vector<std::string>{});
  std::string error;
  EXPECT_EQ(*engine::readFile(two + "/cells.json", error),
            *engine::readFile(reference() + "/cells.json", error));
  // The comparison does see a changed learning curve.
  fs::path eval;
  for (const auto& e : fs::directory_iterator(two + "/cells"))
    if (fs::exists(e.path() / "eval.csv")) eval = e.path() / "eval.csv";
  auto text = engine::readFile(eval.string(), error);
  ASSERT_TRUE(text);
  ASSERT_TRUE(engine::writeFileAtomic(eval.string(), *text + "9,0,0,0,0,0,0\n", error));
  EXPECT_EQ(differences(reference(), two).size(), 1u);
  clitest::CmdResult c = clitest::run("experiment compare " + reference() + " " + two);
  EXPECT_EQ(c.code, 1);
  EXPECT_NE(c.out.find("eval.csv: differs"), std::string::npos) << c.out;
}

TEST_F(ExperimentRunner, AKilledCellIsRedoneAndFinishedOnesAreNot) {
  const std::string dir = *root_ + "/killed";
  fs::remove_all(dir);
  // The runner in the background; its first worker is killed once it has made progress.
  const std::string log = *root_ + "/killed.log";
  pid_t runner = fork();
  ASSERT_GE(runner, 0);
  if (runner == 0) {
    int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(fd, 1);
    dup2(fd, 2);
    execl(RLPR_CLI, RLPR_CLI, "experiment", "run", spec_->c_str(), "--jobs", "1", "--out",
          dir.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  pid_t worker = 0;
  std::string killedKey;
  for (int i = 0; i < 6000 && worker == 0; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir + "/cells", ec)) {
      const std::string name = e.path().filename().string();
      const size_t tag = name.find(".part-");
      if (tag == std::string::npos) continue;
      std::string error;
      auto p = engine::readFile((e.path() / "progress.json").string(), error);
      if (!p) continue;
      json j = json::parse(*p, nullptr, false);
      if (j.is_discarded() || j["done"].get<long>() < 100 || j["done"] == j["total"]) continue;
      worker = static_cast<pid_t>(std::stol(name.substr(name.rfind('-') + 1)));
      killedKey = name.substr(0, tag);
    }
  }
  ASSERT_GT(worker, 0) << "no worker made progress";
  ASSERT_EQ(kill(worker, SIGKILL), 0);
  int status = 0;
  ASSERT_EQ(waitpid(runner, &status, 0), runner);
  std::string error;
  const std::string out = *engine::readFile(log, error);
  EXPECT_EQ(WEXITSTATUS(status), 1) << out;
  EXPECT_NE(out.find(killedKey + " (learn/tstc, seed 1): killed by signal 9"), std::string::npos)
      << out;
  EXPECT_NE(out.find("cells not run: they read a cell that failed"), std::string::npos) << out;
  // status: the killed cell's folder is there, without a live worker.
  clitest::CmdResult s = clitest::run("experiment status " + dir);
  EXPECT_NE(s.out.find("1 killed"), std::string::npos) << s.out;
  EXPECT_FALSE(fs::exists(ex::cellDir(dir, killedKey)));
  // The cells that finished keep their folders (same inode: not redone).
  std::map<std::string, ino_t> before;
  for (const auto& e : fs::directory_iterator(dir + "/cells")) {
    struct stat st {};
    stat(e.path().c_str(), &st);
    if (e.path().filename().string().find(".part-") == std::string::npos)
      before[e.path().filename().string()] = st.st_ino;
  }
  EXPECT_GE(before.size(), 2u);
  clitest::CmdResult r = clitest::run("experiment run " + *spec_ + " --jobs 2 --out " + dir);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("removed 1 stopped cell folder(s)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("8 cells (" + std::to_string(before.size()) + " done, " +
                       std::to_string(8 - before.size()) + " to run)"),
            std::string::npos)
      << r.out;
  for (const auto& [name, inode] : before) {
    struct stat st {};
    stat((dir + "/cells/" + name).c_str(), &st);
    EXPECT_EQ(st.st_ino, inode) << name;
  }
  EXPECT_EQ(differences(reference(), dir), std::vector<std::string>{});
}

TEST_F(ExperimentRunner, RefusesAnotherFileOrVersionButTakesMoreSeeds) {
  const std::string dir = *root_ + "/refuse";
  fs::remove_all(dir);
  fs::create_directories(dir + "/cells");
  fs::copy(reference(), dir, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
  const std::string other = writeSpec(tempDir("other"), specText("another title"));
  std::string error;
  const std::string h1 = ex::fnv1aHex(*engine::readFile(*spec_, error));
  const std::string h2 = ex::fnv1aHex(*engine::readFile(other, error));
  clitest::CmdResult r = clitest::run("experiment run " + other + " --out " + dir);
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.out, "rlpr-lab: " + dir + " was made by runner-test (" + *spec_ + ", hash " + h1 +
                       ") with rlpr-lab " + lab::version() + "; this run is runner-test (" + other +
                       ", hash " + h2 + ") with rlpr-lab " + lab::version() +
                       ": use another --out, or remove the folder to start again\n");
  // Another program version.
  json stamp = json::parse(*engine::readFile(dir + "/experiment.json", error));
  stamp["program_version"] = "0.0.0-old";
  ASSERT_TRUE(engine::writeFileAtomic(dir + "/experiment.json", stamp.dump(2), error));
  r = clitest::run("experiment run " + *spec_ + " --out " + dir);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.out.find(" with rlpr-lab 0.0.0-old; this run is runner-test (" + *spec_ + ", hash " +
                       h1 + ") with rlpr-lab " + lab::version()),
            std::string::npos)
      << r.out;
  stamp["program_version"] = lab::version();
  ASSERT_TRUE(engine::writeFileAtomic(dir + "/experiment.json", stamp.dump(2), error));
  // A file that differs only in its discussion (written after the run) is the same experiment.
  std::string discussed = specText();
  discussed.insert(discussed.rfind('}'), R"(, "discussion": ["Written after the run."])");
  r = clitest::run("experiment run " + writeSpec(tempDir("discussed"), discussed) + " --out " + dir);
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("8 cells (8 done, 0 to run)"), std::string::npos) << r.out;
  // More seeds add cells; the finished ones stay.
  r = clitest::run("experiment run " + *spec_ + " --seeds 3 --quiet --out " + dir);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(finishedCells(dir), 12u);
  ex::CellIndex index;
  ASSERT_TRUE(ex::loadCellIndex(dir, index, error)) << error;
  EXPECT_EQ(index.seeds, 3);
}

// --only runs the conditions it names and the cells they read; the folder still holds every
// cell, so status counts the others as left and a run without --only finishes them, with the
// same cells as one uninterrupted run.
TEST_F(ExperimentRunner, OnlyRunsTheNamedConditionsAndTheCellsTheyRead) {
  const std::string dir = *root_ + "/only";
  fs::remove_all(dir);
  const std::string base = "experiment run " + *spec_ + " --out " + dir;
  clitest::CmdResult r = clitest::run(base + " --only noisy/plain --dry-run");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("4 cells (0 done, 4 to run)"), std::string::npos) << r.out;
  r = clitest::run(base + " --only noisy/plain --jobs 2 --quiet");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(finishedCells(dir), 4u);
  ex::CellIndex index;
  std::string error;
  ASSERT_TRUE(ex::loadCellIndex(dir, index, error)) << error;
  EXPECT_EQ(index.cells.size(), 8u);
  for (const ex::Cell& c : index.cells)
    EXPECT_EQ(fs::is_directory(ex::cellDir(dir, c.key)), c.levels.at(0).second == "plain")
        << c.group << " " << c.levels.at(0).second << " seed " << c.seed;
  clitest::CmdResult s = clitest::run("experiment status " + dir);
  EXPECT_NE(s.out.find("8 cells: 4 done, 0 running, 0 killed, 0 failed, 4 left"), std::string::npos)
      << s.out;
  // '*' stands for any group; the experiment's name may lead. The estimate of the selected
  // cells is calibrated on every finished cell of the folder.
  r = clitest::run(base + " --only 'runner-test:*/tstc' --dry-run");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("4 cells (0 done, 4 to run)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("(calibrated on 4 cells)"), std::string::npos) << r.out;
  // Filters that select nothing, or are malformed, are refused before anything runs.
  r = clitest::run(base + " --only noisy/other");
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.out, "rlpr-lab: --only noisy/other selects no cell (the groups: runner-test:learn, "
                   "runner-test:noisy)\n");
  r = clitest::run(base + " --only learn//plain");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.out.find("--only learn//plain: a filter is GROUP[/LEVEL...]"), std::string::npos)
      << r.out;
  r = clitest::run(base + " --only learn/plain/extra/more");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.out.find("selects no cell"), std::string::npos) << r.out;
  // The rest, and the same cells as the reference.
  r = clitest::run(base + " --jobs 2");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("8 cells (4 done, 4 to run)"), std::string::npos) << r.out;
  EXPECT_EQ(differences(reference(), dir), std::vector<std::string>{});
}

// An archive keeps each finished cell's measures and curves, not its table: the report and the
// status read it like the folder; a run into a copy of it runs only what is missing, and runs
// again the archived cells whose tables a missing cell reads, with the same results as the
// uninterrupted run.
TEST_F(ExperimentRunner, AnArchiveKeepsNoTablesAndResumesWhereTheFolderStopped) {
  const std::string dir = *root_ + "/archive-source", out = *root_ + "/archive";
  fs::remove_all(dir);
  fs::remove_all(out);
  clitest::CmdResult r = clitest::run("experiment run " + *spec_ + " --only learn --jobs 2 --quiet --out " + dir);
  ASSERT_EQ(r.code, 0) << r.out;
  // A cell written before the runner kept its finish time in timing.json.
  std::string error;
  const fs::path oldCell = *fs::directory_iterator(dir + "/cells");
  json timing = json::parse(*engine::readFile((oldCell / "timing.json").string(), error));
  ASSERT_TRUE(timing.contains("finished_at"));
  timing.erase("finished_at");
  ASSERT_TRUE(engine::writeFileAtomic((oldCell / "timing.json").string(), timing.dump(2), error));
  r = clitest::run("experiment archive " + dir + " " + out);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("archived 4 finished cells of " + dir + " to " + out), std::string::npos)
      << r.out;
  // The wall time survives a checkout, which does not keep file times: the archive has each
  // cell's finish time in timing.json (from measures.json's time where the cell lacked it).
  const auto wallTime = [](const std::string& folder) {
    EXPECT_EQ(clitest::run("experiment report " + folder + " --no-figures").code, 0);
    std::string e;
    const std::string md = *engine::readFile(folder + "/report.md", e);
    const size_t at = md.find("| wall time |");
    return at == std::string::npos ? std::string("none") : md.substr(at, md.find('\n', at) - at);
  };
  const auto now = fs::file_time_type::clock::now();
  for (const auto& e : fs::recursive_directory_iterator(out)) fs::last_write_time(e.path(), now);
  EXPECT_EQ(wallTime(out), wallTime(dir));
  // Not the span of the reset file times (0): the cells took a few tenths of a second or more.
  const std::string wall = wallTime(out);
  const std::string lead = "| wall time | ";
  ASSERT_EQ(wall.rfind(lead, 0), 0u) << wall;
  EXPECT_GT(std::stod(wall.substr(lead.size())), 0.0) << wall;
  EXPECT_EQ(finishedCells(out), 4u);
  for (const auto& e : fs::directory_iterator(out + "/cells")) {
    EXPECT_TRUE(fs::exists(e.path() / "measures.json")) << e.path();
    EXPECT_TRUE(fs::exists(e.path() / "eval.csv")) << e.path();
    EXPECT_TRUE(fs::exists(e.path() / "archived.json")) << e.path();
    for (const char* gone : {"agent.bin", "agent.csv", "episodes.csv", "map.json"})
      EXPECT_FALSE(fs::exists(e.path() / gone)) << e.path() << " " << gone;
  }
  EXPECT_FALSE(fs::exists(out + ".tmp-" + std::to_string(getpid())));
  for (const auto& e : fs::directory_iterator(out + "/cells"))
    EXPECT_TRUE(json::parse(*engine::readFile((e.path() / "timing.json").string(), error))
                    .contains("finished_at"))
        << e.path();
  clitest::CmdResult s = clitest::run("experiment status " + out);
  EXPECT_NE(s.out.find("8 cells: 4 done, 0 running, 0 killed, 0 failed, 4 left"), std::string::npos)
      << s.out;
  EXPECT_EQ(clitest::run("experiment report " + out + " --no-figures").code, 0);
  // Resumed where it stopped: nothing of `learn` runs again for itself ...
  const std::string resumed = *root_ + "/resumed";
  fs::remove_all(resumed);
  fs::copy(out, resumed, fs::copy_options::recursive);
  r = clitest::run("experiment run " + *spec_ + " --only learn --out " + resumed);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("4 cells (4 done, 0 to run)"), std::string::npos) << r.out;
  // ... but `noisy` reads learn's tables, so those cells run again, with the same results.
  r = clitest::run("experiment run " + *spec_ + " --jobs 2 --out " + resumed);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("8 cells (0 done, 8 to run)"), std::string::npos) << r.out;
  EXPECT_EQ(differences(reference(), resumed), std::vector<std::string>{});
  // A newer archive replaces the older one whole; an archive onto its source is refused.
  r = clitest::run("experiment archive " + resumed + " " + out);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(finishedCells(out), 8u);
  r = clitest::run("experiment archive " + out + " " + out);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.out.find("is the folder being archived"), std::string::npos) << r.out;
  r = clitest::run("experiment archive " + *root_ + "/nothing-here " + out);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.out.find("nothing-here/cells.json"), std::string::npos) << r.out;
  EXPECT_EQ(finishedCells(out), 8u);
}

TEST(ExperimentCommand, AFailedCellIsReportedAndItsDependentsSkipped) {
  const std::string dir = tempDir("failing");
  const std::string spec = writeSpec(dir, R"({
    "format": "rlpr-experiment", "version": 1, "name": "failing", "title": "t", "seeds": 1,
    "set": {"map": "tests/app/data/small_room.json", "episodes": 20, "eval.starts": 3,
            "method": "plain"},
    "groups": [
      {"name": "learn"},
      {"name": "moved", "from": "learn", "reuse": "tstc"},
      {"name": "after", "kind": "eval", "from": "moved"}
    ]})");
  clitest::CmdResult r = clitest::run("experiment run " + spec + " --out " + dir + "/out");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.out.find("with tstc: the source run learned with method plain"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("(moved, seed 1): exit code 1"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("1 cells not run: they read a cell that failed"), std::string::npos)
      << r.out;
  clitest::CmdResult s = clitest::run("experiment status " + dir + "/out");
  EXPECT_NE(s.out.find("3 cells: 1 done, 0 running, 0 killed, 1 failed, 1 left"), std::string::npos)
      << s.out;
  EXPECT_NE(s.out.find("failed: cell "), std::string::npos) << s.out;
}

TEST(ExperimentCommand, SlurmNeedsSbatch) {
  const std::string dir = tempDir("slurm");
  const std::string spec = writeSpec(dir, specText());
  clitest::CmdResult r = clitest::run(
      "experiment run " + spec + " --backend slurm --out " + dir + "/out", "PATH=/nonexistent");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.out.find("rlpr-lab: --backend slurm needs sbatch on the PATH, and there is none"),
            std::string::npos)
      << r.out;
}

TEST(ExperimentCommand, ListsTheExperimentsOfTheFolder) {
  const std::string dir = tempDir("list");
  fs::create_directories(dir + "/experiments");
  writeSpec(dir + "/experiments", specText("Two methods"));
  fs::create_directories(dir + "/tests/app/data");
  fs::copy("tests/app/data/small_room.json", dir + "/tests/app/data/small_room.json");
  clitest::CmdResult r = clitest::run("experiment list", "", dir);
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("runner-test       8     12  Two methods"), std::string::npos) << r.out;
}

// `all` runs the claim files (claim*.json) and skips the others of experiments/.
TEST(ExperimentCommand, AllRunsEveryClaimFileIntoOneFolderAndSharesTheirCells) {
  const std::string dir = tempDir("all");
  fs::create_directories(dir + "/experiments");
  fs::create_directories(dir + "/tests/app/data");
  fs::copy("tests/app/data/small_room.json", dir + "/tests/app/data/small_room.json");
  const std::string common = R"("format": "rlpr-experiment", "version": 1, "title": "t", "seeds": 1,
    "set": {"map": "tests/app/data/small_room.json", "episodes": 30, "eval.starts": 3},)";
  std::string error;
  ASSERT_TRUE(engine::writeFileAtomic(
      dir + "/experiments/claim-a.json",
      "{\"name\": \"a\", " + common + R"("groups": [{"name": "learn"}]})", error));
  ASSERT_TRUE(engine::writeFileAtomic(
      dir + "/experiments/claim-b.json",
      "{\"name\": \"b\", " + common +
          R"("groups": [{"name": "learn"}, {"name": "check", "kind": "eval", "from": "learn"}]})",
      error));
  ASSERT_TRUE(
      engine::writeFileAtomic(dir + "/experiments/other.json",
                              "{\"name\": \"other\", " + common +
                                  R"("groups": [{"name": "learn", "set": {"episodes": 40}}]})",
                              error));
  // --dry-run counts and estimates, and makes no folder.
  clitest::CmdResult dry = clitest::run("experiment run all --dry-run", "", dir);
  ASSERT_EQ(dry.code, 0) << dry.out;
  EXPECT_NE(dry.out.find("2 cells (0 done, 2 to run): estimated "), std::string::npos) << dry.out;
  EXPECT_FALSE(fs::exists(dir + "/runs/experiments/all"));
  clitest::CmdResult r = clitest::run("experiment run all", "", dir);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("2 cells (0 done, 2 to run)"), std::string::npos) << r.out;
  ex::CellIndex index;
  ASSERT_TRUE(ex::loadCellIndex(dir + "/runs/experiments/all", index, error)) << error;
  ASSERT_EQ(index.experiments.size(), 2u);
  EXPECT_EQ(index.experiments[0].name, "a");
  EXPECT_EQ(index.experiments[1].name, "b");
  ASSERT_EQ(index.cells.size(), 3u);
  EXPECT_EQ(index.cells[0].key, index.cells[1].key);  // a's learn is b's learn
  EXPECT_EQ(index.cells[2].fromKey, index.cells[0].key);
  EXPECT_EQ(finishedCells(dir + "/runs/experiments/all"), 2u);
  // The report of a folder of several experiments: one per experiment and an index.
  clitest::CmdResult rep =
      clitest::run("experiment report runs/experiments/all --no-figures", "", dir);
  ASSERT_EQ(rep.code, 0) << rep.out;
  EXPECT_NE(rep.out.find("report: runs/experiments/all/report.md"), std::string::npos) << rep.out;
  for (const char* f : {"report.md", "reports/a/report.md", "reports/b/report.md"})
    EXPECT_TRUE(fs::exists(dir + "/runs/experiments/all/" + f)) << f;
  std::string indexText;
  if (auto text = engine::readFile(dir + "/runs/experiments/all/report.md", error))
    indexText = *text;
  EXPECT_NE(indexText.find("reports/b/report.md"), std::string::npos) << indexText;
  EXPECT_NE(indexText.find("rlpr-lab experiment run all --seeds 1"), std::string::npos)
      << indexText;
}

// A discussion written after the cells finished reaches the report; any other change to the
// file does not (the folder's copy is what ran).
TEST(ExperimentCommand, ReportTakesADiscussionWrittenAfterTheRun) {
  const std::string dir = tempDir("discussion");
  fs::create_directories(dir + "/experiments");
  fs::create_directories(dir + "/tests/app/data");
  fs::copy("tests/app/data/small_room.json", dir + "/tests/app/data/small_room.json");
  const auto file = [](const std::string& episodes, const std::string& discussion) {
    return R"({"format": "rlpr-experiment", "version": 1, "name": "d", "title": "t", "seeds": 1,
      "set": {"map": "tests/app/data/small_room.json", "episodes": )" +
           episodes + R"(, "eval.starts": 3}, "groups": [{"name": "learn"}])" + discussion + "}";
  };
  std::string error;
  const std::string path = dir + "/experiments/d.json";
  ASSERT_TRUE(engine::writeFileAtomic(path, file("30", ""), error)) << error;
  ASSERT_EQ(clitest::run("experiment run d --out out", "", dir).code, 0);
  const auto report = [&] {
    clitest::CmdResult r = clitest::run("experiment report out --no-figures", "", dir);
    EXPECT_EQ(r.code, 0) << r.out;
    std::string text;
    if (auto t = engine::readFile(dir + "/out/report.md", error)) text = *t;
    return text;
  };
  EXPECT_EQ(report().find("## Discussion"), std::string::npos);
  const std::string later = R"(, "discussion": ["Measured on {{n learn}} cell(s)."])";
  ASSERT_TRUE(engine::writeFileAtomic(path, file("30", later), error)) << error;
  EXPECT_NE(report().find("## Discussion\n\nMeasured on 1 cell(s)."), std::string::npos);
  // The same discussion in a file that now computes something else: the folder's copy stands.
  ASSERT_TRUE(engine::writeFileAtomic(path, file("40", later), error)) << error;
  EXPECT_EQ(report().find("## Discussion"), std::string::npos);
}

TEST(ExperimentCommand, UnknownExperimentIsAnError) {
  clitest::CmdResult r = clitest::run("experiment run no-such-claim");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.out.find("no-such-claim: no such experiment file"), std::string::npos) << r.out;
}

}  // namespace
