// Training runs and their run folders (docs/training.md): config.json, map.json, episodes.csv,
// eval.csv, the learned table (agent.bin + agent.csv), summary.json; several seeds in parallel
// with --runs.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "app/lab/config.h"
#include "app/lab/session.h"

namespace lab {

/// Everything a finished run produced.
struct TrainResult {
  std::vector<EpisodeRecord> episodes;
  std::vector<EvalRecord> evals;
  long actions = 0;        ///< actions taken while learning
  double seconds = 0.0;    ///< wall time of learning + evaluation
  size_t statesSeen = 0;   ///< distinct exact observations at the end
};

/// Called after each episode: episodes done, the record, the last evaluation (or nullptr).
using ProgressFn = std::function<void(int, const EpisodeRecord&, const EvalRecord*)>;

/// Trains a session for config.episodes episodes with periodic greedy evaluation.
TrainResult train(Session& session, const ProgressFn& progress = {});

/// Called at the end of each episode (after its evaluation, if one was due) with the result so
/// far; returning false stops training there (e.g. a checkpoint could not be written).
using EpisodeHook = std::function<bool(const TrainResult&)>;

/// Continues `result` (the episodes and evaluations so far, as restored from a checkpoint into
/// `session`; empty: from the start, with the evaluation at episode 0) up to config.episodes.
TrainResult continueTraining(Session& session, TrainResult result, const ProgressFn& progress,
                             const EpisodeHook& hook);

/// Consecutive evaluations whose mean success defines a *sustained* level (a single evaluation
/// from 100 starts has a binomial spread of about 4 points at 80 %, so one lucky evaluation
/// should not count as reaching it).
inline constexpr int kSustainWindow = 3;

/// First evaluated episode whose success rate is >= `level` and stays there on average: the
/// mean over `window` consecutive evaluations from it is >= `level` too (window 1: the first
/// single crossing); -1 if none.
int episodesTo(const std::vector<EvalRecord>& evals, double level, int window = 1);

/// Mean success rate over all evaluations: the area under the learning curve per evaluation.
double meanSuccess(const std::vector<EvalRecord>& evals);

/// The summary line printed after training (success, collisions, steps, episodes, actions/s).
std::string summaryLine(const TrainResult& result, const TrainConfig& config);

/// Creates `dir` for a new run; refuses a folder that already holds a run unless `overwrite`.
bool prepareRunFolder(const std::string& dir, bool overwrite, std::string& error);

/// Writes map.json (a canonical copy of the session's map), config.json (with the copy's
/// map_sha256), episodes.csv, eval.csv, agent.bin, agent.csv and summary.json.
bool writeRunFolder(const std::string& dir, const Session& session, const TrainResult& result,
                    std::string& error);

/// Writes the start of a run folder: map.json and config.json (as writeRunFolder does), so that
/// an interrupted run can be resumed from them.
bool writeRunStart(const std::string& dir, const Session& session, std::string& error);

/// File of a run folder holding the table the run began from, for a run that did not begin
/// from an empty table (a transfer's continued learning, `train --from`): a replay of the run
/// (the side-by-side video) starts from it.
inline constexpr const char* kStartTableFile = "start.bin";

/// Writes `agent`, the table a run begins with, into `dir` as kStartTableFile (atomically).
bool writeStartTable(const std::string& dir, const rl::Agent& agent, std::string& error);

/// Writes episodes.csv and eval.csv of `result` (so far) into `dir`.
bool writeRunRecords(const std::string& dir, const TrainResult& result, std::string& error);

/// The text of a run folder's config.json: the version, the map copy's hash and the
/// configuration (readRunConfig reads it back).
std::string runConfigJson(const TrainConfig& config, const std::string& mapHash);

/// Reads the configuration in a run folder's config.json at `path`: refuses another version of
/// rlpr-lab, a file without the map copy's hash (which `mapHash`, when given, receives) and
/// bad fields (configFromJson).
bool readRunConfig(const std::string& path, TrainConfig& config, std::string* mapHash,
                   std::string& error);

/// Reads config.json and map.json of a run folder (checks as loadRunFolder), complete or not.
bool loadRunStart(const std::string& dir, TrainConfig& config, engine::Map& map,
                  std::string& error);

/// True iff the run folder is complete: summary.json, the last file writeRunFolder writes,
/// exists.
bool runFolderComplete(const std::string& dir);

/// A run folder read back: its configuration, map and learned agent.
struct LoadedRun {
  TrainConfig config;              ///< config.map is the path the run was trained with
  engine::Map map;                 ///< the folder's own copy of the map it was trained on
  std::unique_ptr<rl::Agent> agent;
};

/// Reads config.json, map.json and agent.bin of a run folder; refuses other versions, a map copy
/// that is missing or does not match its recorded hash, incomplete folders (a run that was
/// killed: resume it with `train --resume DIR`) and broken files. Never reads the map at
/// config.map, so a moved folder still loads.
bool loadRunFolder(const std::string& dir, LoadedRun& run, std::string& error);

/// Loads the map of a config (path relative to the working directory, else to the source tree).
bool loadConfigMap(const std::string& path, engine::Map& map, std::string& error);

/// Trains `runs` seeds (config.seed + i) in parallel into dir/run-i and writes the mean and
/// spread of the evaluation curves to dir/eval_summary.csv. Returns false on the first error.
bool trainRuns(const TrainConfig& config, const engine::Map& map, int runs, int threads,
               const std::string& dir, std::vector<TrainResult>& results, std::string& error,
               const std::function<void(int run, int episode)>& progress = {});

/// Mean, standard deviation, min and max of each eval column over runs, one row per eval point.
std::string evalSummaryCsv(const std::vector<TrainResult>& results);

}  // namespace lab
