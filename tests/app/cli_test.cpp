// End-to-end runs of the rlpr-lab binary on a small map.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "tests/app/cli_run.h"
#include "rlpr_paths.h"

namespace fs = std::filesystem;

namespace {

using clitest::CmdResult;
using clitest::readAll;
using clitest::run;


class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = clitest::freshTestDir("test-cli");
  }
  std::string trainSmall(const std::string& name, const std::string& extra = "") {
    std::string out = (dir_ / name).string();
    CmdResult r = run("train --map tests/app/data/small_room.json --episodes 300 --seed 3 "
                "--set eval.every=100 --set eval.starts=20 --quiet --out " + out + " " + extra);
    EXPECT_EQ(r.code, 0) << r.out;
    return out;
  }
  fs::path dir_;
};

TEST_F(Cli, TrainWritesTheRunFolder) {
  std::string out = trainSmall("run");
  for (const char* f : {"config.json", "map.json", "episodes.csv", "eval.csv", "agent.bin",
                        "agent.csv", "summary.json"})
    EXPECT_TRUE(fs::exists(fs::path(out) / f)) << f;
  std::string episodes = readAll(fs::path(out) / "episodes.csv");
  EXPECT_EQ(episodes.rfind("episode,return,steps,success,collision,epsilon,states_seen,wall_s\n", 0), 0u);
  EXPECT_EQ(std::count(episodes.begin(), episodes.end(), '\n'), 301);
  std::string eval = readAll(fs::path(out) / "eval.csv");
  EXPECT_EQ(std::count(eval.begin(), eval.end(), '\n'), 5);  // header + episodes 0,100,200,300
  auto summary = nlohmann::json::parse(readAll(fs::path(out) / "summary.json"));
  EXPECT_EQ(summary["episodes"], 300);
  EXPECT_EQ(summary["method"], "tstc");
}

TEST_F(Cli, SameSeedSameCurve) {
  std::string a = trainSmall("a"), b = trainSmall("b");
  EXPECT_EQ(readAll(fs::path(a) / "eval.csv"), readAll(fs::path(b) / "eval.csv"));
  std::string ea = readAll(fs::path(a) / "episodes.csv"), eb = readAll(fs::path(b) / "episodes.csv");
  // wall_s differs; compare everything before it.
  auto strip = [](const std::string& s) {
    std::stringstream in(s), out;
    std::string line;
    while (std::getline(in, line)) out << line.substr(0, line.rfind(',')) << "\n";
    return out.str();
  };
  EXPECT_EQ(strip(ea), strip(eb));
}

TEST_F(Cli, RerunningTheConfigReproducesTheRun) {
  std::string a = trainSmall("a");
  std::string b = (dir_ / "b").string();
  // config.json carries the version and map hash keys: strip them to use it as --config input.
  auto cfg = nlohmann::ordered_json::parse(readAll(fs::path(a) / "config.json"));
  cfg.erase("rlpr_lab_version");
  cfg.erase("map_sha256");
  std::ofstream((dir_ / "cfg.json")) << cfg.dump(2);
  CmdResult r = run("train --config " + (dir_ / "cfg.json").string() + " --quiet --out " + b);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(readAll(fs::path(a) / "eval.csv"), readAll(fs::path(b) / "eval.csv"));
}

TEST_F(Cli, EvalReadsTheRun) {
  std::string out = trainSmall("run");
  CmdResult r = run("eval --run " + out + " --starts 10 --json");
  ASSERT_EQ(r.code, 0) << r.out;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["starts"], 10);
  EXPECT_GE(j["success_rate"].get<double>(), 0.0);
  EXPECT_LE(j["success_rate"].get<double>(), 1.0);
}

TEST_F(Cli, RefusesToOverwriteARun) {
  std::string out = trainSmall("run");
  std::string before = readAll(fs::path(out) / "eval.csv");
  CmdResult r = run("train --map tests/app/data/small_room.json --episodes 5 --quiet --out " + out);
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.out.find("already holds a run"), std::string::npos) << r.out;
  EXPECT_EQ(readAll(fs::path(out) / "eval.csv"), before);
}

