// rlpr-lab grid end to end: the JSON shape (row-major grids, row 0 at the top), the values
// and policy of value iteration on maps/grid6x6.json, learners agreeing with it, determinism,
// and the errors for bad flags and maps that are no grid.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "tests/app/cli_run.h"

namespace {

using clitest::CmdResult;
using clitest::run;

nlohmann::json gridJson(const std::string& args) {
  CmdResult r = run("grid --map maps/grid6x6.json --json " + args);
  EXPECT_EQ(r.code, 0) << r.out;
  auto j = nlohmann::json::parse(r.out, nullptr, false);
  EXPECT_FALSE(j.is_discarded()) << r.out;
  return j;
}

TEST(GridCli, ValueIterationJsonShape) {
  nlohmann::json j = gridJson("--algo value-iteration");
  EXPECT_EQ(j["algo"], "value-iteration");
  EXPECT_EQ(j["cols"], 6);
  EXPECT_EQ(j["rows"], 6);
  EXPECT_EQ(j["converged"], true);
  EXPECT_EQ(j["sweeps"], 11);  // the far corner is 10 moves away; one more sweep changes nothing
  EXPECT_EQ(j["actions"], nlohmann::json({"up", "right", "down", "left"}));
  for (const char* key : {"values", "policy", "q"}) {
    ASSERT_TRUE(j[key].is_array()) << key;
    ASSERT_EQ(j[key].size(), 6u) << key;
    for (const auto& row : j[key]) EXPECT_EQ(row.size(), 6u) << key;
  }
  ASSERT_EQ(j["arrows"].size(), 6u);
  for (const auto& q : j["q"][0]) EXPECT_EQ(q.size(), 4u);
  // Row 5 is the bottom row; the goal is its first cell. Entering it pays 100, so its right
  // neighbour has V = 100 and the next one 0.9 * 100.
  EXPECT_DOUBLE_EQ(j["values"][5][0].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(j["values"][5][1].get<double>(), 100.0);
  EXPECT_DOUBLE_EQ(j["values"][5][2].get<double>(), 90.0);
  EXPECT_NEAR(j["values"][0][5].get<double>(), 38.742049, 1e-6);  // 100 * 0.9^9
  EXPECT_EQ(j["policy"][5][0], "goal");
  EXPECT_EQ(j["policy"][5][1], "left");
  EXPECT_EQ(j["policy"][4][0], "down");
  // The top-left cell is 5 moves straight down from the goal.
  EXPECT_EQ(j["policy"][0][0], "down");
  // (1, 3) has the wall below it: left is its only best move; (3, 3) ties down and left.
  EXPECT_EQ(j["policy"][3][1], "left");
  EXPECT_EQ(j["policy"][3][3], "down+left");
  EXPECT_EQ(j["arrows"][5], "G←←←←←");
  EXPECT_EQ(j["arrows"][3], "↓←←*↓*");
  // Q(bottom row cell 1, left) = 100, Q(., up) = 0.9 * V(row 4, col 1) = 0.9 * 90.
  EXPECT_DOUBLE_EQ(j["q"][5][1][3].get<double>(), 100.0);
  EXPECT_DOUBLE_EQ(j["q"][5][1][0].get<double>(), 81.0);
}

TEST(GridCli, LearnersAgreeWithValueIterationAndRepeat) {
  for (const char* algo : {"q", "q-lambda"}) {
    nlohmann::json j = gridJson(std::string("--algo ") + algo + " --episodes 3000 --seed 1");
    EXPECT_EQ(j["algo"], algo);
    EXPECT_EQ(j["episodes"], 3000);
    EXPECT_EQ(j["agrees_with_value_iteration"]["cells"], 35);
    EXPECT_EQ(j["agrees_with_value_iteration"]["agree"], 35) << algo;
    EXPECT_EQ(j["policy"][5][0], "goal");
    EXPECT_EQ(gridJson(std::string("--algo ") + algo + " --episodes 3000 --seed 1"), j);
  }
  nlohmann::json other = gridJson("--algo q --episodes 1000 --seed 2");
  EXPECT_NE(other["moves"], gridJson("--algo q --episodes 1000 --seed 1")["moves"]);
}

TEST(GridCli, SlipLowersTheValues) {
  nlohmann::json j = gridJson("--slip 0.2");
  EXPECT_EQ(j["slip"], 0.2);
  // Next to the goal, 0.8 of the moves enter it and the rest slip away.
  EXPECT_LT(j["values"][5][1].get<double>(), 100.0);
  EXPECT_GT(j["values"][5][1].get<double>(), 80.0);
}

TEST(GridCli, TextOutputShowsTheGrids) {
  CmdResult r = run("grid --map maps/grid6x6.json");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("values (row 0 at the top):"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(" G ← ← ← ← ←"), std::string::npos) << r.out;
}

TEST(GridCli, BadInputFailsNamingTheFlagOrField) {
  CmdResult r = run("grid --map maps/grid6x6.json --slip 1");
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.out.find("--slip: must lie in [0, 1)"), std::string::npos) << r.out;
  r = run("grid --map maps/grid6x6.json --algo sarsa");
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.out.find("--algo"), std::string::npos) << r.out;
  r = run("grid --map maps/office.json");
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.out.find("maps/office.json: walls["), std::string::npos) << r.out;
  r = run("grid --map maps/grid6x6.json --cell 0.4");
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.out.find("an end is not a corner of the 0.4 m grid"), std::string::npos) << r.out;
  r = run("grid --map no/such/map.json");
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.out.find("no/such/map.json"), std::string::npos) << r.out;
}

TEST(GridCli, CensusSetsTheGridBesideTheRobot) {
  nlohmann::json j = gridJson("--census --census-cell 0.25 --headings 8");
  EXPECT_EQ(j["cell"], 0.25);
  EXPECT_EQ(j["headings"], 8);
  const auto& n = j["states"];
  EXPECT_EQ(n["grid_cells"], 36);
  EXPECT_EQ(n["metric_poses"], j["poses"]);
  EXPECT_GT(n["metric_tile_sets"].get<int>(), 36);
  EXPECT_LE(n["metric_tile_sets"].get<int>(), j["poses"].get<int>());
  EXPECT_GT(n["le_rlpr"].get<int>(), 36);
  EXPECT_LE(n["le_rlpr_structure"].get<int>(), n["le_rlpr"].get<int>());
  // The le-RLPR count is observe --census's on the same grid.
  CmdResult r = run("observe --map maps/grid6x6.json --census --cell 0.25 --headings 8 --json");
  ASSERT_EQ(r.code, 0) << r.out;
  auto o = nlohmann::json::parse(r.out);
  EXPECT_EQ(o["distinct"], n["le_rlpr"]);
  EXPECT_EQ(o["poses"], j["poses"]);
  EXPECT_EQ(o["distinct_structure"], n["le_rlpr_structure"]);
}

}  // namespace
