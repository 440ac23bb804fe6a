// Running one cell of an experiment into a folder (docs/experiments.md, Kinds and
// measures.json): a training run, an evaluation of a trained run, or a measurement.
#pragma once

#include <functional>
#include <string>

#include "app/lab/experiment/spec.h"
#include "app/lab/session.h"

namespace lab::experiment {

/// Progress of a running cell: episodes (or poses) done and the total.
using CellProgress = std::function<void(long done, long total)>;

/// Episodes between two progress calls of a training cell.
inline constexpr int kProgressEvery = 100;

/// Runs `cell` into `partDir` (an existing empty folder): the kind's files, cell.json (the
/// definition its key hashes) and measures.json. A cell with a source reads
/// experimentDir/cells/FROMKEY. Calls `progress` at the start, every kProgressEvery episodes and
/// at the end. False with a message naming the cell on bad input or I/O errors.
bool runCell(const Cell& cell, const std::string& experimentDir, const std::string& partDir,
             const CellProgress& progress, std::string& error);

/// measures.json of a training run: `budget` is the episode budget (censoring level).
std::string trainMeasuresJson(const std::vector<EvalRecord>& evals, int budget,
                              size_t distinctObservations, long actions, double cpuSeconds);

/// measures.json of one evaluation.
std::string evalMeasuresJson(const EvalRecord& e);

/// Writes progress.json ({"done", "total", "seconds"}: units done, units in all, seconds since
/// the cell started) atomically into `dir`; the heartbeat that `experiment status` reads.
bool writeProgress(const std::string& dir, long done, long total, double seconds,
                   std::string& error);

}  // namespace lab::experiment
