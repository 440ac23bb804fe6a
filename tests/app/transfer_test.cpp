// Knowledge reuse (book ch. 5, claim 6): APSST analysis of a learned run, refusal of incompatible
// transfers, zero-shot structure policies in an unseen map, transfer runs and SITSA's Theta.
#include "app/lab/transfer.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <unistd.h>

#include "app/lab/version.h"
#include "rl/table_io.h"
#include "tests/app/stepwise_check.h"

namespace fs = std::filesystem;

namespace {

const char* kRoom = "tests/app/data/small_room.json";
const char* kUnseen = "tests/app/data/small_room_unseen.json";
const char* kFiveColours = "tests/app/data/small_room_five_colours.json";

engine::Map loadMap(const std::string& path) {
  engine::Map m;
  std::string error;
  EXPECT_TRUE(lab::loadConfigMap(path, m, error)) << error;
  return m;
}

lab::TrainConfig smallConfig(const std::string& map) {
  lab::TrainConfig c;
  c.map = map;
  c.episodes = 1500;
  c.eval.every = 500;
  c.eval.starts = 50;
  c.seed = 11;
  return c;
}

// A temporary path of this process: ctest runs the tests of this file in parallel processes,
// each with its own suite set-up, so fixed names would collide.
std::string tempPath(const std::string& name) {
  return (fs::temp_directory_path() / (name + "_" + std::to_string(::getpid()))).string();
}

// One le-RLPR (TSTC) run on the small room, learned once for the whole suite.
class Transfer : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    std::string error;
    room_ = new engine::Map(loadMap(kRoom));
    session_ = lab::startRun(*room_, smallConfig(kRoom), error).release();
    ASSERT_NE(session_, nullptr) << error;
    lab::TrainResult result = lab::train(*session_);
    runDir_ = new std::string(tempPath("rlpr_transfer_source"));
    ASSERT_TRUE(lab::prepareRunFolder(*runDir_, true, error)) << error;
    ASSERT_TRUE(lab::writeRunFolder(*runDir_, *session_, result, error)) << error;
  }
  static void TearDownTestSuite() {
    fs::remove_all(*runDir_);
    delete runDir_;
    delete session_;
    delete room_;
  }
  static lab::LoadedRun copyRun() {
    lab::LoadedRun r;
    r.config = session_->config();
    r.agent = std::make_unique<rl::Agent>(session_->agent());
    return r;
  }
  // Reuse of the suite's source run: options.from is its folder.
  static lab::ReuseOptions reuseOfSource(lab::ReuseInit init, bool sitsa = false) {
    lab::ReuseOptions options;
    options.from = *runDir_;
    options.init = init;
    options.sitsa = sitsa;
    return options;
  }
  static engine::Map* room_;
  static lab::Session* session_;
  static std::string* runDir_;
};
std::string* Transfer::runDir_ = nullptr;
engine::Map* Transfer::room_ = nullptr;
lab::Session* Transfer::session_ = nullptr;

