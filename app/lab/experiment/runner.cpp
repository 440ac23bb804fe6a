// The experiment folder: experiment.json, cells.json, cells/KEY and cells/KEY.part-HOST-PID.
#include "app/lab/experiment/runner.h"

#include <signal.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "app/lab/data_dir.h"
#include "app/lab/experiment/archive.h"
#include "app/lab/experiment/run_cell.h"
#include "app/lab/version.h"
#include "engine/io/atomic_file.h"

namespace fs = std::filesystem;

namespace lab::experiment {
namespace {

using nlohmann::ordered_json;

constexpr const char* kPartTag = ".part-";
// A .part folder of another host counts as running while its heartbeat is this recent.
constexpr double kHeartbeatSeconds = 120.0;

std::string hostName() {
  char buf[256] = {};
  if (gethostname(buf, sizeof buf - 1) != 0) return "unknown";
  return buf;
}

// KEY.part-HOST-PID -> key, host, pid (false if the name is no part folder).
bool parsePartName(const std::string& name, std::string& key, std::string& host, long& pid) {
  const size_t tag = name.find(kPartTag);
  const size_t dash = name.rfind('-');
  if (tag == std::string::npos || dash == std::string::npos || dash < tag + 6) return false;
  key = name.substr(0, tag);
  host = name.substr(tag + 6, dash - tag - 6);
  try {
    size_t used = 0;
    pid = std::stol(name.substr(dash + 1), &used);
    return used == name.size() - dash - 1 && pid > 0 && !key.empty();
  } catch (const std::exception&) {
    return false;
  }
}

// Seconds since the part folder's heartbeat (progress.json, else the folder itself) changed.
double heartbeatAge(const fs::path& part) {
  std::error_code ec;
  fs::path beat = part / "progress.json";
  auto t = fs::last_write_time(fs::exists(beat, ec) ? beat : part, ec);
  if (ec) return 1e9;
  return std::chrono::duration<double>(fs::file_time_type::clock::now() - t).count();
}

enum class PartState { kRunning, kStale, kFailed };

PartState partState(const fs::path& part, const std::string& host, long pid) {
  std::error_code ec;
  if (fs::exists(part / "error.txt", ec)) return PartState::kFailed;
  if (host == hostName()) {
    // Same machine: the worker's process says it (its pid is gone when it was killed).
    const bool alive = kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
    return alive ? PartState::kRunning : PartState::kStale;
  }
  return heartbeatAge(part) < kHeartbeatSeconds ? PartState::kRunning : PartState::kStale;
}

struct PartFolder {
  fs::path path;
  std::string key, host;
  long pid = 0;
  PartState state = PartState::kStale;
};

std::vector<PartFolder> partFolders(const std::string& dir) {
  std::vector<PartFolder> parts;
  std::error_code ec;
  fs::path cells = fs::path(dir) / "cells";
  if (!fs::is_directory(cells, ec)) return parts;
  for (const auto& entry : fs::directory_iterator(cells, ec)) {
    PartFolder p;
    p.path = entry.path();
    if (!entry.is_directory() || !parsePartName(p.path.filename().string(), p.key, p.host, p.pid))
      continue;
    p.state = partState(p.path, p.host, p.pid);
    parts.push_back(std::move(p));
  }
  std::sort(parts.begin(), parts.end(),
            [](const PartFolder& a, const PartFolder& b) { return a.path < b.path; });
  return parts;
}

std::string describeFiles(const ordered_json& experiments) {
  std::string s;
  for (const auto& e : experiments) {
    if (!s.empty()) s += ", ";
    s +=
        e.value("name", "?") + " (" + e.value("file", "?") + ", hash " + e.value("hash", "?") + ")";
  }
  return s;
}

// Whether the experiments of a folder (`theirs`, from its experiment.json) are this run's: the
// same names, and files with the same hash or differing only in their discussion.
bool sameExperiments(const ordered_json& theirs, const ordered_json& mine) {
  std::map<std::string, const ordered_json*> byName;
  for (const auto& e : theirs) byName[e.value("name", "")] = &e;
  if (byName.size() != mine.size()) return false;
  for (const auto& e : mine) {
    auto it = byName.find(e.value("name", ""));
    if (it == byName.end()) return false;
    const ordered_json& t = *it->second;
    if (t.value("hash", "") != e.value("hash", "") &&
        !differOnlyInDiscussion(t.value("text", ""), e.value("text", "")))
      return false;
  }
  return true;
}

}  // namespace

std::string experimentsFolder() { return resolveDataPath("experiments"); }

bool shippedExperimentFiles(bool claimsOnly, std::vector<std::string>& files, std::string& error) {
  files.clear();
  const std::string folder = experimentsFolder();
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(folder, ec))
    if (e.path().extension() == ".json" &&
        (!claimsOnly || e.path().filename().string().rfind("claim", 0) == 0))
      files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  if (files.empty()) {
    error =
        folder + (claimsOnly ? ": no claim files (claim*.json)" : ": no experiment files (*.json)");
    return false;
  }
  return true;
}

