// Pinned outputs of a whole training run: the same seed, map and config give the same eval.csv
// byte for byte, on every compiler and standard library (docs/learning.md, "Determinism").
// The run and its pins: tests/determinism/training_run.h and pins.h (the check program there
// holds the clang + libc++ build to the same pins). A change of these values means the learning
// curves of every run changed: update them only on purpose and say so in the commit.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "rlpr_paths.h"
#include "tests/determinism/training_run.h"

namespace {

namespace fs = std::filesystem;

TEST(Determinism, ThousandEpisodeEvalCsvIsPinned) {
  const fs::path dir = fs::path(RLPR_BINARY_DIR) / "test-output" / "determinism";
  determinism::TrainingRun run;
  std::string error;
  ASSERT_TRUE(determinism::pinnedTrainingRun(dir.string(), run, error)) << error;
  ASSERT_EQ(run.evals, 5);
  EXPECT_EQ(run.evalHash, determinism::kEvalCsvHash) << std::hex << run.evalHash << "\n"
                                                     << run.evalCsv;
  EXPECT_EQ(run.episodesHash, determinism::kEpisodesHash) << std::hex << run.episodesHash;
}

}  // namespace
