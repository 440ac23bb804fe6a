// The render, plot and video commands end to end: pictures and videos written where asked,
// the messages of wrong requests (exact text), and a run folder trained by the binary itself.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "engine/map/map_io.h"
#include "engine/render/image.h"

#include "tests/app/cli_run.h"
#include "tests/app/views/view_test_util.h"
#include "rlpr_paths.h"

namespace fs = std::filesystem;

namespace {

using clitest::CmdResult;
using clitest::run;

std::string readFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// One folder per test with the small test office saved as a map file.
class RenderCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = clitest::freshTestDir(fs::path("test-output") / "views-cli");
    map_ = (dir_ / "office.json").string();
    std::string error;
    ASSERT_TRUE(engine::saveMap(lab::views::test::smallOffice(), map_, error)) << error;
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
  std::string map_;
};

TEST_F(RenderCli, RendersTheMapAndSaysWhere) {
  CmdResult r = run("render --map " + map_ + " --size 640x400 --out " + path("pic/map.png"));
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(r.out, "wrote " + path("pic/map.png") + " (640x400, views map)\n");
  int w = 0, h = 0;
  std::vector<uint8_t> rgba;
  std::string error;
  ASSERT_TRUE(engine::readPng(path("pic/map.png"), w, h, rgba, error)) << error;
  EXPECT_EQ(w, 640);
  EXPECT_EQ(h, 400);
  // --quiet prints nothing.
  r = run("render --quiet --map " + map_ + " --views map,robot,perception,rlpr --pose 2,1.5,45 "
          "--size 320x200 --scale 0.5 --out " + path("robot.png"));
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(r.out, "");
  EXPECT_TRUE(fs::exists(path("robot.png")));
}

TEST_F(RenderCli, WrongRequestsSayWhatIsMissing) {
  std::string base = "render --map " + map_ + " --out " + path("x.png");
  CmdResult r = run(base + " --views map,q");
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.out, "rlpr-lab: --views q and decision show a learned agent: give its run folder "
                   "with --run DIR\n");
  r = run(base + " --views map,perception");
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.out,
            "rlpr-lab: --views robot, perception and rlpr need the robot's pose: "
            "--pose X,Y,THETA\n");
  r = run(base + " --views map,qfield");
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.out, "rlpr-lab: --views: unknown view 'qfield' (valid views: map, robot, "
                   "perception, rlpr, q, decision, grid-values, grid-q, grid-policy, "
                   "grid-traces)\n");
  r = run(base + " --size 640by480");
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.out, "rlpr-lab: --size: expected WIDTHxHEIGHT in pixels (e.g. 1280x720), got "
                   "'640by480'\n");
  r = run(base + " --views map,q --heading north --run " + path("none"));
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.out, "rlpr-lab: --heading: expected degrees or 'best', got 'north'\n");
  r = run("plot --run " + path("none") + " --out " + path("p.png"));
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.out, "rlpr-lab: " + path("none") + ": not a run folder (no such directory)\n");
  EXPECT_FALSE(fs::exists(path("x.png")));
  EXPECT_FALSE(fs::exists(path("p.png")));
}

TEST_F(RenderCli, TrainedRunGivesQFieldPlotAndVideo) {
  std::string runDir = path("run");
  CmdResult r = run("train --map " + map_ + " --episodes 60 --seed 2 --set eval.every=20 "
                    "--set eval.starts=3 --quiet --out " + runDir);
  ASSERT_EQ(r.code, 0) << r.out;

  r = run("render --run " + runDir + " --views map,q,decision --heading 90 --size 480x300 "
          "--out " + path("q.png"));
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(r.out, "wrote " + path("q.png") + " (480x300, views map,q,decision)\n");

  r = run("plot --run " + runDir + " --metric collision --size 480x300 --out " + path("c.png"));
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(r.out, "wrote " + path("c.png") + " (480x300, collision of 1 curve)\n");

  r = run("video --run " + runDir + " --episodes 2 --max-steps 6 --fps 10 --frames-per-action 2 "
          "--title-seconds 0.2 --size 320x192 --scale 0.5 --out " + path("v.mp4"));
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("wrote " + path("v.mp4") + " (320x192, "), std::string::npos) << r.out;
  std::string cmd = "ffprobe -v error -select_streams v:0 -show_entries stream=codec_name "
                    "-of csv=p=0 '" + path("v.mp4") + "'";
  FILE* p = popen(cmd.c_str(), "r");
  ASSERT_NE(p, nullptr);
  char buf[64] = {};
  ASSERT_NE(std::fgets(buf, sizeof buf, p), nullptr);
  pclose(p);
  EXPECT_EQ(std::string(buf), "h264\n");
}

