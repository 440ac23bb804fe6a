// rlpr-lab render (and video) with the grid world views end to end: the picture written with
// the run's state in the message, and the messages of requests the grid views cannot serve.
#include <gtest/gtest.h>

#include <filesystem>

#include "engine/render/image.h"
#include "rlpr_paths.h"
#include "tests/app/cli_run.h"

namespace fs = std::filesystem;

namespace {

using clitest::CmdResult;
using clitest::run;

class GridRenderCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = clitest::freshTestDir(fs::path("test-output") / "grid-cli");
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

TEST_F(GridRenderCli, RendersTheGridViewsOfARun) {
  CmdResult r =
      run("render --views map,grid-values,grid-policy --size 640x400 --out " + path("vi.png"));
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(r.out, "wrote " + path("vi.png") +
                       " (640x400, views map,grid-values,grid-policy; value iteration: sweep 11 "
                       "(last change 0))\n");
  int w = 0, h = 0;
  std::vector<uint8_t> rgba;
  std::string error;
  ASSERT_TRUE(engine::readPng(path("vi.png"), w, h, rgba, error)) << error;
  EXPECT_EQ(w, 640);
  EXPECT_EQ(h, 400);
  r =
      run("render --map maps/grid6x6.json --views grid-q,grid-traces --algo q-lambda "
          "--episodes 5 --seed 3 --size 320x200 --out " +
          path("ql.png"));
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("Q(λ): episode 5, move "), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(path("ql.png")));
}

TEST_F(GridRenderCli, GridViewsRefuseWhatTheyCannotShow) {
  CmdResult r = run("render --views grid-q,robot --pose 1,1,0 --out " + path("x.png"));
  EXPECT_NE(r.code, 0);
  EXPECT_EQ(r.out,
            "rlpr-lab: --views: the grid views combine only with map (grid world mode has no "
            "robot)\n");
  r = run("render --views grid-values --run some/run --out " + path("x.png"));
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.out.find("--run: the grid views learn by themselves"), std::string::npos) << r.out;
  r = run("render --views grid-values --map maps/office.json --out " + path("x.png"));
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.out.find("maps/office.json: walls[2]"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(path("x.png")));
}

TEST_F(GridRenderCli, VideoOfALearningRun) {
  CmdResult r =
      run("video --views map,grid-q,grid-traces --algo q-lambda --episodes 2 --seed 2 "
          "--size 160x100 --fps 10 --title-seconds 0.3 --frame-per episode --out " +
          path("ql.mp4"));
  ASSERT_EQ(r.code, 0) << r.out;
  // 3 frames of the start, 2 episodes of 6 frames, 3 more of the end.
  EXPECT_EQ(r.out.rfind("wrote " + path("ql.mp4") +
                            " (160x100, 18 frames, 1.8 s at 10 fps; 3 "
                            "pictures, one per episode; Q(λ): episode 2, move ",
                        0),
            0u)
      << r.out;
  EXPECT_TRUE(fs::exists(path("ql.mp4")));
  r = run("video --out " + path("none.mp4"));
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.out.find("video: --run is required"), std::string::npos) << r.out;
}

}  // namespace
