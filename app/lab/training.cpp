#include "app/lab/training.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "app/lab/data_dir.h"
#include "app/lab/eval_json.h"
#include "app/lab/sha256.h"
#include "app/lab/version.h"
#include "engine/io/atomic_file.h"
#include "engine/map/map_io.h"
#include "rl/table_io.h"

namespace fs = std::filesystem;

namespace lab {

TrainResult train(Session& session, const ProgressFn& progress) {
  return continueTraining(session, {}, progress, {});
}

TrainResult continueTraining(Session& session, TrainResult result, const ProgressFn& progress,
                             const EpisodeHook& hook) {
  const TrainConfig& cfg = session.config();
  auto t0 = std::chrono::steady_clock::now();
  result.episodes.reserve(static_cast<size_t>(std::max(cfg.episodes, 0)));
  auto evalNow = [&](int episode) {
    EvalRecord e = session.evaluate(session.testStarts());
    e.episode = episode;
    result.evals.push_back(e);
  };
  if (result.episodes.empty() && result.evals.empty()) evalNow(0);
  for (int ep = static_cast<int>(result.episodes.size()) + 1; ep <= cfg.episodes; ++ep) {
    EpisodeRecord r = session.trainEpisode();
    result.actions += r.steps;
    result.episodes.push_back(r);
    bool evalDue = (cfg.eval.every > 0 && ep % cfg.eval.every == 0) || ep == cfg.episodes;
    if (evalDue) evalNow(ep);
    if (progress) progress(ep, r, evalDue ? &result.evals.back() : nullptr);
    if (hook && !hook(result)) break;
  }
  result.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  result.statesSeen = session.agent().distinctObservations();
  return result;
}

int episodesTo(const std::vector<EvalRecord>& evals, double level, int window) {
  const size_t w = static_cast<size_t>(std::max(1, window));
  for (size_t i = 0; i + w <= evals.size(); ++i) {
    if (evals[i].successRate < level) continue;
    double sum = 0.0;
    for (size_t k = i; k < i + w; ++k) sum += evals[k].successRate;
    if (sum / static_cast<double>(w) >= level) return evals[i].episode;
  }
  return -1;
}

double meanSuccess(const std::vector<EvalRecord>& evals) {
  double sum = 0.0;
  for (const EvalRecord& e : evals) sum += e.successRate;
  return evals.empty() ? 0.0 : sum / static_cast<double>(evals.size());
}

std::string summaryLine(const TrainResult& result, const TrainConfig& config) {
  const EvalRecord& e = result.evals.back();
  char quality[160];
  if (e.meanSteps && e.meanPathRatio)
    std::snprintf(quality, sizeof quality, "mean steps to goal %.1f, path %.2f x shortest",
                  *e.meanSteps, *e.meanPathRatio);
  else if (e.meanSteps)
    std::snprintf(quality, sizeof quality, "mean steps to goal %.1f", *e.meanSteps);
  else
    std::snprintf(quality, sizeof quality, "no successful test episode");
  char buf[640];
  std::snprintf(buf, sizeof buf,
                "%s on %s, seed %llu: %d episodes, greedy success %.1f %% (%d of %d), "
                "collisions %.1f %%, %s, %zu observations, %.0f actions/s",
                rl::observerName(config.repr), config.map.c_str(),
                static_cast<unsigned long long>(config.seed), config.episodes,
                100.0 * e.successRate, e.successes, e.starts, 100.0 * e.collisionRate, quality,
                result.statesSeen,
                result.seconds > 0 ? static_cast<double>(result.actions) / result.seconds : 0.0);
  return buf;
}

bool prepareRunFolder(const std::string& dir, bool overwrite, std::string& error) {
  std::error_code ec;
  if (fs::exists(fs::path(dir) / "config.json", ec) && !overwrite) {
    error = dir + ": already holds a run (config.json exists); choose another --out or pass "
                  "--force to replace it";
    if (!runFolderComplete(dir))
      error = dir + ": holds an unfinished run (no summary.json): continue it with rlpr-lab " +
              "train --resume " + dir + ", or pass --force to replace it";
    return false;
  }
  fs::create_directories(dir, ec);
  if (ec) {
    error = dir + ": cannot create folder (" + ec.message() + ")";
    return false;
  }
  // A replaced run's start table would tell a replay the new run began from it.
  fs::remove(fs::path(dir) / kStartTableFile, ec);
  return true;
}

namespace {

// The run folder's map copy and the config.json key of its hash.
constexpr const char* kRunMapFile = "map.json";
constexpr const char* kMapHashKey = "map_sha256";

std::string episodesCsv(const TrainResult& r) {
  std::string s = "episode,return,steps,success,collision,epsilon,states_seen,wall_s\n";
  char buf[256];
  for (const EpisodeRecord& e : r.episodes) {
    std::snprintf(buf, sizeof buf, "%d,%.6g,%d,%d,%d,%.6g,%zu,%.4f\n", e.episode, e.ret, e.steps,
                  e.success ? 1 : 0, e.collision ? 1 : 0, e.epsilon, e.statesSeen, e.wallSeconds);
    s += buf;
  }
  return s;
}

// A CSV cell of a value that may be missing: the number, or nothing.
std::string optionalCell(const std::optional<double>& v) {
  if (!v) return "";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", *v);
  return buf;
}

std::string evalCsv(const TrainResult& r) {
  std::string s =
      "episode,success_rate,collision_rate,mean_steps,mean_return,states_seen,path_ratio,"
      "successes,starts\n";
  char buf[256];
  for (const EvalRecord& e : r.evals) {
    std::snprintf(buf, sizeof buf, "%d,%.6g,%.6g,%s,%.6g,%zu,%s,%d,%d\n", e.episode,
                  e.successRate, e.collisionRate, optionalCell(e.meanSteps).c_str(),
                  e.meanReturn, e.statesSeen, optionalCell(e.meanPathRatio).c_str(), e.successes,
                  e.starts);
    s += buf;
  }
  return s;
}

std::string summaryJson(const TrainResult& r, const TrainConfig& c, double holdoutShare) {
  nlohmann::ordered_json j;
  const EvalRecord& e = r.evals.back();
  j["version"] = version();
  j["repr"] = rl::observerName(c.repr);
  j["method"] = rl::methodName(c.agent.method);
  j["map"] = c.map;
  j["seed"] = c.seed;
  j["episodes"] = c.episodes;
  // The budget and the last evaluation bound every episodes_to_* below: -1 means "not within
  // episodes_budget" (right-censored there), not "never".
  j["episodes_budget"] = c.episodes;
  j["episodes_done"] = r.episodes.size();
  j["last_eval_episode"] = e.episode;
  j["evaluations"] = r.evals.size();
  j["holdout_radius"] = c.eval.holdoutRadius;
  j["holdout_share"] = holdoutShare;
  j.update(evalJson(e));
  j["states_seen"] = r.statesSeen;
  j["actions"] = r.actions;
  j["seconds"] = r.seconds;
  j["actions_per_s"] = r.seconds > 0 ? static_cast<double>(r.actions) / r.seconds : 0.0;
  j["episodes_to_80"] = episodesTo(r.evals, 0.8);
  j["episodes_to_90"] = episodesTo(r.evals, 0.9);
  j["episodes_to_80_sustained"] = episodesTo(r.evals, 0.8, kSustainWindow);
  j["mean_success"] = meanSuccess(r.evals);
  return j.dump(2) + "\n";
}

bool readFile(const std::string& path, std::string& out, std::string& error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error = path + ": cannot open";
    return false;
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  out = ss.str();
  return true;
}

}  // namespace

bool writeRunStart(const std::string& dir, const Session& session, std::string& error) {
  fs::path d(dir);
  const TrainConfig& c = session.config();
  // The folder keeps its own copy of the map (canonical form) and names it by hash in
  // config.json, so it still evaluates and renders once the original path is gone or changed.
  const std::string mapText = engine::mapToJson(session.map());
  return engine::writeFileAtomic((d / kRunMapFile).string(), mapText, error) &&
         engine::writeFileAtomic((d / "config.json").string(),
                                 runConfigJson(c, sha256Hex(mapText)), error);
}

std::string runConfigJson(const TrainConfig& config, const std::string& mapHash) {
  // config.json carries the version next to the configuration so a rerun can check it.
  auto j = nlohmann::ordered_json::parse(configToJson(config));
  nlohmann::ordered_json withVersion;
  withVersion["rlpr_lab_version"] = version();
  withVersion[kMapHashKey] = mapHash;
  for (auto it = j.begin(); it != j.end(); ++it) withVersion[it.key()] = it.value();
  return withVersion.dump(2) + "\n";
}

bool writeRunRecords(const std::string& dir, const TrainResult& result, std::string& error) {
  fs::path d(dir);
  return engine::writeFileAtomic((d / "episodes.csv").string(), episodesCsv(result), error) &&
         engine::writeFileAtomic((d / "eval.csv").string(), evalCsv(result), error);
}

bool runFolderComplete(const std::string& dir) {
  std::error_code ec;
  return fs::exists(fs::path(dir) / "summary.json", ec);
}

bool writeRunFolder(const std::string& dir, const Session& session, const TrainResult& result,
                    std::string& error) {
  fs::path d(dir);
  // summary.json last: it marks the folder complete.
  return writeRunStart(dir, session, error) && writeRunRecords(dir, result, error) &&
         engine::writeFileAtomic((d / "agent.bin").string(),
                                 rl::serializeAgent(session.agent(), version()), error) &&
         engine::writeFileAtomic((d / "agent.csv").string(), rl::agentCsv(session.agent()),
                                 error) &&
         engine::writeFileAtomic((d / "summary.json").string(),
                                 summaryJson(result, session.config(), session.heldOutShare()),
                                 error);
}

bool writeStartTable(const std::string& dir, const rl::Agent& agent, std::string& error) {
  return engine::writeFileAtomic((fs::path(dir) / kStartTableFile).string(),
                                 rl::serializeAgent(agent, version()), error);
}

bool loadConfigMap(const std::string& path, engine::Map& map, std::string& error) {
  const std::string p = resolveDataPath(path);
  auto m = engine::loadMap(p, error);
  if (!m) {
    error += dataPathNote(p);
    return false;
  }
  map = std::move(*m);
  return true;
}

bool readRunConfig(const std::string& cfgPath, TrainConfig& cfg, std::string* mapHash,
                   std::string& error) {
  std::string text;
  if (!readFile(cfgPath, text, error)) return false;
  auto j = nlohmann::ordered_json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) {
    error = cfgPath + ": not valid JSON";
    return false;
  }
  auto v = j.find("rlpr_lab_version");
  if (v == j.end() || !v->is_string()) {
    error = cfgPath + ": rlpr_lab_version missing: not a run folder of rlpr-lab";
    return false;
  }
  if (v->get<std::string>() != version()) {
    error = cfgPath + ": written by rlpr-lab " + v->get<std::string>() + ", this is " +
            version() + "; retrain with this version";
    return false;
  }
  auto h = j.find(kMapHashKey);
  if (h == j.end() || !h->is_string()) {
    error = cfgPath + ": " + kMapHashKey + " missing: the run folder keeps no map copy (" +
            kRunMapFile + "); retrain with this version";
    return false;
  }
  if (mapHash) *mapHash = h->get<std::string>();
  j.erase("rlpr_lab_version");
  j.erase(kMapHashKey);
  return configFromJson(j.dump(), cfgPath, cfg, error);
}

