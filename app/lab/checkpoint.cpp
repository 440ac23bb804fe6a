#include "app/lab/checkpoint.h"

#include <chrono>
#include <filesystem>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <nlohmann/json.hpp>

#include "app/lab/version.h"
#include "engine/io/atomic_file.h"
#include "rl/table_io.h"

namespace fs = std::filesystem;

namespace lab {

namespace {

constexpr const char* kStateFile = "state.json";
constexpr const char* kOptionsFile = "options.json";
constexpr const char* kFormat = "rlpr-checkpoint";

nlohmann::json optionalValue(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

// Records as arrays of numbers; nlohmann writes doubles so that they read back exactly.
nlohmann::json episodeJson(const EpisodeRecord& e) {
  return {e.episode,           e.ret,     e.steps,      e.success ? 1 : 0,
          e.collision ? 1 : 0, e.epsilon, e.statesSeen, e.wallSeconds};
}

nlohmann::json evalRecordJson(const EvalRecord& e) {
  return {e.episode,     e.starts,        e.successes,
          e.successRate, e.collisionRate, optionalValue(e.meanSteps),
          e.meanReturn,  e.statesSeen,    optionalValue(e.meanPathRatio)};
}

// Reads element i of a record array as T; false if it is missing or of another type.
template <typename T>
bool element(const nlohmann::json& a, size_t i, T& out) {
  if (i >= a.size()) return false;
  const nlohmann::json& v = a[i];
  if constexpr (std::is_same_v<T, double>) {
    if (!v.is_number()) return false;
  } else {
    if (!v.is_number_integer() && !v.is_number_unsigned()) return false;
  }
  out = v.get<T>();
  return true;
}

bool optionalElement(const nlohmann::json& a, size_t i, std::optional<double>& out) {
  if (i >= a.size()) return false;
  if (a[i].is_null()) {
    out.reset();
    return true;
  }
  double v = 0.0;
  if (!element(a, i, v)) return false;
  out = v;
  return true;
}

bool readEpisode(const nlohmann::json& a, EpisodeRecord& e) {
  int success = 0, collision = 0;
  const bool ok = a.is_array() && a.size() == 8 && element(a, 0, e.episode) &&
                  element(a, 1, e.ret) && element(a, 2, e.steps) && element(a, 3, success) &&
                  element(a, 4, collision) && element(a, 5, e.epsilon) &&
                  element(a, 6, e.statesSeen) && element(a, 7, e.wallSeconds);
  e.success = success != 0;
  e.collision = collision != 0;
  return ok;
}

bool readEval(const nlohmann::json& a, EvalRecord& e) {
  return a.is_array() && a.size() == 9 && element(a, 0, e.episode) && element(a, 1, e.starts) &&
         element(a, 2, e.successes) && element(a, 3, e.successRate) &&
         element(a, 4, e.collisionRate) && optionalElement(a, 5, e.meanSteps) &&
         element(a, 6, e.meanReturn) && element(a, 7, e.statesSeen) &&
         optionalElement(a, 8, e.meanPathRatio);
}

bool createCheckpointDir(const fs::path& dir, std::string& error) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (!ec) return true;
  error = dir.string() + ": cannot create folder (" + ec.message() + ")";
  return false;
}

}  // namespace

bool writeCheckpointOptions(const CheckpointOptions& options, std::string& error) {
  const fs::path dir = fs::path(options.runDir) / kCheckpointDir;
  if (!createCheckpointDir(dir, error)) return false;
  nlohmann::json j;
  j["every_episodes"] = options.everyEpisodes;
  j["every_seconds"] = options.everySeconds;
  return engine::writeFileAtomic((dir / kOptionsFile).string(), j.dump(2) + "\n", error);
}

bool readCheckpointOptions(const std::string& runDir, CheckpointOptions& options,
                           std::string& error) {
  const fs::path path = fs::path(runDir) / kCheckpointDir / kOptionsFile;
  std::error_code ec;
  if (!fs::exists(path, ec)) return true;
  std::optional<std::string> text = engine::readFile(path.string(), error);
  if (!text) return false;
  const nlohmann::json j = nlohmann::json::parse(*text, nullptr, false);
  auto bad = [&](const std::string& field, const std::string& what) {
    error = path.string() + ": " + field + ": " + what;
    return false;
  };
  if (j.is_discarded() || !j.is_object()) return bad("(file)", "not valid JSON");
  if (!j.contains("every_episodes") || !j["every_episodes"].is_number_integer() ||
      j["every_episodes"].get<long long>() < 0 || j["every_episodes"].get<long long>() > 1000000000)
    return bad("every_episodes", "expected an integer in [0, 1000000000]");
  if (!j.contains("every_seconds") || !j["every_seconds"].is_number() ||
      !(j["every_seconds"].get<double>() >= 0.0))
    return bad("every_seconds", "expected a number >= 0");
  options.runDir = runDir;
  options.everyEpisodes = j["every_episodes"].get<int>();
  options.everySeconds = j["every_seconds"].get<double>();
  return true;
}

bool writeCheckpoint(const std::string& runDir, const Session& session, const TrainResult& result,
                     std::string& error) {
  const fs::path dir = fs::path(runDir) / kCheckpointDir;
  if (!createCheckpointDir(dir, error)) return false;
  const int episodes = static_cast<int>(result.episodes.size());
  const std::string table = "agent-" + std::to_string(episodes) + ".bin";
  if (!engine::writeFileAtomic((dir / table).string(),
                               rl::serializeAgent(session.agent(), version()), error))
    return false;
  nlohmann::json j;
  j["format"] = kFormat;
  j["rlpr_lab_version"] = version();
  j["episodes_done"] = episodes;
  j["table"] = table;
  j["rng"] = session.trainingRngState();
  j["actions"] = result.actions;
  j["seconds"] = result.seconds;
  nlohmann::json eps = nlohmann::json::array(), evals = nlohmann::json::array();
  for (const EpisodeRecord& e : result.episodes) eps.push_back(episodeJson(e));
  for (const EvalRecord& e : result.evals) evals.push_back(evalRecordJson(e));
  j["episodes"] = std::move(eps);
  j["evals"] = std::move(evals);
  if (!engine::writeFileAtomic((dir / kStateFile).string(), j.dump() + "\n", error)) return false;
  // Older tables are no longer named by state.json.
  std::error_code ec;
  for (const fs::directory_entry& f : fs::directory_iterator(dir, ec)) {
    const std::string name = f.path().filename().string();
    if (name != table && name.rfind("agent-", 0) == 0) fs::remove(f.path(), ec);
  }
  return writeRunRecords(runDir, result, error);
}

EpisodeHook checkpointHook(const CheckpointOptions& options, const Session& session,
                           std::string& error) {
  auto last =
      std::make_shared<std::chrono::steady_clock::time_point>(std::chrono::steady_clock::now());
  return [options, &session, &error, last](const TrainResult& result) {
    const int done = static_cast<int>(result.episodes.size());
    if (done >= session.config().episodes) return true;
    const auto now = std::chrono::steady_clock::now();
    const bool byEpisodes = options.everyEpisodes > 0 && done % options.everyEpisodes == 0;
    const bool byTime = options.everySeconds > 0 &&
                        std::chrono::duration<double>(now - *last).count() >= options.everySeconds;
    if (!byEpisodes && !byTime) return true;
    *last = now;
    return writeCheckpoint(options.runDir, session, result, error);
  };
}

bool hasCheckpoint(const std::string& runDir) {
  std::error_code ec;
  return fs::exists(fs::path(runDir) / kCheckpointDir / kStateFile, ec);
}

bool restoreCheckpoint(const std::string& runDir, Session& session, TrainResult& result,
                       std::string& error) {
  const fs::path dir = fs::path(runDir) / kCheckpointDir;
  const std::string path = (dir / kStateFile).string();
  std::optional<std::string> text = engine::readFile(path, error);
  if (!text) return false;
  const nlohmann::json j = nlohmann::json::parse(*text, nullptr, false);
  auto bad = [&](const std::string& field, const std::string& what) {
    error = path + ": " + field + ": " + what;
    return false;
  };
  if (j.is_discarded() || !j.is_object()) return bad("(file)", "not valid JSON");
  if (j.value("format", "") != kFormat) return bad("format", "expected \"rlpr-checkpoint\"");
  const std::string written = j.value("rlpr_lab_version", "");
  if (written != version())
    return bad("rlpr_lab_version", "written by rlpr-lab " + written + ", this is " + version());
  if (!j.contains("episodes_done") || !j["episodes_done"].is_number_integer())
    return bad("episodes_done", "expected an integer");
  const int done = j["episodes_done"].get<int>();
  if (done < 0 || done > session.config().episodes)
    return bad("episodes_done", std::to_string(done) + " is outside [0, " +
                                    std::to_string(session.config().episodes) + "]");
  if (!j.contains("episodes") || !j["episodes"].is_array() ||
      j["episodes"].size() != static_cast<size_t>(done))
    return bad("episodes", "expected " + std::to_string(done) + " episode records");
  if (!j.contains("evals") || !j["evals"].is_array()) return bad("evals", "expected an array");
  TrainResult r;
  for (size_t i = 0; i < j["episodes"].size(); ++i) {
    EpisodeRecord e;
    if (!readEpisode(j["episodes"][i], e) || e.episode != static_cast<int>(i) + 1)
      return bad("episodes[" + std::to_string(i) + "]", "not an episode record");
    r.actions += e.steps;
    r.episodes.push_back(e);
  }
  for (size_t i = 0; i < j["evals"].size(); ++i) {
    EvalRecord e;
    if (!readEval(j["evals"][i], e) || e.episode > done)
      return bad("evals[" + std::to_string(i) + "]", "not an evaluation record");
    r.evals.push_back(e);
  }
  if (j.contains("seconds") && j["seconds"].is_number()) r.seconds = j["seconds"].get<double>();
  const std::string table = j.value("table", "");
  if (table.empty() || table.find('/') != std::string::npos)
    return bad("table", "expected the file name of the checkpoint's table");
  auto agent = rl::loadAgent((dir / table).string(), session.observer().schema(), version(), error);
  if (!agent) return false;
  if (agent->episodes() != done)
    return bad("table", table + " holds " + std::to_string(agent->episodes()) +
                            " episodes, expected " + std::to_string(done));
  if (!j.contains("rng") || !j["rng"].is_string() ||
      !session.restoreTraining(j["rng"].get<std::string>(), done))
    return bad("rng", "not a generator state");
  session.setAgent(std::move(agent));
  result = std::move(r);
  return true;
}

void removeInterruptedWrites(const std::string& runDir) {
  static const std::set<std::string> kRunFiles{"config.json", "map.json",  "episodes.csv",
                                               "eval.csv",    "agent.bin", "agent.csv",
                                               "summary.json"};
  std::error_code ec;
  for (const fs::directory_entry& f : fs::directory_iterator(runDir, ec)) {
    const std::string name = f.path().filename().string();
    const size_t at = name.find(".tmp");
    if (at == std::string::npos || !kRunFiles.count(name.substr(0, at))) continue;
    const std::string rest = name.substr(at + 4);  // "" or ".<pid>"
    const bool pid = rest.size() > 1 && rest[0] == '.' &&
                     rest.find_first_not_of("0123456789", 1) == std::string::npos;
    if (rest.empty() || pid) fs::remove(f.path(), ec);
  }
}

void removeCheckpoint(const std::string& runDir) {
  std::error_code ec;
  fs::remove_all(fs::path(runDir) / kCheckpointDir, ec);
}

}  // namespace lab