TEST_F(Cli, BadInputIsAClearError) {
  std::string out = (dir_ / "x").string();
  CmdResult r = run("train --repr coords --episodes 5 --quiet --out " + out);
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.out.find("repr: 'coords' is not one of"), std::string::npos) << r.out;
  r = run("train --set agent.alpha=3 --episodes 5 --quiet --out " + out);
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.out.find("agent.alpha: 3 is outside [1e-09, 1]"), std::string::npos) << r.out;
  r = run("train --map no/such/map.json --episodes 5 --quiet --out " + out);
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.out.find("no/such/map.json"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(fs::path(out) / "config.json"));
}

TEST_F(Cli, TruncatedTableIsRefused) {
  std::string out = trainSmall("run");
  fs::path bin = fs::path(out) / "agent.bin";
  fs::resize_file(bin, fs::file_size(bin) / 2);
  CmdResult r = run("eval --run " + out);
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.out.find("agent.bin"), std::string::npos) << r.out;
}

TEST_F(Cli, RunOfAnotherVersionIsRefused) {
  std::string out = trainSmall("run");
  fs::path cfg = fs::path(out) / "config.json";
  auto j = nlohmann::ordered_json::parse(readAll(cfg));
  j["rlpr_lab_version"] = "0.0.1";
  std::ofstream(cfg) << j.dump(2);
  CmdResult r = run("eval --run " + out);
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.out.find("written by rlpr-lab 0.0.1"), std::string::npos) << r.out;
}

TEST_F(Cli, ObserveJsonHasTheTeachingKeys) {
  CmdResult r = run("observe --map tests/app/data/small_room.json --pose 1.0,1.0,0 --json");
  ASSERT_EQ(r.code, 0) << r.out;
  auto j = nlohmann::json::parse(r.out);
  for (const char* k : {"colors", "rlpr", "observation", "state_id", "segments"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_EQ(j["colors"].size(), 7u);
  EXPECT_EQ(j["rlpr"].size(), 13u);
  EXPECT_EQ(j["observation"].size(), 20u);
  // Heading +x from (1, 1): the first wall ahead is the partition at x = 3 (colour 5).
  EXPECT_EQ(j["colors"][3], 5);
}

TEST_F(Cli, ObserveRejectsABadPose) {
  CmdResult r = run("observe --map tests/app/data/small_room.json --pose 1.0,abc,0");
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.out.find("--pose: 'abc' is not a number"), std::string::npos) << r.out;
}

// The census counts what the observer makes of the whole room: the structure part alone has
// far fewer values than the observations, le-RLPR's observations are (task, structure) pairs,
// and the metric baseline has nothing discrete to count.
TEST_F(Cli, ObserveCensusCountsTheRoomsObservations) {
  CmdResult r = run("observe --map tests/app/data/small_room.json --census --cell 0.25 "
                    "--headings 12 --json");
  ASSERT_EQ(r.code, 0) << r.out;
  auto j = nlohmann::json::parse(r.out);
  const size_t poses = j["poses"], distinct = j["distinct"], task = j["distinct_task"],
               structure = j["distinct_structure"], single = j["singletons"];
  EXPECT_GT(poses, 12u * 100u);  // > 100 free cells of 0.25 m in a 6 x 3 m room
  EXPECT_EQ(poses % 12, 0u);
  EXPECT_LE(distinct, poses);
  EXPECT_LE(single, distinct);
  EXPECT_LE(task, distinct);
  EXPECT_LT(structure, distinct);
  EXPECT_LE(distinct, task * structure);
  EXPECT_GT(structure, 5u);  // corners, walls on each side, open floor
  // The structure-only representation (RLPR) sees exactly the structure parts.
  CmdResult rr = run("observe --map tests/app/data/small_room.json --census --cell 0.25 "
                     "--headings 12 --repr rlpr --json");
  ASSERT_EQ(rr.code, 0) << rr.out;
  EXPECT_EQ(nlohmann::json::parse(rr.out)["distinct"].get<size_t>(), structure);
  CmdResult m = run("observe --map tests/app/data/small_room.json --census --repr metric");
  EXPECT_NE(m.code, 0);
  EXPECT_NE(m.out.find("census: representation metric has no discrete observations to count"),
            std::string::npos)
      << m.out;
  CmdResult both = run("observe --map tests/app/data/small_room.json --census --pose 1,1,0");
  EXPECT_NE(both.code, 0);
  EXPECT_NE(both.out.find("give exactly one of --pose, --census, --agreement and --aliasing"),
            std::string::npos)
      << both.out;
}

TEST_F(Cli, ObserveAliasingRunsTheOracleAndItsImitation) {
  CmdResult r = run("observe --map tests/app/data/small_room.json --aliasing --starts 30 "
                    "--rounds 2 --round-starts 60 --seed 3 --json");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["rounds"], 2);
  EXPECT_EQ(j["round_starts"], 60);
  EXPECT_EQ(j["seed"], 3);
  EXPECT_EQ(j["starts"], 30);
  EXPECT_GE(j["oracle"]["success"].get<double>(), 0.9);
  EXPECT_GE(j["oracle"]["path_ratio"].get<double>(), 1.0);
  EXPECT_GT(j["labels"].get<size_t>(), j["distinct"].get<size_t>());
  EXPECT_TRUE(j["imitation"].contains("unseen_decisions"));
  CmdResult text = run("observe --map tests/app/data/small_room.json --aliasing --starts 10 "
                       "--rounds 1 --round-starts 20");
  ASSERT_EQ(text.code, 0) << text.out;
  EXPECT_NE(text.out.find("oracle imitated"), std::string::npos) << text.out;
  CmdResult metric = run("observe --map tests/app/data/small_room.json --aliasing --repr metric");
  EXPECT_NE(metric.code, 0);
  EXPECT_NE(metric.out.find("aliasing: representation metric"), std::string::npos) << metric.out;
}

