// The determinism check without GoogleTest, so that it also builds against libc++ (preset
// libcxx, scripts/ci/libcxx.sh) as well as in every other build (ctest DeterminismCheck): prints
// the pinned world hash and the hashes of the pinned training run (tests/determinism/pins.h) with
// the compiler and standard library that built it, and exits 1 if any differs from its pin (2 if
// the run cannot be made).
//   determinism_check [RUN_DIR]   RUN_DIR: where the run folder goes (default
//                                  BUILD/test-output/determinism-check)
#include <cinttypes>
#include <cstdio>
#include <filesystem>
#include <string>

#include "rlpr_paths.h"
#include "tests/determinism/training_run.h"

namespace {

// The standard library this program was built with, for the printed line.
const char* standardLibrary() {
#if defined(_LIBCPP_VERSION)
  return "libc++";
#elif defined(__GLIBCXX__)
  return "libstdc++";
#else
  return "unknown";
#endif
}

// Prints one hash against its pin; true iff they agree.
bool report(const char* name, uint64_t got, uint64_t pin) {
  const bool ok = got == pin;
  std::printf("%-14s %016" PRIx64 "  pin %016" PRIx64 "  %s\n", name, got, pin,
              ok ? "ok" : "DIFFERS");
  return ok;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 2) {
    std::fprintf(stderr, "usage: %s [RUN_DIR]\n", argv[0]);
    return 2;
  }
  const std::string dir =
      argc == 2
          ? argv[1]
          : (std::filesystem::path(RLPR_BINARY_DIR) / "test-output" / "determinism-check").string();
  std::printf("determinism check: %s, %s\n", __VERSION__, standardLibrary());

  bool ok = report("world", determinism::scriptedRunHash(simtest::smallOffice(), 42, 3000),
                   determinism::kWorldHash);
  determinism::TrainingRun run;
  std::string error;
  if (!determinism::pinnedTrainingRun(dir, run, error)) {
    std::fprintf(stderr, "determinism check: training run failed: %s\n", error.c_str());
    return 2;
  }
  ok = report("eval.csv", run.evalHash, determinism::kEvalCsvHash) && ok;
  ok = report("episodes", run.episodesHash, determinism::kEpisodesHash) && ok;
  if (run.evals != 5) {
    std::printf("evaluations    %d, expected 5  DIFFERS\n", run.evals);
    ok = false;
  }
  if (!ok) {
    std::printf("eval.csv (%s/eval.csv):\n%s", dir.c_str(), run.evalCsv.c_str());
    return 1;
  }
  return 0;
}