bool resolveExperimentFiles(const std::string& nameOrFile, std::vector<std::string>& files,
                            std::string& error) {
  files.clear();
  const std::string folder = experimentsFolder();
  // The book's claims only (claim*.json); the other files (baselines, sweep, ...) run by name.
  if (nameOrFile == "all") return shippedExperimentFiles(true, files, error);
  if (fs::is_regular_file(nameOrFile)) {
    files.push_back(nameOrFile);
    return true;
  }
  const fs::path named = fs::path(folder) / (nameOrFile + ".json");
  if (nameOrFile.find('/') == std::string::npos && fs::is_regular_file(named)) {
    files.push_back(named.string());
    return true;
  }
  error = nameOrFile + ": no such experiment file, and no " + named.string() +
          " (rlpr-lab experiment list shows the shipped ones)";
  return false;
}

bool buildIndex(const std::vector<std::string>& files, int seeds, bool quick, CellIndex& index,
                std::string& error) {
  index = CellIndex{};
  index.programVersion = version();
  index.quick = quick;
  std::set<std::string> names;
  for (const std::string& file : files) {
    auto text = engine::readFile(file, error);
    if (!text) return false;
    Spec spec;
    if (!parseSpec(*text, file, spec, error)) return false;
    if (!names.insert(spec.name).second) {
      error = file + ": name: another experiment file is also called " + spec.name;
      return false;
    }
    std::vector<Cell> cells;
    if (!expandCells(spec, seeds, quick, cells, error)) return false;
    const int n = seeds > 0 ? seeds : (quick ? spec.quick.seeds : spec.seeds);
    index.seeds = std::max(index.seeds, n);
    index.experiments.push_back({spec.name, file, fnv1aHex(*text)});
    for (Cell& c : cells) index.cells.push_back(std::move(c));
  }
  return true;
}