// An evaluation without a successful episode has no mean steps and no path ratio: empty cells in
// eval.csv and eval_summary.csv, null in summary.json, eval --json and transfer.json; never 0.
TEST_F(Cli, NoSuccessGivesNoStepsAndNoPathRatioAnywhere) {
  // One step per episode: no test start of the small room is that close to the goal.
  const std::string never = " --set episode.max_steps=1 --set eval.starts=10 --quiet ";
  const std::string out = (dir_ / "run").string();
  CmdResult r = run("train --map tests/app/data/small_room.json --episodes 0" + never +
                    "--out " + out);
  ASSERT_EQ(r.code, 0) << r.out;
  const std::string eval = readAll(fs::path(out) / "eval.csv");
  EXPECT_EQ(eval.rfind("episode,success_rate,collision_rate,mean_steps,mean_return,states_seen,"
                       "path_ratio,successes,starts\n", 0), 0u);
  const std::string row = eval.substr(eval.find('\n') + 1);
  EXPECT_EQ(row.rfind("0,0,0,,", 0), 0u) << row;
  EXPECT_NE(row.find(",,0,10\n"), std::string::npos) << row;  // path_ratio empty, 0 of 10
  auto summary = nlohmann::json::parse(readAll(fs::path(out) / "summary.json"));
  EXPECT_TRUE(summary["mean_steps"].is_null());
  EXPECT_TRUE(summary["path_ratio"].is_null());
  EXPECT_EQ(summary["successes"], 0);
  EXPECT_EQ(summary["starts"], 10);
  EXPECT_EQ(summary["episodes_budget"], 0);
  EXPECT_EQ(summary["last_eval_episode"], 0);

  r = run("eval --run " + out + " --json");
  ASSERT_EQ(r.code, 0) << r.out;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["path_ratio"].is_null());
  EXPECT_TRUE(j["mean_steps"].is_null());
  r = run("eval --run " + out);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("success 0.0 % (0), collisions "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(", no successful episode\n"), std::string::npos) << r.out;

  const std::string multi = (dir_ / "multi").string();
  r = run("train --map tests/app/data/small_room.json --episodes 0 --runs 2" + never + "--out " +
          multi);
  ASSERT_EQ(r.code, 0) << r.out;
  const std::string sum = readAll(fs::path(multi) / "eval_summary.csv");
  EXPECT_NE(sum.find("steps_mean,steps_sd,states_mean,path_ratio_mean,path_ratio_sd,steps_runs,"
                     "path_ratio_runs\n"),
            std::string::npos);
  EXPECT_NE(sum.find(",,,0,,,0,0\n"), std::string::npos) << sum;  // 0 steps, 0 states, 0 runs

  r = run("transfer --from " + out + " --map tests/app/data/small_room_unseen.json --episodes 0 "
          "--quiet --out " + (dir_ / "transfer").string());
  ASSERT_EQ(r.code, 0) << r.out;
  auto t = nlohmann::json::parse(readAll(dir_ / "transfer" / "transfer.json"));
  EXPECT_TRUE(t["zero_shot"]["transferred"]["path_ratio"].is_null());
  EXPECT_TRUE(t["zero_shot"]["untrained"]["path_ratio"].is_null());
  EXPECT_EQ(t["zero_shot"]["untrained"]["successes"], 0);
}

