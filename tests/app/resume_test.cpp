// Crash-safe training: a real `rlpr-lab train` process killed with SIGKILL at random moments,
// then `train --resume`, must end with eval.csv and agent.bin byte-identical to a run that was
// never interrupted (docs/reliability.md).
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "base/random.h"
#include "rlpr_paths.h"
#include "tests/app/cli_run.h"

extern char** environ;

namespace fs = std::filesystem;

namespace {

using clitest::readAll;

// Starts `rlpr-lab ARGS` (split at spaces) in the source tree; returns its pid.
pid_t spawnCli(const std::string& args) {
  std::vector<std::string> words{RLPR_CLI};
  std::istringstream in(args);
  for (std::string w; in >> w;) words.push_back(w);
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  return rc == 0 ? pid : -1;
}

// SIGKILLs `pid` after `seconds` unless it exits first; true if it was killed.
bool killAfter(pid_t pid, double seconds) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  int status = 0;
  while (std::chrono::steady_clock::now() < until) {
    if (waitpid(pid, &status, WNOHANG) == pid) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  kill(pid, SIGKILL);
  waitpid(pid, &status, 0);
  return WIFSIGNALED(status);
}

// The names in folder `d`, sorted.
std::vector<std::string> listing(const fs::path& d) {
  std::vector<std::string> names;
  for (const fs::directory_entry& e : fs::directory_iterator(d))
    names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

class Resume : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = clitest::freshTestDir("test-resume");
  }
  // A small run with frequent evaluations; `extra` adds flags.
  std::string trainArgs(const std::string& out, const std::string& extra,
                        int episodes = 2000) const {
    return "train --map tests/app/data/small_room.json --episodes " + std::to_string(episodes) +
           " --seed 5 --set eval.every=50 --set eval.starts=20 --quiet --out " +
           (dir_ / out).string() + " " + extra;
  }
  fs::path dir_;
};

TEST_F(Resume, KilledRunsResumeToTheSameTables) {
  // The uninterrupted reference, a run without checkpoints; its time only places the kills.
  const auto t0 = std::chrono::steady_clock::now();
  clitest::CmdResult r = clitest::run(trainArgs("ref", ""));
  ASSERT_EQ(r.code, 0) << r.out;
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::string refEval = readAll(dir_ / "ref" / "eval.csv");
  const std::string refAgent = readAll(dir_ / "ref" / "agent.bin");
  ASSERT_FALSE(refAgent.empty());

  base::Rng rng(20261217);
  auto at = [&] { return base::uniformReal(rng, 0.05, 0.95); };
  int killed = 0, fromCheckpoint = 0;
  for (int k = 0; k < 4; ++k) {
    const std::string name = "killed-" + std::to_string(k);
    const fs::path out = dir_ / name;
    pid_t pid = spawnCli(trainArgs(name, "--checkpoint-every 30"));
    ASSERT_GT(pid, 0);
    killed += killAfter(pid, at() * seconds) ? 1 : 0;
    // Every other time the resumed process is killed too before it is resumed again; without
    // checkpoint flags it checkpoints as the run started (every 30 episodes).
    if (k % 2 == 1 && fs::exists(out / "config.json") && !fs::exists(out / "summary.json")) {
      pid = spawnCli("train --quiet --resume " + out.string());
      ASSERT_GT(pid, 0);
      killAfter(pid, at() * seconds / 2);
    }
    if (!fs::exists(out / "summary.json")) {
      if (!fs::exists(out / "config.json")) continue;  // killed before writing anything
      clitest::CmdResult e = clitest::run("eval --run " + out.string());
      EXPECT_NE(e.code, 0);
      EXPECT_NE(e.out.find("not complete"), std::string::npos) << e.out;
      clitest::CmdResult res = clitest::run("train --resume " + out.string());
      ASSERT_EQ(res.code, 0) << res.out;
      if (res.out.find("resuming " + out.string() + " at episode 0 ") == std::string::npos)
        ++fromCheckpoint;
    }
    EXPECT_EQ(readAll(out / "eval.csv"), refEval) << name;
    EXPECT_TRUE(readAll(out / "agent.bin") == refAgent) << name << ": agent.bin differs";
    // The same files as the uninterrupted run: no checkpoint, no half-written temporary.
    EXPECT_EQ(listing(out), listing(dir_ / "ref")) << name;
  }
  EXPECT_GT(killed, 0) << "no process was killed: the kill points missed the runs";
  EXPECT_GT(fromCheckpoint, 0) << "no run was resumed from a checkpoint";
}

