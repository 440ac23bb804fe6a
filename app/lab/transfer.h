// Knowledge reuse across maps (book ch. 5; docs/method.md): APSST statistics of a learned run, the
// compatibility check between a source run and a new map, zero-shot evaluation of structure
// policies and transfer-versus-scratch learning runs.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "app/lab/session.h"
#include "app/lab/training.h"
#include "rl/apsst.h"
#include "rl/sitsa.h"

namespace lab {

/// APSST statistics of one learned agent (book 5.4, 5.6).
struct RunAnalysis {
  double conf = 0.0;                         ///< Conf, visit-weighted mean of conf, [0, 1]
  std::vector<rl::StructureStats> structures;  ///< every structure, most visited first
  size_t decision = 0;                       ///< structures with cert < theta_cert
  size_t nonDecision = 0;                    ///< |O_NDesc|: cert >= theta_cert (n_min samples)
  size_t distinctObservations = 0;           ///< exact observations the agent stored
  size_t skipped = 0;                        ///< observations left out (Q all zero)
  size_t rare = 0;                           ///< observations left out (visited < n_visit)
  uint64_t visits = 0;                       ///< sum of the structures' visits
};

/// APSST of `agent` sorted by visits, with SITSA's decision / non-decision split.
RunAnalysis analyzeAgent(const rl::Agent& agent, const rl::SitsaConfig& sitsa = {});

/// The analysis as JSON (all structures; structure values as arrays of ints).
std::string analysisJson(const RunAnalysis& a, const rl::Schema& schema,
                         const rl::SitsaConfig& sitsa = {});

/// Empty if a policy learned with `source` on `sourceMap` can act with `target` on `targetMap`
/// (same repr, same observation schema, same palette), else a message saying what differs.
std::string transferIncompatibility(const TrainConfig& source, const engine::Map& sourceMap,
                                    const TrainConfig& target, const engine::Map& targetMap);

/// The APSST structure policy pi_S of a source agent's statistics as a policy on observations
/// (book 5.4): it acts on ssd(o) only, so it runs in any map with the same schema.
PolicyFn structurePolicy(rl::ApsstResult apsst, const rl::ApsstConfig& config = {});

/// Ad hoc transfer (book 5.3): the source's agent with theta_F reset and theta_S kept, the table
/// a new run starts from (startRun; the source is consumed). nullptr with a message if the
/// source learned without tstc.
std::unique_ptr<rl::Agent> structureKnowledge(LoadedRun& source, std::string& error);

/// Loads the run folder `dir` for reuse by a run of `target` on `targetMap`: false with a
/// message if it does not load, cannot act there (transferIncompatibility) or learned on
/// (x, y, θ) (tiles, acmac or grid: no observations).
bool loadReuseSource(const std::string& dir, const TrainConfig& target,
                     const engine::Map& targetMap, LoadedRun& source, std::string& error);

/// What `transfer` does (our choices, docs/learning.md).
struct TransferOptions {
  std::string method = "apsst";  ///< apsst (structure policy, initFromStructure) | tstc
  rl::ApsstConfig apsst;         ///< seeding and structure-policy fallback
};

/// Zero-shot numbers and both learning runs of one transfer.
struct TransferOutcome {
  EvalRecord zeroShot;         ///< the transferred policy on the new map's test starts
  EvalRecord untrained;        ///< an untrained agent on the same starts
  TrainResult transfer;        ///< learning on the new map from the transferred knowledge
  TrainResult scratch;         ///< learning from scratch, same seed and budget
  int transferTo80 = -1;       ///< first evaluated episode with success >= 80 % (-1: never)
  int scratchTo80 = -1;        ///< the same for scratch
  int transferTo80Sustained = -1;  ///< episodesTo(80 %, kSustainWindow) of transfer
  int scratchTo80Sustained = -1;   ///< the same for scratch
};

/// Runs a whole transfer of `source` (its agent is consumed) to `target` (map, seed, episodes
/// already set) and writes outDir/transfer, outDir/scratch and outDir/transfer.json.
/// False with a message on incompatible runs or I/O errors.
bool runTransfer(LoadedRun& source, const engine::Map& sourceMap, const TrainConfig& target,
                 const engine::Map& targetMap, const TransferOptions& options,
                 const std::string& outDir, TransferOutcome& out, std::string& error);

/// What table a new training run begins with when it reuses an earlier run (book ch. 5).
enum class ReuseInit {
  kNone,       ///< an empty table (SITSA alone)
  kApsst,      ///< seeded from the earlier run's structure policy (initFromStructure, book §5.4)
  kStructure,  ///< the earlier TSTC table with its task part cleared (book §5.3.4)
  kTable,      ///< the earlier table as it is: relearning on a changed map
};

/// The name of `init` as `train --init` and reuse.json spell it: none, apsst, structure, table.
const char* reuseInitName(ReuseInit init);

/// Reads a reuseInitName into `init`; false if `name` is none of them.
bool parseReuseInit(const std::string& name, ReuseInit& init);

/// How a new training run reuses an earlier one (train --from DIR with --init and/or --method
/// sitsa; the experiment runner's cells with "reuse").
struct ReuseOptions {
  std::string from;                ///< the earlier run folder
  ReuseInit init = ReuseInit::kNone;  ///< the table the new run begins with
  bool sitsa = false;  ///< learn on Theta(O) built from the earlier run's APSST (book 5.6)
  rl::ApsstConfig apsst;    ///< seeding scale
  rl::SitsaConfig sitsaConfig;  ///< theta_cert, n_min
};

/// What reuse did, for the report and reuse.json.
struct ReuseReport {
  size_t sourceStructures = 0;  ///< structures with APSST statistics in the earlier run
  size_t nonDecision = 0;       ///< |O_NDesc| (sitsa)
  double sourceConf = 0.0;      ///< Conf of the earlier run
};

/// Builds a run of `config` on `map` (startRun) that reuses the earlier run options.from:
/// loads it, checks that it is compatible (loadReuseSource), begins from the table
/// options.init says and sets SITSA's Theta if asked. nullptr with a message on failure.
std::unique_ptr<Session> startReuseRun(const engine::Map& map, const TrainConfig& config,
                                       const ReuseOptions& options, ReuseReport& report,
                                       std::string& error);

/// reuse.json text for a run folder: the options and the report.
std::string reuseJson(const ReuseOptions& options, const ReuseReport& report);

}  // namespace lab