// observe --agreement: JSON with the shares, per bit, and the noise asked for.
TEST_F(Cli, ObserveAgreementReportsSharesPerBit) {
  CmdResult r = run("observe --map tests/app/data/small_room.json --agreement --cell 0.5 "
                    "--headings 4 --laser-noise 0.02 --json");
  ASSERT_EQ(r.code, 0) << r.out;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["laser_range_noise"], 0.02);
  EXPECT_EQ(j["headings"], 4);
  EXPECT_GT(j["poses"].get<int>(), 50);
  ASSERT_EQ(j["bits"].size(), 13u);
  EXPECT_EQ(j["bits"][0]["region"], "R1");
  const double all = j["all_equal_share"].get<double>();
  EXPECT_GT(all, 0.0);
  EXPECT_LE(all, j["bits"][12]["equal_share"].get<double>());
  CmdResult text = run("observe --map tests/app/data/small_room.json --agreement --cell 0.5 "
                       "--headings 4");
  ASSERT_EQ(text.code, 0) << text.out;
  EXPECT_NE(text.out.find("all bits equal at "), std::string::npos) << text.out;
}

TEST_F(Cli, SeveralRunsWriteMeanAndSpread) {
  std::string out = (dir_ / "multi").string();
  CmdResult r = run("train --map tests/app/data/small_room.json --episodes 100 --seed 3 --runs 3 "
              "--set eval.every=50 --set eval.starts=10 --quiet --out " + out);
  ASSERT_EQ(r.code, 0) << r.out;
  for (int i = 0; i < 3; ++i)
    EXPECT_TRUE(fs::exists(fs::path(out) / ("run-" + std::to_string(i)) / "eval.csv"));
  std::string s = readAll(fs::path(out) / "eval_summary.csv");
  EXPECT_EQ(s.rfind("episode,runs,success_mean,success_sd", 0), 0u);
  EXPECT_EQ(std::count(s.begin(), s.end(), '\n'), 4);
}

