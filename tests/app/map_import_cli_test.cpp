// `rlpr-lab map import --format ros` on a synthetic SLAM grid: the report, a valid map, the
// overlay picture, and errors that name the file and the flag without touching the output.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "rlpr_paths.h"
#include "tests/app/cli_run.h"
#include "tests/engine/map/slam_grid.h"

namespace fs = std::filesystem;

namespace {

using clitest::CmdResult;
using clitest::readAll;
using clitest::run;


class MapImportCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = clitest::freshTestDir("test-cli");
    const engine::test::SlamGrid s = engine::test::makeSlamGrid({});
    std::string error;
    ASSERT_TRUE(engine::test::writeSlamGrid(s.grid, yaml(), error)) << error;
    const engine::Region& g = s.truth.map.goals[0];
    std::ostringstream goal;
    goal << g.center.x() << "," << g.center.y() << "," << g.radius;
    goal_ = goal.str();
  }
  std::string yaml() const { return (dir_ / "slam.yaml").string(); }
  fs::path dir_;
  std::string goal_;
};

TEST_F(MapImportCli, ReportsTheCleaningAndWritesAValidMap) {
  const std::string out = (dir_ / "floor.json").string(), png = (dir_ / "walls.png").string();
  CmdResult r = run("map import --format ros " + yaml() + " --goal " + goal_ + " --out " + out +
                    " --overlay " + png);
  ASSERT_EQ(r.code, 0) << r.out;
  for (const char* part : {"tolerance 0.05 m", "gaps closed: ", "spikes dropped: ",
                           "clutter dropped: ", "boundary runs before simplification, "}) {
    EXPECT_NE(r.out.find(part), std::string::npos) << part << "\n" << r.out;
  }
  EXPECT_EQ(readAll(png).substr(1, 3), "PNG");
  const CmdResult v = run("map validate " + out);
  EXPECT_EQ(v.code, 0) << v.out;
  // A larger tolerance gives fewer walls.
  const std::string coarse = (dir_ / "coarse.json").string();
  CmdResult c = run("map import --format ros " + yaml() + " --goal " + goal_ + " --out " + coarse +
                    " --tolerance 0.2");
  ASSERT_EQ(c.code, 0) << c.out;
  // "wrote FILE: N walls" is the last line.
  auto walls = [](const std::string& text) {
    const size_t at = text.rfind(".json: ");
    return at == std::string::npos ? -1 : std::atoi(text.c_str() + at + 7);
  };
  EXPECT_GT(walls(c.out), 0) << c.out;
  EXPECT_LT(walls(c.out), walls(r.out));
}

TEST_F(MapImportCli, ErrorsNameTheFileAndFlagAndKeepTheOutput) {
  const std::string out = (dir_ / "floor.json").string();
  { std::ofstream(out) << "precious"; }
  CmdResult r = run("map import --format ros " + yaml() + " --goal 100,100,0.5 --out " + out);
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.out.find(yaml() + ": --goal 100,100,0.5: (100, 100) has no place for the robot"),
            std::string::npos)
      << r.out;
  r = run("map import --format ros " + yaml() + " --tolerance -1 --out " + out);
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.out.find(yaml() + ": --tolerance: must be a finite number >= 0"), std::string::npos)
      << r.out;
  r = run("map import --format ros " + yaml() + " --inside 1,x --out " + out);
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.out.find("--inside: expected X,Y in metres, got '1,x'"), std::string::npos) << r.out;
  r = run("map import --format ros " + yaml() + " --walls centre --tolerance 0.1 --out " + out);
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.out.find("--tolerance: applies to --walls boundary only"), std::string::npos)
      << r.out;
  { std::ofstream(yaml()) << "image: slam.pgm\norigin: [0, 0, 0]\n"; }
  r = run("map import --format ros " + yaml() + " --out " + out);
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.out.find("slam.yaml: missing key 'resolution'"), std::string::npos) << r.out;
  EXPECT_EQ(readAll(out), "precious");
}

// Import, then colour: the two commands that make a floor trainable with le-RLPR.
TEST_F(MapImportCli, LandmarksAutoColoursTheImportDeterministically) {
  const std::string plain = (dir_ / "plain.json").string();
  const std::string a = (dir_ / "a.json").string(), b = (dir_ / "b.json").string();
  ASSERT_EQ(run("map import --format ros " + yaml() + " --goal " + goal_ + " --out " + plain).code,
            0);
  CmdResult r = run("map landmarks --auto " + plain + " --out " + a + " --seed 2");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find(" rooms, "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(" with jambs), "), std::string::npos) << r.out;
  ASSERT_EQ(run("map landmarks --auto " + plain + " --out " + b + " --seed 2").code, 0);
  EXPECT_EQ(readAll(a), readAll(b));
  EXPECT_NE(readAll(a), readAll(plain));
  r = run("map validate " + a);
  EXPECT_EQ(r.code, 0) << r.out;
}

TEST_F(MapImportCli, LandmarksNeverOverwriteOnFailure) {
  const std::string plain = (dir_ / "plain.json").string(), out = (dir_ / "out.json").string();
  ASSERT_EQ(run("map import --format ros " + yaml() + " --out " + plain).code, 0);  // no goal
  { std::ofstream(out) << "precious"; }
  CmdResult r = run("map landmarks --auto " + plain + " --out " + out);
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.out.find(plain), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("goals"), std::string::npos) << r.out;
  ASSERT_EQ(run("map import --format ros " + yaml() + " --goal " + goal_ + " --out " + plain).code,
            0);
  r = run("map landmarks --auto " + plain + " --out " + out + " --colors 9");
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.out.find("--colors: 9 is outside [1, 7]"), std::string::npos) << r.out;
  r = run("map landmarks " + plain + " --out " + out);
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.out.find("give --auto"), std::string::npos) << r.out;
  EXPECT_EQ(readAll(out), "precious");
}

}  // namespace