// Conf and per-structure conf lie in [0, 1]; structure visits add up to the visits of the
// observations APSST used; samples and skipped observations add up to the stored ones.
TEST_F(Transfer, AnalysisNumbersAreConsistent) {
  const rl::Agent& agent = session_->agent();
  rl::SitsaConfig sitsa;
  sitsa.minVisits = 20;  // some observations of the small run are rarer than that
  lab::RunAnalysis a = lab::analyzeAgent(agent, sitsa);
  ASSERT_GT(a.structures.size(), 10u);
  EXPECT_GE(a.conf, 0.0);
  EXPECT_LE(a.conf, 1.0);
  uint64_t used = 0, samples = 0;
  size_t rare = 0;
  const auto minVisits = static_cast<uint64_t>(sitsa.minVisits);
  std::array<double, rl::kMaxActions> q{};
  for (size_t i = 0; i < agent.learnedCount(); ++i) {
    if (agent.learnedVisits(i) < minVisits) {
      ++rare;
      continue;
    }
    agent.learnedQValues(i, q.data());
    bool allZero = true;
    for (int k = 0; k < agent.numActions(); ++k)
      allZero = allZero && q[static_cast<size_t>(k)] == 0.0;
    if (!allZero) used += agent.learnedVisits(i);
  }
  for (size_t i = 0; i < a.structures.size(); ++i) {
    const rl::StructureStats& s = a.structures[i];
    EXPECT_GE(s.conf, 0.0);
    EXPECT_LE(s.conf, 1.0);
    samples += s.samples;
    if (i > 0) {
      EXPECT_LE(s.visits, a.structures[i - 1].visits) << "not sorted by visits";
    }
  }
  EXPECT_EQ(a.visits, used);
  EXPECT_EQ(a.rare, rare);
  EXPECT_GT(rare, 0u);
  EXPECT_EQ(samples + a.skipped + a.rare, agent.learnedCount());
  EXPECT_EQ(a.distinctObservations, agent.distinctObservations());
  EXPECT_EQ(a.decision + a.nonDecision, a.structures.size());
  EXPECT_GT(a.nonDecision, 0u);
  EXPECT_GT(a.decision, 0u);

  auto j = nlohmann::json::parse(lab::analysisJson(a, agent.schema(), sitsa));
  EXPECT_EQ(j["per_structure"].size(), a.structures.size());
  EXPECT_EQ(j["min_visits"].get<int>(), 20);
  EXPECT_EQ(j["rare_observations"].get<size_t>(), rare);
  EXPECT_EQ(j["visits"].get<uint64_t>(), used);
  EXPECT_EQ(j["non_decision_structures"].get<size_t>(), a.nonDecision);
  EXPECT_EQ(j["structure_dims"].size(), agent.schema().structureDims.size());
}

// Evaluating the agent's greedy policy given as a policy gives exactly the default numbers.
TEST_F(Transfer, EvaluateWithAPolicyMatchesTheGreedyDefault) {
  const rl::Agent& agent = session_->agent();
  lab::EvalRecord a = session_->evaluate(session_->testStarts());
  lab::EvalRecord b = session_->evaluate(
      session_->testStarts(),
      [&](const rl::Observation& o, std::mt19937_64& rng) { return agent.greedyAction(o, rng); });
  EXPECT_EQ(a.successRate, b.successRate);
  EXPECT_EQ(a.collisionRate, b.collisionRate);
  EXPECT_EQ(a.meanSteps, b.meanSteps);
  EXPECT_EQ(a.meanReturn, b.meanReturn);
  EXPECT_EQ(a.meanPathRatio, b.meanPathRatio);
  EXPECT_GT(a.successRate, 0.5);
}

// Claim 6: in an unseen room the APSST structure policy collides far less than an untrained
// agent from the first episode (no learning there). The source run is short (1 500 episodes):
// over source seeds 11-15 its structure policy collided in 30-66 % of 50 starts, the untrained
// agent in 86 %.
TEST_F(Transfer, StructurePolicyAvoidsWallsInAnUnseenMap) {
  engine::Map unseen = loadMap(kUnseen);
  std::string error;
  lab::TrainConfig c = smallConfig(kUnseen);
  c.eval.starts = 100;
  auto target = lab::startRun(unseen, c, error);
  ASSERT_TRUE(target) << error;
  lab::EvalRecord untrained = target->evaluate(target->testStarts());
  rl::StructurePolicy policy(rl::computeApsst(session_->agent()));
  lab::EvalRecord apsst = target->evaluate(
      target->testStarts(),
      [&](const rl::Observation& o, std::mt19937_64& rng) { return policy.act(o, rng); });
  EXPECT_GT(untrained.collisionRate, 0.6);
  EXPECT_LT(apsst.collisionRate, 0.6 * untrained.collisionRate)
      << "apsst " << apsst.collisionRate << " untrained " << untrained.collisionRate;
}

TEST_F(Transfer, RefusesADifferentRepresentation) {
  lab::TrainConfig target = smallConfig(kUnseen);
  target.repr = rl::ObserverKind::kRlpr;
  engine::Map unseen = loadMap(kUnseen);
  EXPECT_EQ(lab::transferIncompatibility(session_->config(), *room_, target, unseen),
            "different representations: the source run uses repr le-rlpr, the target uses rlpr");
}

