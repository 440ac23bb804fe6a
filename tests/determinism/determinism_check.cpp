// The determinism check: the same seed, map and config give the same run on every compiler and
// standard library (docs/learning.md, "Determinism"). Without GoogleTest, so that it also builds
// against libc++ (preset libcxx, scripts/ci/libcxx.sh) as well as in every other build (ctest
// DeterminismCheck): prints the pinned world hash and the hashes of the pinned training run
// (tests/determinism/pins.h) with the compiler and standard library that built it, and exits 1
// if any differs from its pin (2 if the run cannot be made). Run it from the repository root
// (ctest and scripts/ci/libcxx.sh do).
//   determinism_check [RUN_DIR]   RUN_DIR: where the run folders go, RUN_DIR/default and
//                                 RUN_DIR/metric (default BUILD/test-output/determinism-check)
#include <cinttypes>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "app/lab/session.h"
#include "app/lab/training.h"
#include "rlpr_paths.h"
#include "tests/determinism/pins.h"
#include "tests/engine/sim/test_maps.h"

namespace {

// The outputs of the pinned training run.
struct TrainingRun {
  int evals = 0;              ///< Number of evaluations (episode 0 and every eval.every).
  std::string evalCsv;        ///< eval.csv of the run folder, byte for byte.
  std::string episodes;       ///< One line "steps,return" (return with %.17g) per episode.
  uint64_t evalHash = 0;      ///< determinism::fnv1a(evalCsv).
  uint64_t episodesHash = 0;  ///< determinism::fnv1a(episodes).
};

// The pinned default run: the default method (le-RLPR + TSTC) on maps/office.json (relative to
// the working directory, else to the source tree) for 1 000 episodes with seed 1, evaluated every
// 250 episodes from 100 test starts. The evaluation fields are set here so that a change of the
// defaults elsewhere shows up as a change of these fields, not of the pins.
lab::TrainConfig defaultRunConfig() {
  lab::TrainConfig c;
  c.map = "maps/office.json";
  c.episodes = 1000;
  c.eval.every = 250;
  c.eval.starts = 100;
  c.seed = 1;
  return c;
}

// The pinned metric baseline run: (x, y, θ) tile coding (method auto: tiles) on the same map
// for 300 episodes with seed 1, evaluated every 150 episodes from 50 test starts.
lab::TrainConfig metricRunConfig() {
  lab::TrainConfig c;
  c.map = "maps/office.json";
  c.repr = rl::ObserverKind::kMetric;
  c.episodes = 300;
  c.eval.every = 150;
  c.eval.starts = 50;
  c.seed = 1;
  return c;
}

// Trains `c` and writes its run folder to `dir` (replaced). False with `error` if the map, the
// session or the folder fails.
bool pinnedTrainingRun(const lab::TrainConfig& c, const std::string& dir, TrainingRun& out,
                       std::string& error) {
  engine::Map map;
  if (!lab::loadConfigMap(c.map, map, error)) return false;
  auto session = lab::startRun(map, c, error);
  if (!session) return false;
  const lab::TrainResult r = lab::train(*session);

  std::error_code ec;
  std::filesystem::remove_all(dir, ec);
  if (!lab::prepareRunFolder(dir, true, error)) return false;
  if (!lab::writeRunFolder(dir, *session, r, error)) return false;
  const std::filesystem::path evalPath = std::filesystem::path(dir) / "eval.csv";
  std::ifstream in(evalPath, std::ios::binary);
  if (!in) {
    error = evalPath.string() + ": cannot be read";
    return false;
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  out.evalCsv = ss.str();
  out.evals = static_cast<int>(r.evals.size());

  // Every episode's length and return too: the first episode where two builds part shows up
  // here even when the evaluations happen to agree.
  out.episodes.clear();
  char line[64];
  for (const lab::EpisodeRecord& e : r.episodes) {
    std::snprintf(line, sizeof line, "%d,%.17g\n", e.steps, e.ret);
    out.episodes += line;
  }
  out.evalHash = determinism::fnv1a(out.evalCsv);
  out.episodesHash = determinism::fnv1a(out.episodes);
  return true;
}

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
  std::printf("%-18s %016" PRIx64 "  pin %016" PRIx64 "  %s\n", name, got, pin,
              ok ? "ok" : "DIFFERS");
  return ok;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 2) {
    std::fprintf(stderr, "usage: %s [RUN_DIR]\n", argv[0]);
    return 2;
  }
  const std::filesystem::path dir =
      argc == 2 ? std::filesystem::path(argv[1])
                : std::filesystem::path(RLPR_BINARY_DIR) / "test-output" / "determinism-check";
  std::printf("determinism check: %s, %s\n", __VERSION__, standardLibrary());

  bool ok = report("world", determinism::scriptedRunHash(simtest::smallOffice(), 42, 3000),
                   determinism::kWorldHash);
  ok = report("sensing", determinism::noisySensingHash(21), determinism::kSensingHash) && ok;

  // The training runs, each in its own folder under `dir`.
  struct Pinned {
    const char* name;
    lab::TrainConfig config;
    int evals;
    uint64_t evalPin, episodesPin;
  };
  const Pinned runs[] = {
      {"default", defaultRunConfig(), 5, determinism::kEvalCsvHash, determinism::kEpisodesHash},
      {"metric", metricRunConfig(), 3, determinism::kMetricEvalCsvHash,
       determinism::kMetricEpisodesHash},
  };
  for (const Pinned& p : runs) {
    TrainingRun run;
    std::string error;
    const std::string runDir = (dir / p.name).string();
    if (!pinnedTrainingRun(p.config, runDir, run, error)) {
      std::fprintf(stderr, "determinism check: %s training run failed: %s\n", p.name,
                   error.c_str());
      return 2;
    }
    const std::string name = p.name;
    bool same = report((name + " eval.csv").c_str(), run.evalHash, p.evalPin);
    same = report((name + " episodes").c_str(), run.episodesHash, p.episodesPin) && same;
    if (run.evals != p.evals) {
      std::printf("%s: %d evaluations, expected %d  DIFFERS\n", p.name, run.evals, p.evals);
      same = false;
    }
    if (!same) std::printf("%s/eval.csv:\n%s", runDir.c_str(), run.evalCsv.c_str());
    ok = same && ok;
  }
  return ok ? 0 : 1;
}
