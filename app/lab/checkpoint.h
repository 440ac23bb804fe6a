// Checkpoints of a training run (docs/reliability.md): at episode boundaries train() writes the
// table, the training generator's state and the records so far into <run>/checkpoint/, so that
// `rlpr-lab train --resume DIR` continues a killed run and ends with the same eval.csv and
// agent.bin as a run that was never interrupted.
#pragma once

#include <string>

#include "app/lab/session.h"
#include "app/lab/training.h"

namespace lab {

/// The folder of a run folder that holds its checkpoint.
inline constexpr const char* kCheckpointDir = "checkpoint";

/// When training writes a checkpoint (at the end of an episode, after its evaluation if due).
struct CheckpointOptions {
  std::string runDir;       ///< the run folder; the checkpoint goes to runDir/checkpoint/
  int everyEpisodes = 0;    ///< episodes between checkpoints (0: by time only)
  double everySeconds = 0;  ///< seconds of training between checkpoints (0: by episodes only)
  /// True iff a checkpoint is ever due.
  bool enabled() const { return everyEpisodes > 0 || everySeconds > 0; }
};

/// Records `options` (without runDir) as checkpoint/options.json of options.runDir, so that
/// `train --resume` checkpoints as the run started.
bool writeCheckpointOptions(const CheckpointOptions& options, std::string& error);

/// Reads checkpoint/options.json of runDir into `options` (runDir and the fields); leaves them
/// if the file does not exist. False with `error` naming the file and field if it is broken.
bool readCheckpointOptions(const std::string& runDir, CheckpointOptions& options,
                           std::string& error);

/// Writes the checkpoint after `result` (the episodes and evaluations so far): the table as
/// checkpoint/agent-<episodes>.bin, then checkpoint/state.json naming it (both atomic, so a
/// kill at any moment leaves the previous or the new checkpoint whole), then removes older
/// tables. Also writes episodes.csv and eval.csv so far into the run folder.
bool writeCheckpoint(const std::string& runDir, const Session& session, const TrainResult& result,
                     std::string& error);

/// An EpisodeHook for continueTraining that writes a checkpoint when `options` say one is due
/// (never after the last episode: the complete run folder follows). On a failed write it sets
/// `error` and stops training.
EpisodeHook checkpointHook(const CheckpointOptions& options, const Session& session,
                           std::string& error);

/// True iff runDir/checkpoint/state.json exists.
bool hasCheckpoint(const std::string& runDir);

/// Restores a checkpoint into `session` (created from the run's config.json and map.json):
/// the table, the generator's state and the episodes done; fills `result` with the records so
/// far. Errors name the file and field.
bool restoreCheckpoint(const std::string& runDir, Session& session, TrainResult& result,
                       std::string& error);

/// Removes the temporary files of atomic writes into runDir that a kill interrupted
/// (`<file>.tmp` and `<file>.tmp.<pid>` of the run folder's files), before a resumed run
/// completes the folder.
void removeInterruptedWrites(const std::string& runDir);

/// Removes runDir/checkpoint (after the run folder is complete).
void removeCheckpoint(const std::string& runDir);

}  // namespace lab
