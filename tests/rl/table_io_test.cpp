// Table files: exact round trip for every method, atomic saves, refusals of missing, foreign,
// truncated, corrupted, other-version and other-schema files with their messages; CSV export.
#include "rl/table_io.h"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include "tests/rl/rl_test_util.h"
#include "rlpr_paths.h"

namespace rl {
namespace {

namespace fs = std::filesystem;

using test::obs;

Schema schema() { return test::makeSchema({"c", "w", "u"}, {3, 1, 1}, {0}, {1, 2}, {"x", "y"}); }

Observation sample(int i) {
  Observation o = obs({i % 4, (i / 4) % 2, (i / 8) % 2});
  o.nc = 2;
  o.c = {0.37 * i, 0.11 * (i % 7), 0.0, 0.0};
  return o;
}

// An agent that has learned something on a synthetic stream.
Agent trained(const std::string& method, double advantage = 0.0, double structureStep = 1.0) {
  AgentConfig c;
  EXPECT_TRUE(parseNamed(methodNames(), std::string(method), c.method));
  c.advantage = advantage;
  c.structureStep = structureStep;
  c.q0 = 0.25;
  c.epsilonSchedule = {EpsilonKind::kExponential, 0.02, 1, 0.99};
  c.tiles.log2Size = 10;
  Agent agent(schema(), 3, c);
  std::mt19937_64 rng(17);
  for (int e = 0; e < 40; ++e) {
    int a = agent.beginEpisode(sample(e), rng);
    for (int t = 1; t < 12; ++t)
      a = agent.step(a == 2 ? -1.0 : 0.5, sample(e * 3 + t), t == 11, rng);
    agent.endEpisode();
  }
  return agent;
}

class TableIoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(RLPR_BINARY_DIR) / "test_tmp" /
           ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  static std::string read(const std::string& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }
  static void write(const std::string& p, const std::string& bytes) {
    std::ofstream(p, std::ios::binary) << bytes;
  }
  // The message of loading p against the test schema.
  static std::string loadError(const std::string& p, const Schema& s = schema(),
                               const std::string& version = "0.1.0") {
    std::string error;
    auto agent = loadAgent(p, s, version, error);
    EXPECT_EQ(agent, nullptr);
    return error;
  }
  std::string saved() {
    const std::string p = path("agent.bin");
    std::string error;
    write(p, serializeAgent(trained("tstc"), "0.1.0"));
    return p;
  }
  fs::path dir_;
};

void expectSameAgent(const Agent& a, const Agent& b) {
  ASSERT_EQ(a.distinctObservations(), b.distinctObservations());
  ASSERT_EQ(a.learnedCount(), b.learnedCount());
  EXPECT_EQ(a.episodes(), b.episodes());
  EXPECT_DOUBLE_EQ(a.epsilon(), b.epsilon());
  EXPECT_EQ(a.config().method, b.config().method);
  EXPECT_EQ(a.config().epsilonSchedule.kind, b.config().epsilonSchedule.kind);
  EXPECT_EQ(a.table().block(0), b.table().block(0));
  EXPECT_EQ(a.table().block(1), b.table().block(1));
  for (int i = 0; i < 200; ++i) {
    double qa[3], qb[3];
    a.qValues(sample(i), qa);
    b.qValues(sample(i), qb);
    for (int k = 0; k < 3; ++k) EXPECT_EQ(qa[k], qb[k]) << "sample " << i;
    EXPECT_EQ(a.visits(sample(i)), b.visits(sample(i)));
  }
}

TEST_F(TableIoTest, RoundTripEveryMethod) {
  for (const std::string method : {"tstc", "plain", "tiles", "acmac", "grid"}) {
    const Agent agent = trained(method);
    ASSERT_GT(agent.distinctObservations(), 0u);
    const std::string p = path(method + ".bin");
    std::string error;
    write(p, serializeAgent(agent, "0.1.0"));
    auto loaded = loadAgent(p, schema(), "0.1.0", error);
    ASSERT_NE(loaded, nullptr) << error;
    expectSameAgent(agent, *loaded);
    // Saving the loaded agent gives the same bytes.
    EXPECT_EQ(read(p), serializeAgent(*loaded, "0.1.0")) << method;
  }
}

TEST_F(TableIoTest, LoadedAgentKeepsLearning) {
  const std::string p = saved();
  std::string error;
  auto loaded = loadAgent(p, schema(), "", error);
  ASSERT_NE(loaded, nullptr) << error;
  Agent original = trained("tstc");
  std::mt19937_64 r1(5), r2(5);
  EXPECT_EQ(original.beginEpisode(sample(3), r1), loaded->beginEpisode(sample(3), r2));
  EXPECT_EQ(original.step(1.0, sample(4), false, r1), loaded->step(1.0, sample(4), false, r2));
  double qa[3], qb[3];
  original.qValues(sample(3), qa);
  loaded->qValues(sample(3), qb);
  EXPECT_EQ(qa[0] + qa[1] + qa[2], qb[0] + qb[1] + qb[2]);
}

TEST_F(TableIoTest, UpdateRuleIsStoredAndKeepsLearningTheSame) {
  // A loaded agent with advantage learning and a smaller structure step learns on exactly as
  // the original; with the defaults in their place the values would part at the first step.
  const Agent agent = trained("tstc", 0.5, 0.25);
  const std::string p = path("rule.bin");
  std::string error;
  write(p, serializeAgent(agent, "0.1.0"));
  auto loaded = loadAgent(p, schema(), "0.1.0", error);
  ASSERT_NE(loaded, nullptr) << error;
  EXPECT_EQ(loaded->config().advantage, 0.5);
  EXPECT_EQ(loaded->config().structureStep, 0.25);
  Agent original = trained("tstc", 0.5, 0.25);
  std::mt19937_64 r1(5), r2(5);
  for (int t = 0; t < 20; ++t) {
    const bool first = t == 0;
    const int a = first ? original.beginEpisode(sample(t), r1)
                        : original.step(0.5, sample(t), t == 19, r1);
    const int b = first ? loaded->beginEpisode(sample(t), r2)
                        : loaded->step(0.5, sample(t), t == 19, r2);
    EXPECT_EQ(a, b) << "step " << t;
  }
  for (int i = 0; i < 20; ++i) {
    double qa[3], qb[3];
    original.qValues(sample(i), qa);
    loaded->qValues(sample(i), qb);
    for (int k = 0; k < 3; ++k) EXPECT_EQ(qa[k], qb[k]) << "sample " << i;
  }
}

TEST_F(TableIoTest, FormatVersionOneReadsWithTheRuleOff) {
  // A version-1 file is a version-2 file without the two doubles after the trace cutoff.
  const Agent agent = trained("tstc");
  std::string error;
  std::string bytes = serializeAgent(agent, "0.1.0");
  // The doubles 0.0 and 1.0 follow the six learning parameters after the method and learner.
  const std::string ruleBytes = [] {
    std::string b(16, '\0');
    const double one = 1.0;
    std::memcpy(b.data() + 8, &one, 8);
    return b;
  }();
  const size_t at = bytes.find(ruleBytes);
  ASSERT_NE(at, std::string::npos);
  bytes.erase(at, 16);
  bytes.resize(bytes.size() - 8);  // the old checksum
  const uint32_t one = 1;
  std::memcpy(bytes.data() + 8, &one, 4);
  const uint64_t size = bytes.size() + 8;
  std::memcpy(bytes.data() + 12, &size, 8);
  uint64_t h = 0xcbf29ce484222325ull;
  for (char c : bytes) {
    h ^= static_cast<uint8_t>(c);
    h *= 0x100000001b3ull;
  }
  bytes.append(reinterpret_cast<const char*>(&h), 8);
  write(path("v1.bin"), bytes);
  auto loaded = loadAgent(path("v1.bin"), schema(), "0.1.0", error);
  ASSERT_NE(loaded, nullptr) << error;
  EXPECT_EQ(loaded->config().advantage, 0.0);
  EXPECT_EQ(loaded->config().structureStep, 1.0);
  expectSameAgent(agent, *loaded);
}

TEST_F(TableIoTest, MissingFile) {
  const std::string p = path("nothing.bin");
  EXPECT_EQ(loadError(p), p + ": no such file");
}

TEST_F(TableIoTest, EmptyAndForeignFiles) {
  const std::string p = path("foreign.bin");
  write(p, "");
  EXPECT_EQ(loadError(p), p + ": not an rlpr-lab table file (bad magic)");
  write(p, "{\"format\": \"rlpr-map\", \"version\": 1}\n");
  EXPECT_EQ(loadError(p), p + ": not an rlpr-lab table file (bad magic)");
}

TEST_F(TableIoTest, TruncatedFiles) {
  const std::string p = saved();
  const std::string bytes = read(p);
  write(p, bytes.substr(0, bytes.size() / 2));
  EXPECT_EQ(loadError(p), p + ": truncated: " + std::to_string(bytes.size() / 2) + " of " +
                              std::to_string(bytes.size()) + " bytes");
  write(p, bytes.substr(0, 5));
  EXPECT_EQ(loadError(p), p + ": truncated: 5 bytes, no complete header");
  write(p, bytes.substr(0, 14));
  EXPECT_EQ(loadError(p), p + ": truncated: 14 bytes, no complete header");
  write(p, bytes.substr(0, bytes.size() - 1));
  EXPECT_EQ(loadError(p), p + ": truncated: " + std::to_string(bytes.size() - 1) + " of " +
                              std::to_string(bytes.size()) + " bytes");
}

TEST_F(TableIoTest, CorruptedByte) {
  const std::string p = saved();
  std::string bytes = read(p);
  bytes[bytes.size() / 2] = static_cast<char>(bytes[bytes.size() / 2] ^ 0x10);
  write(p, bytes);
  EXPECT_EQ(loadError(p), p + ": checksum mismatch: the file is corrupted");
}

TEST_F(TableIoTest, TrailingBytes) {
  const std::string p = saved();
  write(p, read(p) + "xyz");
  EXPECT_EQ(loadError(p), p + ": 3 unexpected bytes after the end of the table");
}

TEST_F(TableIoTest, OtherFormatVersion) {
  const std::string p = saved();
  std::string bytes = read(p);
  bytes[8] = 7;  // first byte of the format version
  write(p, bytes);
  EXPECT_EQ(loadError(p), p + ": unsupported table format version 7 (this build reads 1 to 2)");
}

TEST_F(TableIoTest, OtherSchemaSaysWhatDiffers) {
  const std::string p = saved();
  Schema s = schema();
  s.names[1] = "wall";
  EXPECT_EQ(
      loadError(p, s),
      p + ": schema differs from the expected one: dimension 1 is named 'w', expected 'wall'");
  s = schema();
  s.maxValues[0] = 6;
  EXPECT_EQ(loadError(p, s), p + ": schema differs from the expected one: dimension 0 ('c') has "
                                 "max value 3, expected 6");
  s = schema();
  s.names.push_back("extra");
  s.maxValues.push_back(1);
  EXPECT_EQ(loadError(p, s),
            p + ": schema differs from the expected one: schema has 3 dimensions, expected 4");
  s = schema();
  s.structureDims = {1};
  EXPECT_EQ(loadError(p, s), p + ": schema differs from the expected one: structure dimensions "
                                 "{1,2}, expected {1}");
}

TEST_F(TableIoTest, OtherRlprLabVersion) {
  const std::string p = saved();
  EXPECT_EQ(loadError(p, schema(), "0.2.0"), p + ": written by rlpr-lab 0.1.0, this is 0.2.0");
}

// FNV-1a as in the writer, to forge files whose checksum is right but content is not.
uint64_t fnv1a(const std::string& b, size_t n) {
  uint64_t h = 0xcbf29ce484222325ull;
  for (size_t i = 0; i < n; ++i) h = (h ^ static_cast<uint8_t>(b[i])) * 0x100000001b3ull;
  return h;
}

TEST_F(TableIoTest, ForgedContentFailsCleanly) {
  // Random byte changes behind a recomputed checksum: loading must fail with a message naming
  // the file (or succeed), never crash or over-read (the sanitizer run checks the latter).
  const std::string p = saved();
  const std::string bytes = read(p);
  std::mt19937_64 rng(99);
  int failures = 0;
  for (int i = 0; i < 300; ++i) {
    std::string b = bytes;
    const size_t at = 20 + rng() % (b.size() - 28);
    b[at] = static_cast<char>(rng() & 0xff);
    const uint64_t h = fnv1a(b, b.size() - 8);
    for (int k = 0; k < 8; ++k)
      b[b.size() - 8 + static_cast<size_t>(k)] = static_cast<char>(h >> (8 * k));
    write(p, b);
    std::string error;
    auto agent = loadAgent(p, schema(), "", error);
    if (!agent) {
      ++failures;
      EXPECT_EQ(error.rfind(p + ": ", 0), 0u) << error;
    }
  }
  EXPECT_GT(failures, 0);
}

TEST_F(TableIoTest, CsvExport) {
  AgentConfig c;
  c.method = Method::kPlain;
  Agent agent(schema(), 3, c);
  const double q[3] = {1.5, -2.0, 1.5};
  agent.setQValues(obs({2, 1, 0}), q, 7);
  const double r[3] = {0.0, 0.25, -1.0};
  agent.setQValues(obs({0, 0, 1}), r, 1);
  EXPECT_EQ(agentCsv(agent),
            "c,w,u,q_0,q_1,q_2,visits,greedy\n"
            "2,1,0,1.5,-2,1.5,7,0\n"
            "0,0,1,0,0.25,-1,1,1\n");
  EXPECT_EQ(agentCsv(trained("tiles")).rfind("tile,q_0,q_1,q_2,visits,greedy\n", 0), 0u);
  EXPECT_EQ(agentCsv(trained("grid")).rfind("x_cell,y_cell,q_0,q_1,q_2,visits,greedy\n0,0,", 0), 0u);
}

}  // namespace
}  // namespace rl