// The build tree's binary finds the shipped data through the file rlpr-lab-data next to it, from
// any working folder (README.md "Install"); a file of the working folder wins over a shipped one.
TEST_F(Cli, ShippedNamesResolveFromAnyFolder) {
  CmdResult r = run("map validate maps/office.json", "", dir_.string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("maps/office.json: ok"), std::string::npos) << r.out;
  r = run("experiment run claim2 --quick --dry-run --out " + (dir_ / "claim2").string(), "",
          dir_.string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find(" cells (0 done"), std::string::npos) << r.out;
  fs::create_directories(dir_ / "maps");
  std::ofstream(dir_ / "maps" / "office.json") << "{\"format\": \"rlpr-map\", \"version\": 1}\n";
  r = run("map validate maps/office.json", "", dir_.string());
  EXPECT_NE(r.code, 0) << r.out;
  r = run("map validate maps/no-such-map.json", "", dir_.string());
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.out.find("not in the working folder, nor in the data folder"), std::string::npos)
      << r.out;
}

// RLPR_DATA_DIR wins over the build tree; one that is no folder is an error naming it.
TEST_F(Cli, RlprDataDirIsUsedAndAMissingOneIsAnError) {
  fs::create_directories(dir_ / "data" / "maps");
  fs::copy_file(fs::path(RLPR_SOURCE_DIR) / "maps" / "grid6x6.json",
                dir_ / "data" / "maps" / "mine.json");
  CmdResult r = run("map validate maps/mine.json", "RLPR_DATA_DIR=" + (dir_ / "data").string(),
                    dir_.string());
  EXPECT_EQ(r.code, 0) << r.out;
  r = run("map validate maps/office.json", "RLPR_DATA_DIR=" + (dir_ / "data").string(),
          dir_.string());
  EXPECT_NE(r.code, 0) << r.out;
  const std::string missing = (dir_ / "nowhere").string();
  r = run("map validate maps/office.json", "RLPR_DATA_DIR=" + missing, dir_.string());
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("RLPR_DATA_DIR='" + missing + "': no such folder"), std::string::npos)
      << r.out;
}

}  // namespace

namespace {

// `map generate`: the same seed writes the same bytes, the map validates, bad flags name
// themselves; `map info --cap` prints the episode cap of the rule.
TEST_F(Cli, MapGenerateIsDeterministicAndValidates) {
  const std::string a = (dir_ / "a.json").string(), b = (dir_ / "b.json").string();
  CmdResult r = run("map generate --seed 4 --size 30x15 --density 0.5 --out " + a);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("episode cap: episode.max_steps="), std::string::npos) << r.out;
  ASSERT_EQ(run("map generate --seed 4 --size 30x15 --density 0.5 --out " + b).code, 0);
  EXPECT_EQ(readAll(a), readAll(b));
  r = run("map validate " + a);
  EXPECT_EQ(r.code, 0) << r.out;
  r = run("map info --cap " + a);
  EXPECT_NE(r.out.find("episode cap: episode.max_steps="), std::string::npos) << r.out;
  r = run("map generate --size 30by15 --out " + a);
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.out.find("--size: expected WIDTHxHEIGHT"), std::string::npos) << r.out;
  r = run("map generate --size 8x15 --out " + a);
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.out.find("--size: width: 8 is outside [12, 100]"), std::string::npos) << r.out;
}

// simulate writes its CSV through engine/io: whole, repeatable, and nothing else in the folder;
// an unwritable --out fails naming it and leaves no temporary file.
TEST_F(Cli, SimulateWritesItsCsvWhole) {
  const std::string a = (dir_ / "a.csv").string(), b = (dir_ / "b.csv").string();
  const std::string args = "simulate --map tests/app/data/small_room.json --episodes 2 --seed 5 ";
  CmdResult r = run(args + "--out " + a);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("of 2 episodes to " + a), std::string::npos) << r.out;
  const std::string csv = readAll(a);
  ASSERT_FALSE(csv.empty());
  EXPECT_EQ(csv.rfind("episode,step,x,y,theta_deg,action,reward,collision,goal,c1,", 0), 0u);
  EXPECT_EQ(csv.back(), '\n');
  ASSERT_EQ(run(args + "--quiet --out " + b).code, 0);
  EXPECT_EQ(readAll(b), csv);
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir_)) names.insert(e.path().filename().string());
  EXPECT_EQ(names, (std::set<std::string>{"a.csv", "b.csv"}));
  // Under a regular file: ENOTDIR, even for root.
  const std::string bad = a + "/c.csv";
  r = run(args + "--out " + bad);
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.out.find(bad + ": cannot write: Not a directory"), std::string::npos) << r.out;
  EXPECT_EQ(readAll(a), csv);
  names.clear();
  for (const auto& e : fs::directory_iterator(dir_)) names.insert(e.path().filename().string());
  EXPECT_EQ(names, (std::set<std::string>{"a.csv", "b.csv"}));
}