bool loadRunStart(const std::string& dir, TrainConfig& cfg, engine::Map& mapOut,
                  std::string& error) {
  fs::path d(dir);
  if (!fs::is_directory(d)) {
    error = dir + ": not a run folder (no such directory)";
    return false;
  }
  const std::string cfgPath = (d / "config.json").string();
  std::string hash;
  if (!readRunConfig(cfgPath, cfg, &hash, error)) return false;
  // The map is the folder's copy, checked against the hash recorded when the run was written.
  const std::string mapPath = (d / kRunMapFile).string();
  std::string mapText;
  if (!readFile(mapPath, mapText, error)) return false;
  if (sha256Hex(mapText) != hash) {
    error = mapPath + ": does not match " + kMapHashKey + " of " + cfgPath +
            " (the copy was changed or replaced)";
    return false;
  }
  auto map = engine::parseMap(mapText, mapPath, error);
  if (!map) return false;
  mapOut = std::move(*map);
  return true;
}

bool loadRunFolder(const std::string& dir, LoadedRun& run, std::string& error) {
  TrainConfig cfg;
  engine::Map map;
  if (!loadRunStart(dir, cfg, map, error)) return false;
  if (!runFolderComplete(dir)) {
    error = dir + ": the run is not complete (no summary.json; killed?): continue it with "
                  "rlpr-lab train --resume " + dir;
    return false;
  }
  fs::path d(dir);
  // The observer's schema is all the table needs to be read against.
  auto perception = Perception::create(map, cfg, error);
  if (!perception) return false;
  auto agent = rl::loadAgent((d / "agent.bin").string(), perception->observer().schema(),
                             version(), error);
  if (!agent) return false;
  run.config = cfg;
  run.map = std::move(map);
  run.agent = std::move(agent);
  return true;
}