TEST_F(Transfer, RefusesADifferentPaletteSize) {
  engine::Map five = loadMap(kFiveColours);
  lab::LoadedRun run = copyRun();
  lab::TransferOutcome out;
  std::string error;
  EXPECT_FALSE(lab::runTransfer(run, *room_, smallConfig(kFiveColours), five, {},
                                tempPath("rlpr_transfer_refused"),
                                out, error));
  EXPECT_EQ(error,
            "cannot transfer: different palette sizes: tests/app/data/small_room.json "
            "(small-room) has 7 colours, tests/app/data/small_room_five_colours.json "
            "(small-room-five-colours) has 5");
}

TEST_F(Transfer, RefusesADifferentPaletteColour) {
  engine::Map unseen = loadMap(kUnseen);
  unseen.palette[2] = {1, 2, 3};
  EXPECT_EQ(lab::transferIncompatibility(session_->config(), *room_, smallConfig(kUnseen), unseen),
            "different palettes: colour 3 is (255, 225, 25) in tests/app/data/small_room.json "
            "(small-room) but (1, 2, 3) in tests/app/data/small_room_unseen.json "
            "(small-room-unseen)");
}

TEST_F(Transfer, RefusesTstcFromAPlainRun) {
  lab::TrainConfig plain = smallConfig(kRoom);
  plain.method = rl::Method::kPlain;
  plain.episodes = 5;
  std::string error;
  auto s = lab::startRun(*room_, plain, error);
  ASSERT_TRUE(s) << error;
  lab::train(*s);
  lab::LoadedRun run;
  run.config = s->config();
  run.agent = std::make_unique<rl::Agent>(s->agent());
  lab::TransferOptions options;
  options.method = "tstc";
  lab::TransferOutcome out;
  engine::Map unseen = loadMap(kUnseen);
  EXPECT_FALSE(lab::runTransfer(run, *room_, smallConfig(kUnseen), unseen, options,
                                tempPath("rlpr_transfer_plain"), out,
                                error));
  EXPECT_EQ(error, "cannot transfer with tstc: the source run learned with method plain, which "
                   "has no structure part");
}

// A whole transfer writes both run folders and transfer.json with the zero-shot numbers.
TEST_F(Transfer, RunTransferWritesBothRunsAndTheSummary) {
  for (const char* method : {"apsst", "tstc"}) {
    SCOPED_TRACE(method);
    fs::path dir = tempPath(std::string("rlpr_transfer_") + method);
    fs::remove_all(dir);
    lab::TrainConfig target = smallConfig(kUnseen);
    target.episodes = 200;
    target.eval.every = 100;
    engine::Map unseen = loadMap(kUnseen);
    lab::LoadedRun run = copyRun();
    lab::TransferOptions options;
    options.method = method;
    lab::TransferOutcome out;
    std::string error;
    ASSERT_TRUE(lab::runTransfer(run, *room_, target, unseen, options, dir.string(), out, error))
        << error;
    EXPECT_TRUE(fs::exists(dir / "transfer" / "agent.bin"));
    EXPECT_TRUE(fs::exists(dir / "scratch" / "eval.csv"));
    EXPECT_LT(out.zeroShot.collisionRate, out.untrained.collisionRate);
    EXPECT_EQ(out.transfer.episodes.size(), 200u);
    EXPECT_EQ(out.scratch.episodes.size(), 200u);
    // Scratch starts untrained: its first evaluation is the untrained agent's.
    EXPECT_EQ(out.scratch.evals.front().collisionRate, out.untrained.collisionRate);
    std::ifstream in(dir / "transfer.json");
    std::stringstream ss;
    ss << in.rdbuf();
    auto j = nlohmann::json::parse(ss.str());
    EXPECT_EQ(j["method"], method);
    EXPECT_EQ(j["zero_shot"]["transferred"]["collision_rate"].get<double>(),
              out.zeroShot.collisionRate);
    EXPECT_EQ(j["zero_shot"]["untrained"]["collision_rate"].get<double>(),
              out.untrained.collisionRate);
    EXPECT_EQ(j["episodes_to_80"]["transfer"].get<int>(), out.transferTo80);
    EXPECT_EQ(j["episodes_to_80"]["scratch"].get<int>(), out.scratchTo80);
    EXPECT_EQ(j["episodes_to_80_sustained"]["transfer"].get<int>(), out.transferTo80Sustained);
    EXPECT_EQ(j["episodes_to_80_sustained"]["scratch"].get<int>(), out.scratchTo80Sustained);
    EXPECT_EQ(j["mean_success"]["transfer"].get<double>(), lab::meanSuccess(out.transfer.evals));
    fs::remove_all(dir);
  }
}

