// Archives of experiment folders: a copy without learned tables (archive.h).
#include "app/lab/experiment/archive.h"

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>

#include "app/lab/experiment/cell_index.h"
#include "app/lab/experiment/results.h"
#include "engine/io/atomic_file.h"

namespace lab::experiment {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

namespace {

bool endsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// FROM's bytes to TO; timing.json gains the cell's finish time (`finished_at`, cellFinishedAt)
// if the cell was written before the runner kept it there: a checkout keeps no file times.
bool copyFile(const fs::path& from, const fs::path& to, ArchiveStats& stats, std::string& error) {
  auto bytes = engine::readFile(from.string(), error);
  if (!bytes) return false;
  if (from.filename() == "timing.json") {
    ordered_json j = ordered_json::parse(*bytes, nullptr, false);
    const double finishedAt = cellFinishedAt(from.parent_path().string());
    if (j.is_object() && !j.contains("finished_at") && finishedAt > 0.0) {
      j["finished_at"] = finishedAt;
      *bytes = j.dump(2) + "\n";
    }
  }
  if (!engine::writeFileAtomic(to.string(), *bytes, error)) return false;
  ++stats.files;
  stats.bytes += bytes->size();
  return true;
}

// The files an archived cell already left out (its marker), to carry them into the new marker.
std::set<std::string> droppedBefore(const fs::path& cell) {
  std::set<std::string> names;
  std::string error;
  auto text = engine::readFile((cell / kArchivedMarker).string(), error);
  if (!text) return names;
  ordered_json j = ordered_json::parse(*text, nullptr, false);
  if (j.is_object() && j.contains("dropped") && j["dropped"].is_array())
    for (const auto& n : j["dropped"])
      if (n.is_string()) names.insert(n.get<std::string>());
  return names;
}

// One finished cell: its kept files and a marker naming the others.
bool archiveCell(const fs::path& from, const fs::path& to, ArchiveStats& stats,
                 std::string& error) {
  std::error_code ec;
  fs::create_directories(to, ec);
  if (ec) {
    error = to.string() + ": cannot create (" + ec.message() + ")";
    return false;
  }
  std::set<std::string> dropped = droppedBefore(from);
  std::vector<fs::path> entries;
  for (const auto& e : fs::directory_iterator(from, ec)) entries.push_back(e.path());
  if (ec) {
    error = from.string() + ": cannot list (" + ec.message() + ")";
    return false;
  }
  std::sort(entries.begin(), entries.end());
  for (const fs::path& p : entries) {
    const std::string name = p.filename().string();
    if (name == kArchivedMarker) continue;
    if (!fs::is_regular_file(p) || leftOutOfArchive(name)) {
      dropped.insert(fs::is_directory(p) ? name + "/" : name);
      ++stats.dropped;
      continue;
    }
    if (!copyFile(p, to / name, stats, error)) return false;
  }
  ordered_json marker;
  marker["format"] = "rlpr-archived-cell";
  marker["version"] = 1;
  marker["dropped"] = std::vector<std::string>(dropped.begin(), dropped.end());
  if (!engine::writeFileAtomic((to / kArchivedMarker).string(), marker.dump(2) + "\n", error))
    return false;
  ++stats.cells;
  return true;
}

}  // namespace

bool leftOutOfArchive(const std::string& file) {
  return endsWith(file, ".bin") || file == "agent.csv" || file == "episodes.csv" ||
         file == "map.json" || (file.rfind("trace", 0) == 0 && endsWith(file, ".csv"));
}

bool isArchivedCell(const std::string& cellDir) {
  std::error_code ec;
  return fs::is_regular_file(fs::path(cellDir) / kArchivedMarker, ec);
}

bool archiveFolder(const std::string& dir, const std::string& out, ArchiveStats& stats,
                   std::string& error) {
  stats = ArchiveStats{};
  CellIndex index;
  if (!loadCellIndex(dir, index, error)) return false;  // an experiment folder, or say why not
  std::error_code ec;
  if (fs::exists(out, ec) && fs::equivalent(dir, out, ec)) {
    error = "experiment archive: " + out + " is the folder being archived; name another";
    return false;
  }
  const fs::path target = fs::absolute(out).lexically_normal();
  const std::string pid = std::to_string(static_cast<long>(getpid()));
  const fs::path tmp = target.string() + ".tmp-" + pid;
  fs::remove_all(tmp, ec);
  fs::create_directories(tmp / "cells", ec);
  if (ec) {
    error = tmp.string() + ": cannot create (" + ec.message() + ")";
    return false;
  }
  auto bail = [&]() {
    std::error_code ignored;
    fs::remove_all(tmp, ignored);
    return false;
  };
  for (const char* f : {"experiment.json", "cells.json"})
    if (!copyFile(fs::path(dir) / f, tmp / f, stats, error)) return bail();
  std::vector<fs::path> cells;
  for (const auto& e : fs::directory_iterator(fs::path(dir) / "cells", ec))
    if (e.is_directory()) cells.push_back(e.path());
  if (ec) {
    error = (fs::path(dir) / "cells").string() + ": cannot list (" + ec.message() + ")";
    return bail();
  }
  std::sort(cells.begin(), cells.end());
  for (const fs::path& c : cells) {
    if (c.filename().string().find(".part-") != std::string::npos) {
      ++stats.skipped;
      continue;
    }
    if (!archiveCell(c, tmp / "cells" / c.filename(), stats, error)) return bail();
  }
  if (!engine::syncDirectory((tmp / "cells").string(), error)) return bail();
  // The new archive replaces the old one only once it is complete.
  const fs::path old = target.string() + ".old-" + pid;
  const bool replacing = fs::exists(target, ec);
  if (replacing && !engine::renameDurably(target.string(), old.string(), error)) return bail();
  if (!engine::renameDurably(tmp.string(), target.string(), error)) {
    std::string ignored;
    if (replacing) engine::renameDurably(old.string(), target.string(), ignored);
    return bail();
  }
  if (replacing) fs::remove_all(old, ec);
  return true;
}

}  // namespace lab::experiment
