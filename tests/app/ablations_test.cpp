// Named ablations: each applies, resolves and builds a session on the small room whose observer
// has the dimensions the ablation promises; the census tells the ablations apart; unknown names
// are an error listing the known ones.
#include "app/lab/ablations.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>

#include "app/lab/session.h"
#include "app/lab/training.h"

namespace {

std::unique_ptr<lab::Session> sessionWith(const std::string& ablation) {
  lab::TrainConfig c;
  c.map = "tests/app/data/small_room.json";
  c.eval.starts = 1;
  std::string error;
  EXPECT_TRUE(lab::applyAblation(c, ablation, error)) << error;
  engine::Map map;
  EXPECT_TRUE(lab::loadConfigMap(c.map, map, error)) << error;
  auto s = lab::startRun(map, c, error);
  EXPECT_TRUE(s) << ablation << ": " << error;
  return s;
}

TEST(Ablations, EachBuildsASessionWithItsDimensions) {
  for (const lab::Ablation& a : lab::ablations()) {
    auto s = sessionWith(a.name);
    ASSERT_TRUE(s) << a.name;
    const rl::Schema& schema = s->observer().schema();
    size_t task = schema.taskDims.size(), structure = schema.structureDims.size();
    if (a.name.rfind("views-", 0) == 0) {
      EXPECT_EQ(task, static_cast<size_t>(a.name[6] - '0')) << a.name;
      EXPECT_EQ(structure, 13u) << a.name;
    } else if (a.name == "landmarks-2") {
      EXPECT_EQ(task, 8u);
      EXPECT_EQ(schema.names[1], "L1.2");
    } else if (a.name == "structure-only") {
      EXPECT_EQ(task, 0u);
      EXPECT_EQ(structure, 13u);
      EXPECT_EQ(std::string(rl::methodName(s->config().agent.method)), "plain");
    } else if (a.name == "task-only") {
      EXPECT_EQ(structure, 0u);
      EXPECT_EQ(task, 7u);
    }
  }
}

TEST(Ablations, ViewsSpreadOverTheFrontHalfOrTheFullCircle) {
  const double deg = std::acos(-1.0) / 180.0;
  auto s = sessionWith("views-5");
  EXPECT_NEAR(s->config().observer.viewFirst, -90 * deg, 1e-12);
  EXPECT_NEAR(s->config().observer.viewStep, 45 * deg, 1e-12);  // last view at +90°
  s = sessionWith("views-3-round");
  EXPECT_NEAR(s->config().observer.viewStep, 120 * deg, 1e-12);
  s = sessionWith("d-rlpr-5");
  EXPECT_EQ(s->config().observer.rlpr.dRlpr, 5.0);
  EXPECT_EQ(s->config().repr, rl::ObserverKind::kLeRlpr);
}

TEST(Ablations, CensusTellsThemApart) {
  std::set<size_t> distinct;
  for (const char* name : {"views-7", "views-3", "structure-only"}) {
    auto s = sessionWith(name);
    lab::ObservationCensus census;
    std::string error;
    ASSERT_TRUE(lab::observationCensus(s->perception(), 0.25, 12, census, error)) << error;
    distinct.insert(census.distinct);
    if (std::string(name) == "structure-only") {
      EXPECT_EQ(census.distinctTask, 1u);
    }
  }
  EXPECT_EQ(distinct.size(), 3u);
}

TEST(Ablations, UnknownNameListsTheKnownOnes) {
  lab::TrainConfig c;
  std::string error;
  EXPECT_FALSE(lab::applyAblation(c, "views-4", error));
  EXPECT_EQ(error.rfind("unknown ablation 'views-4' (known: views-7, views-5, views-3,", 0), 0u)
      << error;
}

// experiments/ablations.json: each group's axis `ablation` has one level per named ablation, of
// the same name, and each level's assignments give exactly the configuration of `--ablation NAME`.
TEST(Ablations, ExperimentFileLevelsAreTheAblations) {
  std::ifstream in("experiments/ablations.json");
  ASSERT_TRUE(in) << "experiments/ablations.json";
  std::stringstream text;
  text << in.rdbuf();
  const nlohmann::json file = nlohmann::json::parse(text.str());
  int groups = 0;
  for (const nlohmann::json& group : file.at("groups")) {
    ++groups;
    std::map<std::string, nlohmann::json> levels;
    for (const nlohmann::json& axis : group.at("axes")) {
      ASSERT_EQ(axis.at("name"), "ablation");
      for (const nlohmann::json& level : axis.at("levels"))
        levels[level.at("name").get<std::string>()] = level.value("set", nlohmann::json::object());
    }
    EXPECT_EQ(levels.size(), lab::ablations().size()) << group.at("name");
    for (const lab::Ablation& a : lab::ablations()) {
      const std::string& levelName = a.name;
      auto it = levels.find(levelName);
      ASSERT_NE(it, levels.end()) << group.at("name") << ": no level " << levelName;
      lab::TrainConfig byName, byFile;
      std::string error;
      ASSERT_TRUE(lab::applyAblation(byName, a.name, error)) << error;
      for (const auto& [path, value] : it->second.items()) {
        const std::string v = value.is_string() ? value.get<std::string>() : value.dump();
        ASSERT_TRUE(lab::setConfigField(byFile, path + "=" + v, error)) << error;
      }
      EXPECT_EQ(lab::configToJson(byFile), lab::configToJson(byName))
          << group.at("name") << "/" << levelName;
    }
  }
  EXPECT_EQ(groups, 2);
}

}  // namespace