// SITSA's Theta through the session hook: the agent stores non-decision observations with
// their task part dropped, and fewer distinct observations than without Theta.
TEST_F(Transfer, SessionAppliesTheObservationTransform) {
  engine::Map unseen = loadMap(kUnseen);
  lab::TrainConfig c = smallConfig(kUnseen);
  c.episodes = 300;
  std::string error;
  auto plain = lab::startRun(unseen, c, error);
  auto sitsa = lab::startRun(unseen, c, error);
  ASSERT_TRUE(plain && sitsa) << error;
  auto theta = std::make_shared<const rl::SitsaTransform>(
      sitsa->observer().schema(), rl::computeApsst(session_->agent()));
  sitsa->setObservationTransform(theta);
  lab::train(*plain);
  lab::train(*sitsa);
  const rl::Agent& agent = sitsa->agent();
  const rl::Schema& schema = agent.schema();
  size_t dropped = 0;
  for (size_t i = 0; i < agent.learnedCount(); ++i) {
    const rl::Observation& o = agent.learnedObservation(i);
    if (theta->isDecisionState(o)) continue;
    ++dropped;
    for (int d : schema.taskDims) EXPECT_EQ(o.v[static_cast<size_t>(d)], rl::kBottom);
  }
  EXPECT_GT(dropped, 0u);
  EXPECT_LT(agent.distinctObservations(), plain->agent().distinctObservations());
}

// The SITSA option sitsa.structure_acts: in non-decision states the earlier structure policy
// acts, so the learner meets (almost) only decision states; stepwise driving agrees.
TEST_F(Transfer, StructureActsThroughNonDecisionStates) {
  engine::Map unseen = loadMap(kUnseen);
  lab::TrainConfig c = smallConfig(kUnseen);
  c.episodes = 300;
  c.sitsa.minVisits = 1;  // the small source run has few well-visited observations
  c.sitsa.structureActs = false;  // the literal reading: learn in every state of Theta(O)
  lab::TrainConfig acting = c;
  acting.sitsa.structureActs = true;
  std::string error;
  auto learning = lab::startRun(unseen, c, error);
  auto whole = lab::startRun(unseen, acting, error);
  auto stepwise = lab::startRun(unseen, acting, error);
  ASSERT_TRUE(learning && whole && stepwise) << error;
  auto theta = std::make_shared<const rl::SitsaTransform>(
      whole->observer().schema(), rl::sitsaStatistics(session_->agent(), c.sitsa), c.sitsa);
  ASSERT_GT(theta->nonDecision().size(), 0u);
  for (lab::Session* s : {learning.get(), whole.get(), stepwise.get()})
    s->setObservationTransform(theta);
  lab::train(*learning);
  test::expectStepwiseEqualsWhole(*whole, *stepwise, c.episodes);
  // Non-decision observations reach the learner only at episode starts and after the cap.
  auto nonDecision = [&](const rl::Agent& agent) {
    size_t n = 0;
    for (size_t i = 0; i < agent.learnedCount(); ++i)
      n += theta->isDecisionState(agent.learnedObservation(i)) ? 0 : 1;
    return n;
  };
  // (The number of all distinct observations is no such measure: it follows where the acting
  // structure policy takes the robot, and changes sign with the source run.)
  EXPECT_LT(nonDecision(whole->agent()), nonDecision(learning->agent()));
}