std::string evalSummaryCsv(const std::vector<TrainResult>& results) {
  std::string s =
      "episode,runs,success_mean,success_sd,success_min,success_max,collision_mean,"
      "collision_sd,steps_mean,steps_sd,states_mean,path_ratio_mean,path_ratio_sd,steps_runs,"
      "path_ratio_runs\n";
  if (results.empty()) return s;
  size_t rows = results[0].evals.size();
  for (const auto& r : results) rows = std::min(rows, r.evals.size());
  // Mean, sd (n - 1), min and max over the runs that have the value; n = 0: all missing.
  struct Stat {
    size_t n = 0;
    double mean = 0.0, sd = 0.0, lo = 0.0, hi = 0.0;
  };
  char buf[640];
  for (size_t i = 0; i < rows; ++i) {
    auto stat = [&](auto get) {
      Stat st;
      double sum = 0, sq = 0;
      st.lo = 1e300;
      st.hi = -1e300;
      for (const auto& r : results) {
        const std::optional<double> v = get(r.evals[i]);
        if (!v) continue;
        const double x = *v;
        ++st.n;
        sum += x;
        sq += x * x;
        st.lo = std::min(st.lo, x);
        st.hi = std::max(st.hi, x);
      }
      const double n = static_cast<double>(st.n);
      if (st.n > 0) st.mean = sum / n;
      st.sd = st.n > 1 ? std::sqrt(std::max(0.0, (sq - n * st.mean * st.mean) / (n - 1))) : 0.0;
      return st;
    };
    auto cell = [](const Stat& st, double v) {
      return st.n > 0 ? optionalCell(v) : std::string();
    };
    const Stat su = stat([](const EvalRecord& e) { return std::optional<double>(e.successRate); });
    const Stat co =
        stat([](const EvalRecord& e) { return std::optional<double>(e.collisionRate); });
    const Stat st = stat([](const EvalRecord& e) { return e.meanSteps; });
    const Stat ob = stat([](const EvalRecord& e) {
      return std::optional<double>(static_cast<double>(e.statesSeen));
    });
    const Stat pr = stat([](const EvalRecord& e) { return e.meanPathRatio; });
    std::snprintf(buf, sizeof buf, "%d,%zu,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%s,%s,%.6g,%s,%s,%zu,%zu\n",
                  results[0].evals[i].episode, results.size(), su.mean, su.sd, su.lo, su.hi,
                  co.mean, co.sd, cell(st, st.mean).c_str(), cell(st, st.sd).c_str(), ob.mean,
                  cell(pr, pr.mean).c_str(), cell(pr, pr.sd).c_str(), st.n, pr.n);
    s += buf;
  }
  return s;
}