bool prepareFolder(const std::string& dir, const std::vector<std::string>& files,
                   const CellIndex& index, int& removed, std::string& error) {
  removed = 0;
  std::error_code ec;
  fs::create_directories(fs::path(dir) / "cells", ec);
  if (ec) {
    error = dir + ": cannot create the folder (" + ec.message() + ")";
    return false;
  }
  ordered_json mine;
  mine["format"] = "rlpr-experiment-folder";
  mine["version"] = 1;
  mine["program_version"] = index.programVersion;
  mine["experiments"] = ordered_json::array();
  for (size_t i = 0; i < index.experiments.size(); ++i) {
    const ExperimentFile& f = index.experiments[i];
    std::string text;
    if (auto t = engine::readFile(files[i], error))
      text = *t;
    else
      return false;
    mine["experiments"].push_back(
        {{"name", f.name}, {"file", f.file}, {"hash", f.hash}, {"text", text}});
  }
  const std::string stamp = (fs::path(dir) / "experiment.json").string();
  if (fs::exists(stamp)) {
    auto text = engine::readFile(stamp, error);
    if (!text) return false;
    ordered_json theirs = ordered_json::parse(*text, nullptr, false);
    if (theirs.is_discarded() || !theirs.is_object() || !theirs.contains("experiments") ||
        !theirs["experiments"].is_array()) {
      error = stamp + ": not an experiment folder's experiment.json";
      return false;
    }
    const std::string theirVersion = theirs.value("program_version", "?");
    if (!sameExperiments(theirs["experiments"], mine["experiments"]) ||
        theirVersion != index.programVersion) {
      error = dir + " was made by " + describeFiles(theirs["experiments"]) + " with rlpr-lab " +
              theirVersion + "; this run is " + describeFiles(mine["experiments"]) +
              " with rlpr-lab " + index.programVersion +
              ": use another --out, or remove the folder to start again";
      return false;
    }
  } else if (!engine::writeFileAtomic(stamp, mine.dump(2) + "\n", error)) {
    return false;
  }
  // A cell being run by a live worker is not ours to redo; killed ones are redone from scratch.
  for (const PartFolder& p : partFolders(dir)) {
    if (p.state == PartState::kRunning) {
      error = dir + ": cell " + p.key + " is running (" + p.path.filename().string() + "; worker " +
              std::to_string(p.pid) + " on " + p.host +
              "): wait for it to finish or stop it, then run again";
      return false;
    }
    fs::remove_all(p.path, ec);
    if (ec) {
      error = p.path.string() + ": cannot remove a stale cell folder (" + ec.message() + ")";
      return false;
    }
    ++removed;
  }
  return writeCellIndex(dir, index, error);
}

namespace {

// timing.json: wall-clock and CPU times only (the cost model's calibration, the overhead
// measurement) and when the cell finished, in seconds since 1970 (UTC): the folder's wall time,
// which file times cannot give once the folder was archived and checked out elsewhere.
bool writeTiming(const fs::path& part, double cpuSeconds, double cellSeconds, double setupSeconds,
                 std::string& error) {
  ordered_json timing;
  timing["cpu_seconds"] = cpuSeconds;
  timing["cell_seconds"] = cellSeconds;
  timing["setup_seconds"] = setupSeconds;
  timing["finished_at"] =
      std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
  return engine::writeFileAtomic((part / "timing.json").string(), timing.dump(2) + "\n", error);
}

}  // namespace

bool runCellInFolder(const std::string& dir, const std::string& key, std::string& error) {
  const auto t0 = std::chrono::steady_clock::now();
  CellIndex index;
  if (!loadCellIndex(dir, index, error)) return false;
  const Cell* cell = findCell(index, key);
  if (!cell) {
    error = (fs::path(dir) / "cells.json").string() + ": no cell " + key;
    return false;
  }
  const fs::path final = cellDir(dir, key);
  std::error_code ec;
  // Done already (a retried task), unless archived: then a reader needs its table again.
  const bool archived = isArchivedCell(final.string());
  if (fs::is_directory(final, ec) && !archived) return true;
  const fs::path part =
      final.string() + kPartTag + hostName() + "-" + std::to_string(static_cast<long>(getpid()));
  fs::remove_all(part, ec);
  fs::create_directories(part, ec);
  if (ec) {
    error = part.string() + ": cannot create (" + ec.message() + ")";
    return false;
  }
  std::string progressError;
  auto progress = [&](long done, long total) {
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    writeProgress(part.string(), done, total, s, progressError);
  };
  const auto t1 = std::chrono::steady_clock::now();
  timespec cpu0{}, cpu1{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &cpu0);
  if (!runCell(*cell, dir, part.string(), progress, error)) {
    // Kept with the reason, so status tells a failed cell from a killed one.
    std::string ignored;
    engine::writeFileAtomic((part / "error.txt").string(), error + "\n", ignored);
    return false;
  }
  const auto t2 = std::chrono::steady_clock::now();
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &cpu1);
  const double cpuSeconds = static_cast<double>(cpu1.tv_sec - cpu0.tv_sec) +
                            1e-9 * static_cast<double>(cpu1.tv_nsec - cpu0.tv_nsec);
  if (!writeTiming(part, cpuSeconds, std::chrono::duration<double>(t2 - t1).count(),
                   std::chrono::duration<double>(t1 - t0).count(), error))
    return false;
  fs::remove(part / "progress.json", ec);
  // The cell is complete once its folder has the final name on disk (engine/io fsyncs cells/).
  // An archived folder of the same cell (the same results, no table) makes way.
  if (archived) fs::remove_all(final, ec);
  std::string renameError;
  if (!engine::renameDurably(part.string(), final.string(), renameError)) {
    // Another worker finished the same cell first: its folder stands.
    if (fs::is_directory(final) && fs::is_directory(part)) {
      fs::remove_all(part, ec);
      return true;
    }
    error = renameError;
    return false;
  }
  return true;
}