// A run folder keeps its map: moved elsewhere with the original map file deleted, eval, render,
// video, transfer --from and train --from still work (on the folder's map.json) and evaluate
// exactly as before; a map copy that does not match its recorded hash is refused.
TEST_F(RenderCli, MovedRunFolderWorksWithoutItsMap) {
  const std::string before = path("before");
  CmdResult r = run("train --map " + map_ + " --episodes 60 --seed 2 --set eval.every=20 "
                    "--set eval.starts=5 --quiet --out " + before);
  ASSERT_EQ(r.code, 0) << r.out;
  CmdResult evalBefore = run("eval --run " + before + " --json");
  ASSERT_EQ(evalBefore.code, 0) << evalBefore.out;
  auto cfg = nlohmann::json::parse(readFile(fs::path(before) / "config.json"));
  ASSERT_TRUE(cfg.contains("map_sha256"));
  EXPECT_EQ(cfg["map_sha256"].get<std::string>().size(), 64u);

  const std::string moved = (fs::path(RLPR_BINARY_DIR) / "test-output" / "views-cli-moved").string();
  fs::remove_all(moved);
  fs::rename(before, moved);
  fs::remove(map_);
  ASSERT_FALSE(fs::exists(map_));

  r = run("eval --run " + moved + " --json");
  ASSERT_EQ(r.code, 0) << r.out;
  auto a = nlohmann::json::parse(evalBefore.out), b = nlohmann::json::parse(r.out);
  a.erase("run");
  b.erase("run");
  EXPECT_EQ(a, b);
  r = run("render --run " + moved + " --views map,q --size 320x200 --out " + path("q.png"));
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(fs::exists(path("q.png")));
  r = run("video --run " + moved + " --episodes 1 --max-steps 4 --fps 10 --frames-per-action 1 "
          "--title-seconds 0.1 --size 160x96 --scale 0.25 --out " + path("v.mp4"));
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(fs::exists(path("v.mp4")));
  // Reuse onto a map that exists, from the moved folder.
  const std::string other = path("other.json");
  std::string error;
  ASSERT_TRUE(engine::saveMap(lab::views::test::smallOffice(), other, error)) << error;
  r = run("transfer --from " + moved + " --map " + other + " --episodes 10 --quiet --out " +
          path("transfer"));
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(fs::exists(fs::path(path("transfer")) / "transfer.json"));
  r = run("train --from " + moved + " --init apsst --map " + other + " --episodes 10 --quiet "
          "--set eval.starts=3 --out " + path("seeded"));
  EXPECT_EQ(r.code, 0) << r.out;
  // The seeded run keeps its own copy too.
  EXPECT_TRUE(fs::exists(fs::path(path("seeded")) / "map.json"));

  // A changed copy is refused, naming the file.
  {
    std::ofstream(fs::path(moved) / "map.json", std::ios::app) << "\n";
  }
  r = run("eval --run " + moved);
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.out.find((fs::path(moved) / "map.json").string() + ": does not match map_sha256"),
            std::string::npos)
      << r.out;
  fs::remove_all(moved);
}

// A run that began from a learned table keeps it (start.bin), so the side-by-side video can
// replay its learning: a transfer's continued learning against its scratch run, and a run
// seeded by APSST. Without the start table the replay differs from the run's own episodes and
// the video says so; a SITSA run, whose transform the folder does not keep, is refused.
TEST_F(RenderCli, VersusVideoReplaysRunsThatBeganFromALearnedTable) {
  const std::string source = path("source");
  CmdResult r = run("train --map " + map_ + " --episodes 80 --seed 4 --set eval.starts=3 "
                    "--quiet --out " + source);
  ASSERT_EQ(r.code, 0) << r.out;
  const std::string t = path("t");
  r = run("transfer --from " + source + " --map " + map_ + " --episodes 30 --quiet --out " + t);
  ASSERT_EQ(r.code, 0) << r.out;
  ASSERT_TRUE(fs::exists(fs::path(t) / "transfer" / "start.bin"));
  EXPECT_FALSE(fs::exists(fs::path(t) / "scratch" / "start.bin"));
  // `video --versus` of two folders into NAME.mp4, and `train --from source` with FLAGS.
  auto versus = [&](const std::string& left, const std::string& right, const std::string& name) {
    return run("video --run " + left + " --versus " + right + " --seconds 0.5 --fps 10 "
               "--title-seconds 0.1 --size 320x192 --quiet --out " + path(name + ".mp4"));
  };
  auto trainFrom = [&](const std::string& name, const std::string& flags) {
    return run("train --from " + source + " " + flags + " --map " + map_ + " --episodes 30 "
               "--quiet --set eval.starts=3 --out " + path(name));
  };
  r = versus(t + "/transfer", t + "/scratch", "transfer");
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(fs::exists(path("transfer.mp4")));
  const std::string seeded = path("seeded");
  r = trainFrom("seeded", "--init apsst");
  ASSERT_EQ(r.code, 0) << r.out;
  r = versus(seeded, t + "/scratch", "seeded");
  EXPECT_EQ(r.code, 0) << r.out;
  r = trainFrom("relearn", "--init table");
  ASSERT_EQ(r.code, 0) << r.out;
  r = versus(path("relearn"), seeded, "relearn");
  EXPECT_EQ(r.code, 0) << r.out;

  // Without its start table the transfer's learning is not what its folder recorded.
  fs::remove(fs::path(t) / "transfer" / "start.bin");
  r = versus(t + "/transfer", t + "/scratch", "nostart");
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.out.find(t + "/transfer/episodes.csv"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(path("nostart.mp4")));

  const std::string sitsa = path("sitsa");
  r = trainFrom("sitsa", "--method sitsa");
  ASSERT_EQ(r.code, 0) << r.out;
  r = versus(sitsa, t + "/scratch", "sitsa");
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.out.find(sitsa + ": learned through the SITSA transform of " + source),
            std::string::npos)
      << r.out;
  // A run replaced by one from scratch loses the start table of the run it replaces.
  r = run("train --map " + map_ + " --episodes 10 --quiet --force --set eval.starts=3 --out " +
          seeded);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_FALSE(fs::exists(fs::path(seeded) / "start.bin"));
}

}  // namespace