// maps/sweep: scripts/gen_sweep.sh regenerates every floor of maps/sweep/sweep.txt with the same
// bytes, and experiments/sweep.json caps each training level at the floor's episode cap (the
// rule of maps/README.md, printed by the script).
TEST_F(Cli, SweepFloorsRegenerate) {
  const std::string script = std::string(RLPR_SOURCE_DIR) + "/scripts/gen_sweep.sh";
  const std::string cmd = script + " " + RLPR_CLI + " " + dir_.string() + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  ASSERT_NE(p, nullptr);
  std::string out;
  std::array<char, 4096> buf;
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) out.append(buf.data(), n);
  ASSERT_EQ(pclose(p), 0) << out;
  // "wrote DIR/NAME.json: NAME, ...\nepisode cap: episode.max_steps=N (...)"
  std::map<std::string, int> caps;
  std::istringstream lines(out);
  std::string line, name;
  while (std::getline(lines, line)) {
    if (line.rfind("wrote ", 0) == 0) {
      const size_t colon = line.find(": ");
      name = fs::path(line.substr(6, colon - 6)).stem().string();
    } else if (line.rfind("episode cap: episode.max_steps=", 0) == 0) {
      caps[name] = std::stoi(line.substr(31));
    }
  }
  ASSERT_EQ(caps.size(), 9u) << out;
  const fs::path shipped = fs::path(RLPR_SOURCE_DIR) / "maps" / "sweep";
  for (const auto& [floor, cap] : caps)
    EXPECT_EQ(readAll(dir_ / (floor + ".json")), readAll(shipped / (floor + ".json"))) << floor;
  const nlohmann::json exp =
      nlohmann::json::parse(readAll(fs::path(RLPR_SOURCE_DIR) / "experiments" / "sweep.json"));
  std::set<std::string> used;
  for (const nlohmann::json& group : exp.at("groups")) {
    if (group.value("kind", "train") != "train") continue;
    for (const nlohmann::json& axis : group.at("axes"))
      for (const nlohmann::json& level : axis.at("levels")) {
        const nlohmann::json set = level.value("set", nlohmann::json::object());
        if (!set.contains("map")) continue;
        const std::string floor = fs::path(set.at("map").get<std::string>()).stem().string();
        ASSERT_TRUE(caps.count(floor)) << floor;
        EXPECT_EQ(set.at("episode.max_steps").get<int>(), caps[floor]) << floor;
        used.insert(floor);
      }
  }
  EXPECT_EQ(used.size(), caps.size());
}

// observe --census takes named ablations and --set: the structure-only census counts exactly
// the structure parts; an unknown ablation is an error naming the flag.
TEST_F(Cli, ObserveCensusTakesAblations) {
  CmdResult r =
      run("observe --map tests/app/data/small_room.json --census --cell 0.25 "
          "--headings 12 --json --ablation structure-only");
  ASSERT_EQ(r.code, 0) << r.out;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["repr"], "rlpr");
  EXPECT_EQ(j["distinct"], j["distinct_structure"]);
  r =
      run("observe --map tests/app/data/small_room.json --census --cell 0.25 --headings 12 "
          "--json --ablation views-3 --set rlpr.d_rlpr=1.5");
  ASSERT_EQ(r.code, 0) << r.out;
  r = run("observe --census --ablation views-4");
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.out.find("--ablation: unknown ablation 'views-4'"), std::string::npos) << r.out;
}

}  // namespace
