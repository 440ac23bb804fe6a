// The pieces a session is made of, on their own: a perception observes without a learner, an
// evaluator evaluates without one, and openRun opens a run folder into a ready session.
#include "app/lab/open_run.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "app/lab/evaluator.h"
#include "app/lab/perception.h"
#include "app/lab/session.h"
#include "app/lab/training.h"
#include "rlpr_paths.h"

namespace {

namespace fs = std::filesystem;

lab::TrainConfig smallConfig() {
  lab::TrainConfig c;
  c.map = "tests/app/data/small_room.json";
  c.episodes = 100;
  c.eval.every = 50;
  c.eval.starts = 10;
  c.seed = 5;
  return c;
}

engine::Map smallRoom() {
  engine::Map m;
  std::string error;
  EXPECT_TRUE(lab::loadConfigMap("tests/app/data/small_room.json", m, error)) << error;
  return m;
}

// A complete run folder of smallConfig(), trained once per test (a folder of its own, as tests
// run in parallel processes).
const std::string& trainedRun() {
  static const std::string dir = [] {
    const fs::path d = fs::path(RLPR_BINARY_DIR) / "test-output" / "open_run" /
                       testing::UnitTest::GetInstance()->current_test_info()->name();
    engine::Map map = smallRoom();
    std::string error;
    auto s = lab::startRun(map, smallConfig(), error);
    EXPECT_TRUE(s) << error;
    lab::TrainResult r = lab::train(*s);
    EXPECT_TRUE(lab::prepareRunFolder(d.string(), true, error)) << error;
    EXPECT_TRUE(lab::writeRunFolder(d.string(), *s, r, error)) << error;
    return d.string();
  }();
  return dir;
}

TEST(Perception, ObservesAsTheSessionDoes) {
  engine::Map map = smallRoom();
  std::string error;
  auto p = lab::Perception::create(map, smallConfig(), error);
  auto s = lab::startRun(map, smallConfig(), error);
  ASSERT_TRUE(p && s) << error;
  EXPECT_EQ(p->config().agent.method, s->config().agent.method);  // resolved the same
  for (const engine::Pose& pose : s->testStarts()) {
    engine::Percept a, b;
    rl::Observation oa, ob;
    p->observeAt(pose, a, oa);
    s->perception().observeAt(pose, b, ob);
    EXPECT_EQ(oa, ob);
    EXPECT_EQ(a.colors, b.colors);
  }
}

TEST(Perception, RefusesABadConfigNamingTheField) {
  engine::Map map = smallRoom();
  lab::TrainConfig c = smallConfig();
  c.repr = rl::ObserverKind::kPointLandmarks;
  c.observer.sectors = 0;
  std::string error;
  EXPECT_FALSE(lab::Perception::create(map, c, error));
  EXPECT_NE(error.find("landmarks.sectors"), std::string::npos) << error;
}

TEST(Evaluator, EvaluatesAPolicyWithoutALearner) {
  engine::Map map = smallRoom();
  std::string error;
  std::shared_ptr<const lab::Perception> p = lab::Perception::create(map, smallConfig(), error);
  ASSERT_TRUE(p) << error;
  auto evaluator = lab::Evaluator::create(p, error);
  auto s = lab::startRun(map, smallConfig(), error);
  ASSERT_TRUE(evaluator && s) << error;
  // The same test starts as a session of the same config, and the same episodes.
  ASSERT_EQ(evaluator->testStarts().size(), 10u);
  EXPECT_EQ(evaluator->testStarts()[3].x, s->testStarts()[3].x);
  const lab::PolicyFn forward = [](const rl::Observation&, std::mt19937_64&) { return 0; };
  const lab::EvalRecord a =
      evaluator->evaluate({nullptr, forward, nullptr}, evaluator->testStarts());
  const lab::EvalRecord b = s->evaluate(s->testStarts(), forward);
  EXPECT_EQ(a.starts, 10);
  EXPECT_EQ(a.successes, b.successes);
  EXPECT_EQ(a.actions, b.actions);
  EXPECT_EQ(a.meanReturn, b.meanReturn);
  EXPECT_EQ(a.statesSeen, 0u);  // no agent
}

TEST(OpenRun, OpensTheFolderWithItsTableAndMapCopy) {
  std::string error;
  auto s = lab::openRun(trainedRun(), {}, error);
  ASSERT_TRUE(s) << error;
  lab::LoadedRun run;
  ASSERT_TRUE(lab::loadRunFolder(trainedRun(), run, error)) << error;
  EXPECT_EQ(s->agent().distinctObservations(), run.agent->distinctObservations());
  EXPECT_GT(s->agent().distinctObservations(), 0u);
  EXPECT_EQ(s->config().seed, 5u);
  EXPECT_EQ(s->testStarts().size(), 10u);
  EXPECT_EQ(s->map().walls.size(), run.map.walls.size());
}

TEST(OpenRun, AppliesTheOverrides) {
  lab::RunOverrides o;
  o.seed = 9;
  o.evalStarts = 3;
  o.evalSeed = 11;
  o.map = "tests/app/data/small_room.json";
  std::string error;
  auto s = lab::openRun(trainedRun(), o, error);
  ASSERT_TRUE(s) << error;
  EXPECT_EQ(s->config().seed, 9u);
  EXPECT_EQ(s->config().eval.seed, 11u);
  EXPECT_EQ(s->testStarts().size(), 3u);
  EXPECT_EQ(s->config().map, "tests/app/data/small_room.json");
  EXPECT_GT(s->agent().distinctObservations(), 0u);  // still the learned table
}

TEST(OpenRun, RefusesAMissingFolderAndAMissingMap) {
  std::string error;
  EXPECT_FALSE(lab::openRun((fs::path(RLPR_BINARY_DIR) / "no-such-run").string(), {}, error));
  EXPECT_FALSE(error.empty());
  lab::RunOverrides o;
  o.map = "no/such/map.json";
  error.clear();
  EXPECT_FALSE(lab::openRun(trainedRun(), o, error));
  EXPECT_NE(error.find("no/such/map.json"), std::string::npos) << error;
}

TEST(OpenInterruptedRun, StartsFromTheBeginningWithoutACheckpoint) {
  const fs::path d = fs::path(RLPR_BINARY_DIR) / "test-output" / "open_run" / "interrupted";
  engine::Map map = smallRoom();
  std::string error;
  auto s = lab::startRun(map, smallConfig(), error);
  ASSERT_TRUE(s) << error;
  ASSERT_TRUE(lab::prepareRunFolder(d.string(), true, error)) << error;
  ASSERT_TRUE(lab::writeRunStart(d.string(), *s, error)) << error;
  lab::TrainResult done;
  done.episodes.resize(3);  // replaced
  auto opened = lab::openInterruptedRun(d.string(), done, error);
  ASSERT_TRUE(opened) << error;
  EXPECT_TRUE(done.episodes.empty());
  EXPECT_EQ(opened->episodesDone(), 0);
  EXPECT_EQ(opened->config().episodes, 100);
}

}  // namespace