// train --init apsst --from DIR: the seeded agent avoids walls in the unseen room before learning.
TEST_F(Transfer, ReuseSeedsTheAgentFromARunFolder) {
  engine::Map unseen = loadMap(kUnseen);
  std::string error;
  const lab::ReuseOptions options = reuseOfSource(lab::ReuseInit::kApsst);
  lab::ReuseReport report;
  auto seeded = lab::startReuseRun(unseen, smallConfig(kUnseen), options, report, error);
  ASSERT_TRUE(seeded) << error;
  auto fresh = lab::startRun(unseen, smallConfig(kUnseen), error);
  ASSERT_TRUE(fresh) << error;
  EXPECT_EQ(report.sourceStructures, rl::computeApsst(session_->agent()).structures.size());
  EXPECT_EQ(report.nonDecision, 0u);
  lab::EvalRecord a = seeded->evaluate(seeded->testStarts());
  lab::EvalRecord b = fresh->evaluate(fresh->testStarts());
  EXPECT_LT(a.collisionRate, 0.5 * b.collisionRate);
  auto j = nlohmann::json::parse(lab::reuseJson(options, report));
  EXPECT_EQ(j["init"], "apsst");
  EXPECT_EQ(j["from"], *runDir_);
}

// train --method sitsa --from DIR sets Theta; an incompatible map is refused with the reason.
TEST_F(Transfer, ReuseSetsSitsaAndRefusesIncompatibleMaps) {
  engine::Map unseen = loadMap(kUnseen);
  std::string error;
  const lab::ReuseOptions options = reuseOfSource(lab::ReuseInit::kNone, true);
  lab::ReuseReport report;
  auto s = lab::startReuseRun(unseen, smallConfig(kUnseen), options, report, error);
  ASSERT_TRUE(s) << error;
  EXPECT_EQ(report.nonDecision, lab::analyzeAgent(session_->agent()).nonDecision);
  rl::SitsaTransform theta(s->observer().schema(), rl::sitsaStatistics(session_->agent(), {}));
  // The first learning episodes already see Theta(O): every stored observation is a fixed point.
  for (int k = 0; k < 5; ++k) s->trainEpisode();
  size_t nonDecision = 0;
  for (size_t i = 0; i < s->agent().learnedCount(); ++i) {
    const rl::Observation& o = s->agent().learnedObservation(i);
    EXPECT_TRUE(theta.apply(o) == o);
    if (!theta.isDecisionState(o)) ++nonDecision;
  }
  EXPECT_GT(nonDecision, 0u);

  engine::Map five = loadMap(kFiveColours);
  EXPECT_FALSE(lab::startReuseRun(five, smallConfig(kFiveColours), options, report, error));
  EXPECT_EQ(error.rfind("cannot reuse " + *runDir_ + ": different palette sizes: ", 0), 0u)
      << error;
}

// train --init table|structure --from DIR: the new run begins from the earlier table as it is,
// or from its structure part with the task part cleared; the names read back.
TEST_F(Transfer, ReuseBeginsFromTheTableOrItsStructurePart) {
  engine::Map unseen = loadMap(kUnseen);
  std::string error;
  lab::LoadedRun source;
  ASSERT_TRUE(lab::loadRunFolder(*runDir_, source, error)) << error;
  const std::string whole = rl::serializeAgent(*source.agent, lab::version());
  source.agent->resetTaskPart();
  const std::string structure = rl::serializeAgent(*source.agent, lab::version());
  ASSERT_NE(whole, structure);
  for (lab::ReuseInit init : {lab::ReuseInit::kTable, lab::ReuseInit::kStructure}) {
    const lab::ReuseOptions options = reuseOfSource(init);
    lab::ReuseReport report;
    auto s = lab::startReuseRun(unseen, smallConfig(kUnseen), options, report, error);
    ASSERT_TRUE(s) << error;
    EXPECT_EQ(rl::serializeAgent(s->agent(), lab::version()),
              init == lab::ReuseInit::kTable ? whole : structure);
    const std::string name = lab::reuseInitName(init);
    EXPECT_EQ(nlohmann::json::parse(lab::reuseJson(options, report))["init"], name);
    lab::ReuseInit back = lab::ReuseInit::kNone;
    EXPECT_TRUE(lab::parseReuseInit(name, back));
    EXPECT_EQ(back, init);
  }
  lab::ReuseInit unknown = lab::ReuseInit::kTable;
  EXPECT_FALSE(lab::parseReuseInit("copy", unknown));
  EXPECT_EQ(unknown, lab::ReuseInit::kTable);
}

}  // namespace
