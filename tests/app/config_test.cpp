#include "app/lab/config.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "app/lab/sha256.h"

namespace {

TEST(Config, JsonRoundTripKeepsEveryField) {
  lab::TrainConfig c;
  c.seed = 42;
  c.episodes = 123;
  c.agent.alpha = 0.25;
  c.motion.zeta = 0.05;
  c.observer.rlpr.dRlpr = 3.0;
  c.sensors.visibility = engine::Visibility::kAll;
  c.agent.tiles.widths[2] = 15.0 * 3.14159265358979323846 / 180.0;
  c.sitsa.minVisits = 7;
  std::string json = lab::configToJson(c);
  lab::TrainConfig d;
  std::string error;
  ASSERT_TRUE(lab::configFromJson(json, "x.json", d, error)) << error;
  EXPECT_EQ(lab::configToJson(d), json);
  EXPECT_EQ(d.seed, 42u);
  EXPECT_EQ(d.episodes, 123);
  EXPECT_DOUBLE_EQ(d.agent.alpha, 0.25);
  EXPECT_EQ(d.sensors.visibility, engine::Visibility::kAll);
  EXPECT_NEAR(d.agent.tiles.widths[2], c.agent.tiles.widths[2], 1e-12);
  EXPECT_EQ(d.sitsa.minVisits, 7);
}

TEST(Config, DefaultsAreTheSpecDefaults) {
  lab::TrainConfig c;
  EXPECT_EQ(c.repr, rl::ObserverKind::kLeRlpr);
  EXPECT_EQ(c.method, std::nullopt);  // auto
  EXPECT_DOUBLE_EQ(c.agent.alpha, 0.1);
  EXPECT_DOUBLE_EQ(c.agent.gamma, 0.98);
  EXPECT_DOUBLE_EQ(c.agent.lambda, 0.9);
  EXPECT_DOUBLE_EQ(c.agent.epsilon, 0.15);
  EXPECT_DOUBLE_EQ(c.motion.zeta, 0.1);
  EXPECT_DOUBLE_EQ(c.observer.rlpr.dRlpr, 2.5);
  EXPECT_EQ(c.episode.maxSteps, 1500);
  EXPECT_EQ(c.agent.tiles.numTilings, 10);
  EXPECT_DOUBLE_EQ(c.sitsa.certThreshold, 0.9);
  EXPECT_EQ(c.sitsa.minSamples, 5);
}

struct BadConfig {
  const char* json;
  const char* message;
};

class ConfigErrors : public ::testing::TestWithParam<BadConfig> {};

TEST_P(ConfigErrors, NameTheFieldAndSource) {
  lab::TrainConfig c;
  std::string error;
  EXPECT_FALSE(lab::configFromJson(GetParam().json, "cfg.json", c, error));
  EXPECT_EQ(error, GetParam().message);
}

INSTANTIATE_TEST_SUITE_P(
    All, ConfigErrors,
    ::testing::Values(
        BadConfig{R"({"agent": {"alpha": 1.5}})",
                  "cfg.json: agent.alpha: 1.5 is outside [1e-09, 1]"},
        BadConfig{R"({"agent": {"alpah": 0.1}})", "cfg.json: agent.alpah: unknown key"},
        BadConfig{R"({"repr": "coords"})",
                  "cfg.json: repr: 'coords' is not one of le-rlpr, rlpr, task-space, "
                  "point-landmarks, metric"},
        BadConfig{R"({"method": "tsc"})",
                  "cfg.json: method: 'tsc' is not one of auto, tstc, plain, tiles, acmac, grid"},
        BadConfig{R"({"method": 3})", "cfg.json: method: expected a string"},
        BadConfig{R"({"episodes": -3})", "cfg.json: episodes: -3 is outside [0, 100000000]"},
        BadConfig{R"({"episodes": 2.5})", "cfg.json: episodes: expected an integer"},
        BadConfig{R"({"motion": 3})", "cfg.json: motion: expected an object"},
        BadConfig{R"({"sensors": {"visibility": "some"}})",
                  "cfg.json: sensors.visibility: 'some' is not one of visible, all"},
        BadConfig{R"({"episode": {"collision_terminal": 1}})",
                  "cfg.json: episode.collision_terminal: expected true or false"},
        BadConfig{R"({"seed": -1})", "cfg.json: seed: expected a non-negative integer"},
        BadConfig{R"({"sitsa": {"min_visits": 0}})",
                  "cfg.json: sitsa.min_visits: 0 is outside [1, 1000000000]"},
        BadConfig{R"([1, 2])", "cfg.json: expected a JSON object"}));

TEST(Config, BadJsonSyntaxNamesTheFile) {
  lab::TrainConfig c;
  std::string error;
  EXPECT_FALSE(lab::configFromJson("{\"seed\": ", "cfg.json", c, error));
  EXPECT_EQ(error.rfind("cfg.json: not valid JSON", 0), 0u) << error;
}

// Found by fuzz/fuzz_config: a number beyond double made nlohmann throw out_of_range (not a
// parse_error), which escaped configFromJson and ended the process.
TEST(Config, NumberOverflowIsAnErrorNamingTheFile) {
  lab::TrainConfig c;
  std::string error;
  EXPECT_FALSE(lab::configFromJson(R"({"agent": {"alpha": 1e400}})", "cfg.json", c, error));
  EXPECT_EQ(error.rfind("cfg.json: not valid JSON", 0), 0u) << error;
  EXPECT_FALSE(lab::configFromJson("777777777677777e77777777777", "cfg.json", c, error));
  EXPECT_EQ(error.rfind("cfg.json: not valid JSON", 0), 0u) << error;
}

TEST(Config, FailedReadLeavesConfigUntouched) {
  lab::TrainConfig c;
  c.seed = 7;
  std::string error;
  EXPECT_FALSE(lab::configFromJson(R"({"seed": 9, "agent": {"gamma": 2}})", "c", c, error));
  EXPECT_EQ(c.seed, 7u);
}

TEST(Config, SetFieldByPath) {
  lab::TrainConfig c;
  std::string error;
  ASSERT_TRUE(lab::setConfigField(c, "agent.lambda=0.5", error)) << error;
  EXPECT_DOUBLE_EQ(c.agent.lambda, 0.5);
  ASSERT_TRUE(lab::setConfigField(c, "sensors.visibility=all", error)) << error;
  EXPECT_EQ(c.sensors.visibility, engine::Visibility::kAll);
  EXPECT_FALSE(lab::setConfigField(c, "agent.nope=1", error));
  EXPECT_EQ(error, "--set: no configuration field 'agent.nope' (see --help-config for the list)");
  EXPECT_FALSE(lab::setConfigField(c, "agent.gamma=7", error));
  EXPECT_EQ(error, "--set: agent.gamma: 7 is outside [0, 1]");
  EXPECT_FALSE(lab::setConfigField(c, "agent.gamma", error));
  EXPECT_EQ(error, "--set: expected PATH=VALUE, got 'agent.gamma'");
}

TEST(Config, ResolveChoosesMethodAndRejectsMismatches) {
  std::string error;
  lab::TrainConfig c;
  ASSERT_TRUE(lab::resolveConfig(c, error));
  EXPECT_EQ(std::string(rl::methodName(c.agent.method)), "tstc");
  c.repr = rl::ObserverKind::kMetric;
  ASSERT_TRUE(lab::resolveConfig(c, error));
  EXPECT_EQ(std::string(rl::methodName(c.agent.method)), "tiles");
  c.method = rl::Method::kTstc;
  EXPECT_FALSE(lab::resolveConfig(c, error));
  c.repr = rl::ObserverKind::kTaskSpace;
  EXPECT_FALSE(lab::resolveConfig(c, error));
  EXPECT_NE(error.find("use --method plain"), std::string::npos);
  c.method = rl::Method::kPlain;
  EXPECT_TRUE(lab::resolveConfig(c, error));
  // The metric baselines: tiles, acmac and grid on metric only.
  c.method = rl::Method::kGrid;
  EXPECT_FALSE(lab::resolveConfig(c, error));
  EXPECT_EQ(error, "method grid needs the continuous repr metric, not task-space");
  c.repr = rl::ObserverKind::kMetric;
  for (rl::Method m : {rl::Method::kTiles, rl::Method::kAcmac, rl::Method::kGrid}) {
    c.method = m;
    ASSERT_TRUE(lab::resolveConfig(c, error)) << error;
    EXPECT_EQ(c.agent.method, m);
  }
  c.method = rl::Method::kPlain;
  EXPECT_FALSE(lab::resolveConfig(c, error));
  EXPECT_EQ(error,
            "method plain does not fit repr metric (continuous x, y, θ): use tiles, acmac or grid");
}

TEST(Config, DescribeListsEveryPath) {
  std::string d = lab::describeConfig(lab::TrainConfig{});
  EXPECT_NE(d.find("agent.alpha = 0.1"), std::string::npos);
  EXPECT_NE(d.find("rlpr.d_rlpr = 2.5"), std::string::npos);
  EXPECT_NE(d.find("sensors.visibility = \"visible\""), std::string::npos);
}

// repr and method are parsed once, by the field description: their names in, the enums out.
TEST(Config, SetValueParsesReprAndMethodNames) {
  lab::TrainConfig c;
  std::string error;
  ASSERT_TRUE(lab::setConfigValue(c, "repr", "metric", error)) << error;
  EXPECT_EQ(c.repr, rl::ObserverKind::kMetric);
  ASSERT_TRUE(lab::setConfigValue(c, "method", "acmac", error)) << error;
  EXPECT_EQ(c.method, rl::Method::kAcmac);
  ASSERT_TRUE(lab::setConfigValue(c, "method", "auto", error)) << error;
  EXPECT_EQ(c.method, std::nullopt);
  EXPECT_FALSE(lab::setConfigValue(c, "repr", "coords", error));
  EXPECT_EQ(error,
            "repr: 'coords' is not one of le-rlpr, rlpr, task-space, point-landmarks, metric");
  EXPECT_EQ(c.repr, rl::ObserverKind::kMetric);
  EXPECT_FALSE(lab::setConfigValue(c, "represent", "metric", error));
  EXPECT_EQ(error, "no configuration field 'represent' (see --help-config for the list)");
  for (const auto& n : lab::methodChoiceNames())
    EXPECT_EQ(lab::methodChoiceName(n.value), std::string(n.name));
  EXPECT_EQ(rl::namesOf(lab::methodChoiceNames()),
            (std::vector<std::string>{"auto", "tstc", "plain", "tiles", "acmac", "grid"}));
}

// config.json and the experiment runner's cell keys (a hash of the resolved configuration's JSON)
// depend on this text byte for byte: the SHA-256 of configToJson for each representation, pinned;
// resolving a configuration leaves its text as it is.
TEST(Config, JsonTextIsPinned) {
  const std::vector<std::pair<std::vector<std::string>, const char*>> cases = {
      {{}, "202bfe0bb99b18134955a31e163087352066bb811809bc3321f0adaaf62ab5cc"},
      {{"repr=metric", "method=acmac"},
       "00d03ce2a48690096b6d5fb105db19a014137b27c8f6bb25b10b8749280bdc64"},
      {{"repr=metric"}, "24db35c3b74c72b13aa0e9bbfa3d538a810c5c21439d3635df77f97dbcdbfb48"},
      {{"repr=task-space", "method=plain"},
       "10ccce321b4e6f5b6782a8549db3f3f326bdb13cfd681599d185ed2e8a55e48a"},
      {{"repr=point-landmarks", "seed=7"},
       "b55f1e9ff341774e197d57ed58a414da46f11a107dd1619b8aa5962faf6659e5"},
      {{"repr=rlpr", "method=auto", "sensors.color_views=0"},
       "4092981a275a501633d2692ea2a41032a62b86442daaf79d49030fac5157c4d2"},
      {{"repr=le-rlpr", "method=plain", "agent.learner=sarsa-lambda"},
       "efc4bb37192367e7204d00cdc5544c73e1437d274ba60a72563ca8e9f8d0d7e5"},
  };
  for (const auto& [sets, pin] : cases) {
    lab::TrainConfig c;
    std::string error;
    for (const std::string& s : sets) ASSERT_TRUE(lab::setConfigField(c, s, error)) << error;
    const std::string json = lab::configToJson(c);
    SCOPED_TRACE(json);
    EXPECT_EQ(lab::sha256Hex(json), pin);
    ASSERT_TRUE(lab::resolveConfig(c, error)) << error;
    EXPECT_EQ(lab::configToJson(c), json);
  }
}

}  // namespace