TEST_F(Resume, RefusesCompleteRunsAndConfigurationFlags) {
  clitest::CmdResult r = clitest::run(trainArgs("done", "--checkpoint-every 5", 20));
  ASSERT_EQ(r.code, 0) << r.out;
  const std::string out = (dir_ / "done").string();
  r = clitest::run("train --resume " + out);
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.out.find(out + ": the run is complete"), std::string::npos) << r.out;
  r = clitest::run("train --resume " + out + " --episodes 50");
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.out.find("give no configuration flags"), std::string::npos) << r.out;
  r = clitest::run("train --resume " + (dir_ / "missing").string());
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.out.find("not a run folder"), std::string::npos) << r.out;
}

// Without --checkpoint-* flags a run writes no checkpoint and the folder of before; with them,
// an uninterrupted run ends with the same files and the same bytes (but the wall-clock column
// of episodes.csv and the timings of summary.json).
TEST_F(Resume, CheckpointsLeaveTheFinishedFolderAsAPlainRun) {
  clitest::CmdResult r = clitest::run(trainArgs("plain", "", 120));
  ASSERT_EQ(r.code, 0) << r.out;
  r = clitest::run(
      trainArgs("checkpointed", "--checkpoint-every 7 --checkpoint-minutes 0.001", 120));
  ASSERT_EQ(r.code, 0) << r.out;
  const std::vector<std::string> expected{"agent.bin", "agent.csv", "config.json", "episodes.csv",
                                          "eval.csv",  "map.json",  "summary.json"};
  EXPECT_EQ(listing(dir_ / "plain"), expected);
  EXPECT_EQ(listing(dir_ / "checkpointed"), expected);
  for (const char* f : {"agent.bin", "agent.csv", "config.json", "eval.csv", "map.json"})
    EXPECT_TRUE(readAll(dir_ / "plain" / f) == readAll(dir_ / "checkpointed" / f)) << f;
  auto withoutWallClock = [](const std::string& csv) {
    std::string out;
    std::istringstream in(csv);
    for (std::string line; std::getline(in, line);) out += line.substr(0, line.rfind(',')) + "\n";
    return out;
  };
  EXPECT_EQ(withoutWallClock(readAll(dir_ / "plain" / "episodes.csv")),
            withoutWallClock(readAll(dir_ / "checkpointed" / "episodes.csv")));
}

// A checkpoint that does not hold what it should is refused with the file and field named;
// the run can still be replaced with --force.
TEST_F(Resume, BrokenCheckpointsAreRefusedByFileAndField) {
  const fs::path out = dir_ / "run";
  // A finished run whose summary.json is removed looks like a killed one.
  clitest::CmdResult r = clitest::run(trainArgs("run", "--checkpoint-every 20", 40));
  ASSERT_EQ(r.code, 0) << r.out;
  fs::remove(out / "summary.json");
  r = clitest::run(trainArgs("run", "", 40));
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.out.find("holds an unfinished run"), std::string::npos) << r.out;

  fs::create_directories(out / "checkpoint");
  const fs::path state = out / "checkpoint" / "state.json";
  auto write = [](const fs::path& p, const std::string& text) {
    std::ofstream(p, std::ios::binary) << text;
  };
  write(state, "{not json");
  r = clitest::run("train --quiet --resume " + out.string());
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.out.find(state.string() + ": (file): not valid JSON"), std::string::npos) << r.out;
  write(state, R"({"format":"rlpr-checkpoint","rlpr_lab_version":"0.0-other","episodes_done":0})");
  r = clitest::run("train --quiet --resume " + out.string());
  EXPECT_NE(r.out.find(state.string() + ": rlpr_lab_version"), std::string::npos) << r.out;
  const fs::path options = out / "checkpoint" / "options.json";
  write(options, R"({"every_episodes":-3,"every_seconds":0})");
  fs::remove(state);
  r = clitest::run("train --quiet --resume " + out.string());
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.out.find(options.string() + ": every_episodes"), std::string::npos) << r.out;
  r = clitest::run(trainArgs("run", "--force", 40));
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_FALSE(fs::exists(out / "checkpoint"));
}

// Checkpoints are for single runs that reuse none: with --runs they are refused, not ignored.
TEST_F(Resume, CheckpointFlagsWithSeveralRunsAreRefused) {
  clitest::CmdResult r = clitest::run(trainArgs("runs", "--runs 2 --checkpoint-every 10", 20));
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.out.find("--checkpoint-every and --checkpoint-minutes work with a single run"),
            std::string::npos)
      << r.out;
}

}  // namespace