namespace {

// The parts of a --only filter ("EXPERIMENT:" split off into `experiment`), or false if one is
// empty.
bool splitFilter(const std::string& filter, std::string& experiment,
                 std::vector<std::string>& parts) {
  std::string rest = filter;
  const size_t colon = rest.find(':');
  experiment = colon == std::string::npos ? "" : rest.substr(0, colon);
  if (colon != std::string::npos) rest = rest.substr(colon + 1);
  parts.clear();
  size_t start = 0;
  while (true) {
    const size_t slash = rest.find('/', start);
    parts.push_back(rest.substr(start, slash == std::string::npos ? slash : slash - start));
    if (parts.back().empty()) return false;
    if (slash == std::string::npos) break;
    start = slash + 1;
  }
  return colon == std::string::npos || !experiment.empty();
}

bool filterMatches(const std::string& experiment, const std::vector<std::string>& parts,
                   const Cell& c) {
  if (!experiment.empty() && experiment != c.experiment) return false;
  if (parts.size() > c.levels.size() + 1) return false;
  auto match = [](const std::string& part, const std::string& name) {
    return part == "*" || part == name;
  };
  if (!match(parts[0], c.group)) return false;
  for (size_t i = 1; i < parts.size(); ++i)
    if (!match(parts[i], c.levels[i - 1].second)) return false;
  return true;
}

// Adds to `keys` the cells that cells in it read (their `from`), and the ones those read, as far
// as `take` accepts them.
void addSources(const CellIndex& index, std::set<std::string>& keys,
                const std::function<bool(const std::string&)>& take) {
  for (bool grew = true; grew;) {
    grew = false;
    for (const Cell& c : index.cells)
      if (keys.count(c.key) && !c.fromKey.empty() && !keys.count(c.fromKey) && take(c.fromKey)) {
        keys.insert(c.fromKey);
        grew = true;
      }
  }
}

}  // namespace

bool selectCells(const CellIndex& index, const std::vector<std::string>& only,
                 CellIndex& selected, std::string& error) {
  selected = index;
  if (only.empty()) return true;
  std::set<std::string> keys;
  for (const std::string& filter : only) {
    std::string experiment;
    std::vector<std::string> parts;
    if (!splitFilter(filter, experiment, parts)) {
      error = "--only " + filter +
              ": a filter is GROUP[/LEVEL...] or EXPERIMENT:GROUP[/LEVEL...], with no empty part";
      return false;
    }
    size_t matched = 0;
    for (const Cell& c : index.cells)
      if (filterMatches(experiment, parts, c)) {
        keys.insert(c.key);
        ++matched;
      }
    if (matched == 0) {
      std::set<std::string> groups;
      for (const Cell& c : index.cells) groups.insert(c.experiment + ":" + c.group);
      std::string names;
      for (const std::string& g : groups) names += (names.empty() ? "" : ", ") + g;
      error = "--only " + filter + " selects no cell (the groups: " + names + ")";
      return false;
    }
  }
  addSources(index, keys, [](const std::string&) { return true; });
  selected.cells.clear();
  for (const Cell& c : index.cells)
    if (keys.count(c.key)) selected.cells.push_back(c);
  return true;
}

