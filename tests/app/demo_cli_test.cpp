// rlpr-lab demo end to end: it trains, plots, renders and records as the commands it prints
// would, into one folder.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "tests/app/cli_run.h"

namespace {

namespace fs = std::filesystem;

TEST(DemoCli, WritesWhatTheCommandsItPrintsWrite) {
  const fs::path dir = clitest::freshTestDir("test-output/demo_cli");
  const fs::path out = dir / "demo";
  const clitest::CmdResult r = clitest::run(
      "demo tests/app/data/small_room.json --episodes 300 "
      "--video-episodes 1 --out " +
      out.string());
  ASSERT_EQ(r.code, 0) << r.out;
  // Every step, in order, with the command line it stands for.
  size_t at = 0;
  for (const char* step :
       {"$ rlpr-lab train --map tests/app/data/small_room.json", "$ rlpr-lab plot",
        "--metric steps", "--metric collision", "$ rlpr-lab render", "--views map,q",
        "--views map,decision", "$ rlpr-lab video", "demo done."}) {
    const size_t next = r.out.find(step, at);
    ASSERT_NE(next, std::string::npos) << step << "\n" << r.out;
    at = next;
  }
  for (const char* f :
       {"curve-success.png", "curve-steps.png", "curve-collision.png", "le-rlpr-explained.png",
        "q-field.png", "decision-states.png", "greedy-episodes.mp4", "le-rlpr-tstc/summary.json"})
    EXPECT_GT(fs::file_size(out / f), 0u) << f;
  // The run is the one `train` makes with the flags the demo printed.
  const fs::path again = dir / "again";
  const clitest::CmdResult t =
      clitest::run("train --map tests/app/data/small_room.json --out " + again.string() +
                   " --force --seed 1 --episodes 300 --quiet");
  ASSERT_EQ(t.code, 0) << t.out;
  EXPECT_EQ(clitest::readAll(out / "le-rlpr-tstc" / "eval.csv"),
            clitest::readAll(again / "eval.csv"));
  // A second plot of the same run is the same picture.
  const clitest::CmdResult p = clitest::run("plot --run " + (out / "le-rlpr-tstc").string() +
                                            " --metric success --out " + (dir / "p.png").string());
  ASSERT_EQ(p.code, 0) << p.out;
  EXPECT_EQ(clitest::readAll(out / "curve-success.png"), clitest::readAll(dir / "p.png"));
}

}  // namespace