bool trainRuns(const TrainConfig& config, const engine::Map& map, int runs, int threads,
               const std::string& dir, std::vector<TrainResult>& results, std::string& error,
               const std::function<void(int, int)>& progress) {
  results.assign(static_cast<size_t>(runs), TrainResult{});
  std::vector<std::string> errors(static_cast<size_t>(runs));
  std::mutex progressMutex;
  int next = 0;
  std::mutex nextMutex;
  // Each worker takes the next run index; runs are independent and individually seeded.
  auto worker = [&]() {
    for (;;) {
      int i;
      {
        std::lock_guard<std::mutex> lock(nextMutex);
        if (next >= runs) return;
        i = next++;
      }
      TrainConfig c = config;
      c.seed = config.seed + static_cast<uint64_t>(i);
      std::string err;
      auto session = startRun(map, c, err);
      std::string runDir = (fs::path(dir) / ("run-" + std::to_string(i))).string();
      if (session && prepareRunFolder(runDir, true, err)) {
        results[static_cast<size_t>(i)] =
            train(*session, [&](int ep, const EpisodeRecord&, const EvalRecord*) {
              if (!progress) return;
              std::lock_guard<std::mutex> lock(progressMutex);
              progress(i, ep);
            });
        writeRunFolder(runDir, *session, results[static_cast<size_t>(i)], err);
      }
      errors[static_cast<size_t>(i)] = err;
    }
  };
  std::vector<std::thread> pool;
  int n = std::max(1, std::min(threads, runs));
  for (int t = 0; t < n; ++t) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  for (int i = 0; i < runs; ++i)
    if (!errors[static_cast<size_t>(i)].empty()) {
      error = "run " + std::to_string(i) + ": " + errors[static_cast<size_t>(i)];
      return false;
    }
  return engine::writeFileAtomic((fs::path(dir) / "eval_summary.csv").string(),
                                 evalSummaryCsv(results), error);
}

}  // namespace lab