std::vector<const Cell*> pendingCells(const std::string& dir, const CellIndex& index) {
  std::set<std::string> pending;
  for (const Cell& c : index.cells)
    if (!fs::is_directory(cellDir(dir, c.key))) pending.insert(c.key);
  // An archived cell keeps no table: a cell still to run that reads one runs it again.
  addSources(index, pending,
             [&](const std::string& source) { return isArchivedCell(cellDir(dir, source)); });
  std::vector<const Cell*> out;
  std::set<std::string> seen;
  for (const Cell& c : index.cells)
    if (seen.insert(c.key).second && pending.count(c.key)) out.push_back(&c);
  return out;
}

namespace {

// Cells of one experiment and group in each state, a row of the status table.
struct StatusRow {
  size_t cells = 0, done = 0, running = 0, stopped = 0;
};

// The state of each .part folder by key; the message of each failed one goes to status.errors.
std::map<std::string, PartState> readParts(const std::string& dir, FolderStatus& status) {
  std::map<std::string, PartState> parts;
  for (const PartFolder& p : partFolders(dir)) {
    parts[p.key] = p.state;
    if (p.state == PartState::kFailed) {
      std::string e;
      auto msg = engine::readFile((p.path / "error.txt").string(), e);
      std::string line = msg ? *msg : e;
      while (!line.empty() && line.back() == '\n') line.pop_back();
      status.errors.push_back(line);
    }
  }
  return parts;
}

// The status table: a row per experiment and group, the totals, the failures.
std::string statusTable(const std::vector<std::pair<std::string, StatusRow>>& rows,
                        const FolderStatus& status) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "%-32s %7s %7s %8s %8s %7s\n", "experiment group", "cells", "done",
                "running", "stopped", "left");
  std::string text = buf;
  for (const auto& [name, r] : rows) {
    std::snprintf(buf, sizeof buf, "%-32s %7zu %7zu %8zu %8zu %7zu\n", name.c_str(), r.cells,
                  r.done, r.running, r.stopped, r.cells - r.done - r.running - r.stopped);
    text += buf;
  }
  std::snprintf(buf, sizeof buf,
                "%zu cells: %zu done, %zu running, %zu killed, %zu failed, %zu left\n",
                status.cells, status.done, status.running, status.killed, status.failed,
                status.cells - status.done - status.running - status.killed - status.failed);
  text += buf;
  for (const std::string& e : status.errors) text += "failed: " + e + "\n";
  return text;
}

}  // namespace

bool folderStatus(const std::string& dir, FolderStatus& status, std::string& text,
                  std::string& error) {
  CellIndex index;
  if (!loadCellIndex(dir, index, error)) return false;
  status = FolderStatus{};
  const std::map<std::string, PartState> parts = readParts(dir, status);
  // Per experiment and group: cells, done, running, killed or failed, left.
  std::vector<std::pair<std::string, StatusRow>> rows;
  std::set<std::string> counted;
  for (const Cell& c : index.cells) {
    const std::string name = c.experiment + " " + c.group;
    auto it =
        std::find_if(rows.begin(), rows.end(), [&](const auto& r) { return r.first == name; });
    if (it == rows.end()) {
      rows.push_back({name, StatusRow{}});
      it = rows.end() - 1;
    }
    const bool first = counted.insert(c.key).second;
    StatusRow& r = it->second;
    ++r.cells;
    const bool done = fs::is_directory(cellDir(dir, c.key));
    auto part = parts.find(c.key);
    const bool running = !done && part != parts.end() && part->second == PartState::kRunning;
    const bool stopped = !done && part != parts.end() && part->second != PartState::kRunning;
    r.done += done;
    r.running += running;
    r.stopped += stopped;
    if (!first) continue;
    ++status.cells;
    status.done += done;
    status.running += running;
    status.killed += stopped && part->second == PartState::kStale;
    status.failed += stopped && part->second == PartState::kFailed;
  }
  text = statusTable(rows, status);
  return true;
}

}  // namespace lab::experiment
