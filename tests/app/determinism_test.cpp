// Pinned outputs of a whole training run: the same seed, map and config give the same eval.csv
// byte for byte, on every compiler and standard library (docs/learning.md, "Determinism").
// A change of these values means the learning curves of every run changed: update them only on
// purpose and say so in the commit.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "app/lab/session.h"
#include "app/lab/training.h"
#include "rlpr_paths.h"

namespace {

namespace fs = std::filesystem;

// FNV-1a, 64 bit, over the bytes of `s`.
uint64_t fnv1a(const std::string& s) {
  uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char c : s) {
    h ^= c;
    h *= 0x100000001b3ull;
  }
  return h;
}

std::string readText(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The default method (le-RLPR + TSTC) on the default office for 1 000 episodes, evaluated every
// 250 episodes from 100 test starts; the evaluation fields are set here so that a change of the
// defaults elsewhere shows up as a change of these fields, not of the pin.
TEST(Determinism, ThousandEpisodeEvalCsvIsPinned) {
  lab::TrainConfig c;
  c.map = "maps/office.json";
  c.episodes = 1000;
  c.eval.every = 250;
  c.eval.starts = 100;
  c.seed = 1;
  engine::Map map;
  std::string error;
  ASSERT_TRUE(lab::loadConfigMap(c.map, map, error)) << error;
  auto session = lab::Session::create(map, c, error);
  ASSERT_TRUE(session) << error;
  lab::TrainResult r = lab::train(*session);

  const fs::path dir = fs::path(RLPR_BINARY_DIR) / "test-output" / "determinism";
  fs::remove_all(dir);
  ASSERT_TRUE(lab::prepareRunFolder(dir.string(), true, error)) << error;
  ASSERT_TRUE(lab::writeRunFolder(dir.string(), *session, r, error)) << error;
  const std::string eval = readText(dir / "eval.csv");
  ASSERT_EQ(r.evals.size(), 5u);

  // Every episode's length and return too: the first episode where two builds part shows up
  // here even when the evaluations happen to agree.
  std::string steps;
  char line[64];
  for (const lab::EpisodeRecord& e : r.episodes) {
    std::snprintf(line, sizeof line, "%d,%.17g\n", e.steps, e.ret);
    steps += line;
  }

  EXPECT_EQ(fnv1a(eval), 0x9aa35888ff1df37au) << std::hex << fnv1a(eval) << "\n" << eval;
  EXPECT_EQ(fnv1a(steps), 0x5c21b750d832fa9au) << std::hex << fnv1a(steps);
}

}  // namespace
