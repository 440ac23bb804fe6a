// The pinned training run (its pins: tests/determinism/pins.h), shared by
// tests/app/determinism_test.cpp and tests/determinism/determinism_check.cpp.
#pragma once

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "app/lab/session.h"
#include "app/lab/training.h"
#include "tests/determinism/pins.h"

namespace determinism {

/// The outputs of the pinned training run.
struct TrainingRun {
  int evals = 0;              ///< Number of evaluations (5: episodes 0, 250, ..., 1000).
  std::string evalCsv;        ///< eval.csv of the run folder, byte for byte.
  std::string episodes;       ///< One line "steps,return" (return with %.17g) per episode.
  uint64_t evalHash = 0;      ///< fnv1a(evalCsv).
  uint64_t episodesHash = 0;  ///< fnv1a(episodes).
};

/// Trains the default method (le-RLPR + TSTC) on maps/office.json (relative to the working
/// directory, else to the source tree) for 1 000 episodes with seed 1, evaluated every 250
/// episodes from 100 test starts, and writes its run folder to `dir` (replaced). The evaluation
/// fields are set here so that a change of the defaults elsewhere shows up as a change of these
/// fields, not of the pins. False with `error` if the map, the session or the folder fails.
inline bool pinnedTrainingRun(const std::string& dir, TrainingRun& out, std::string& error) {
  lab::TrainConfig c;
  c.map = "maps/office.json";
  c.episodes = 1000;
  c.eval.every = 250;
  c.eval.starts = 100;
  c.seed = 1;
  engine::Map map;
  if (!lab::loadConfigMap(c.map, map, error)) return false;
  auto session = lab::Session::create(map, c, error);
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
  out.evalHash = fnv1a(out.evalCsv);
  out.episodesHash = fnv1a(out.episodes);
  return true;
}

}  // namespace determinism
