#include "app/lab/experiment/results.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>

#include "engine/io/atomic_file.h"

namespace fs = std::filesystem;

namespace lab::experiment {
namespace {

// Seconds since the epoch of a file's modification time, 0 if it cannot be read.
double modifiedAt(const fs::path& p) {
  std::error_code ec;
  auto t = fs::last_write_time(p, ec);
  if (ec) return 0.0;
  auto sys = std::chrono::file_clock::to_sys(t);
  return std::chrono::duration<double>(sys.time_since_epoch()).count();
}

// A number field of a small JSON file, 0 if the file or field is absent or unreadable: the run
// time only refines the wall time, which falls back to cpu_seconds.
double jsonNumber(const fs::path& p, const char* field) {
  std::string ignored;
  auto text = engine::readFile(p.string(), ignored);
  if (!text) return 0.0;
  auto j = nlohmann::json::parse(*text, nullptr, false);
  if (j.is_discarded() || !j.is_object() || !j.contains(field) || !j[field].is_number()) return 0.0;
  return j[field].get<double>();
}

// The cell's own run time: timing.json's cell_seconds, else progress.json's seconds.
double cellSeconds(const fs::path& cellDir) {
  double t = jsonNumber(cellDir / "timing.json", "cell_seconds");
  return t > 0.0 ? t : jsonNumber(cellDir / "progress.json", "seconds");
}

// Appends every condition of `g` (the Cartesian product of its axes, the last fastest).
void addConditions(const Group& g, std::vector<Condition>& out) {
  Condition c;
  c.group = g.name;
  c.kind = g.kind;
  for (const Axis& a : g.axes) c.axes.push_back(a.name);
  std::vector<size_t> at(g.axes.size(), 0);
  for (;;) {
    c.levels.clear();
    for (size_t i = 0; i < g.axes.size(); ++i) c.levels.push_back(g.axes[i].levels[at[i]].name);
    out.push_back(c);
    size_t i = g.axes.size();
    while (i > 0 && ++at[i - 1] == g.axes[i - 1].levels.size()) at[--i] = 0;
    if (i == 0) return;
  }
}

}  // namespace

int Condition::missing() const {
  int n = 0;
  for (const SeedResult& s : seeds) n += s.done ? 0 : 1;
  return n;
}

std::string Condition::name() const {
  std::string s = group;
  for (const std::string& l : levels) s += "/" + l;
  return s;
}

const std::string* Condition::level(const std::string& axis) const {
  for (size_t i = 0; i < axes.size(); ++i)
    if (axes[i] == axis) return &levels[i];
  return nullptr;
}

bool parseMeasures(const std::string& text, const std::string& source,
                   std::map<std::string, stats::Value>& out, std::string& error) {
  out.clear();
  auto j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) {
    error = source + ": not a JSON object";
    return false;
  }
  for (const auto& [name, v] : j.items()) {
    if (v.is_number()) {
      out[name] = stats::Value::number(v.get<double>());
    } else if (v.is_null()) {
      out[name] = stats::Value::missing();
    } else if (v.is_object() && v.size() == 1 && v.contains("censored_above") &&
               v["censored_above"].is_number()) {
      out[name] = stats::Value::censored(v["censored_above"].get<double>());
    } else {
      error = source + ": " + name + ": expected a number, null or {\"censored_above\": B}, got " +
              v.dump();
      return false;
    }
  }
  return true;
}

namespace {

// The cell's condition: same group, same level on every axis (the last such), or nullptr.
Condition* conditionOf(std::vector<Condition>& conditions, const Cell& cell) {
  Condition* cond = nullptr;
  for (Condition& c : conditions) {
    if (c.group != cell.group || c.levels.size() != cell.levels.size()) continue;
    bool same = true;
    for (size_t i = 0; i < c.levels.size() && same; ++i)
      same = cell.levels[i].first == c.axes[i] && cell.levels[i].second == c.levels[i];
    if (same) cond = &c;
  }
  return cond;
}

}  // namespace

double cellFinishedAt(const std::string& cellDir) {
  const fs::path d(cellDir);
  const double t = jsonNumber(d / "timing.json", "finished_at");
  return t > 0.0 ? t : modifiedAt(d / "measures.json");
}

bool loadResults(const Spec& spec, const std::vector<Cell>& cells, const std::string& dir,
                 ExperimentResults& out, std::string& error) {
  out = ExperimentResults{};
  out.spec = spec;
  out.dir = dir;
  for (const Group& g : spec.groups) addConditions(g, out.conditions);
  CellTimes times;
  for (const Cell& cell : cells) {
    if (cell.experiment != spec.name) continue;
    Condition* cond = conditionOf(out.conditions, cell);
    if (!cond) {
      error = dir + "/cells.json: cell " + cell.key + " names no condition of " + spec.source;
      return false;
    }
    SeedResult s;
    s.seed = cell.seed;
    s.key = cell.key;
    fs::path cellDir = fs::path(dir) / "cells" / cell.key;
    fs::path file = cellDir / "measures.json";
    std::error_code ec;
    s.done = fs::exists(file, ec);
    if (s.done) {
      auto text = engine::readFile(file.string(), error);
      if (!text || !parseMeasures(*text, file.string(), s.measures, error)) return false;
      s.finishedAt = cellFinishedAt(cellDir.string());
      s.seconds = cellSeconds(cellDir);
    }
    times.add(s);  // a cell two conditions share is counted once
    cond->seeds.push_back(std::move(s));
  }
  for (Condition& c : out.conditions)
    std::sort(c.seeds.begin(), c.seeds.end(),
              [](const SeedResult& a, const SeedResult& b) { return a.seed < b.seed; });
  const FolderTime t = times.total();
  out.cellsTotal = t.cellsTotal;
  out.cellsDone = t.cellsDone;
  out.cpuSeconds = t.cpuSeconds;
  out.wallSeconds = t.wallSeconds;
  return true;
}

void CellTimes::add(const SeedResult& s) {
  all_.insert(s.key);
  if (!s.done || !done_.insert(s.key).second) return;
  auto cpu = s.measures.find("cpu_seconds");
  const double cpuSeconds =
      cpu != s.measures.end() && cpu->second.kind == stats::Value::Kind::kNumber ? cpu->second.x
                                                                                 : 0.0;
  cpuSeconds_ += cpuSeconds;
  if (s.finishedAt > 0.0) {
    first_ = std::min(first_, s.finishedAt - (s.seconds > 0.0 ? s.seconds : cpuSeconds));
    last_ = std::max(last_, s.finishedAt);
  }
}

FolderTime CellTimes::total() const {
  FolderTime t;
  t.cellsTotal = static_cast<int>(all_.size());
  t.cellsDone = static_cast<int>(done_.size());
  t.cpuSeconds = cpuSeconds_;
  if (last_ > 0.0) t.wallSeconds = last_ - first_;
  return t;
}

bool selectConditions(const ExperimentResults& results, const Selector& selector,
                      std::vector<const Condition*>& out, std::string& error) {
  out.clear();
  const Group* group = findGroup(results.spec, selector.group);
  if (!group) {
    error = "no group \"" + selector.group + "\"";
    return false;
  }
  for (const auto& [axis, level] : selector.levels) {
    const Axis* a = findAxis(*group, axis);
    if (!a) {
      error = "group " + group->name + " has no axis \"" + axis + "\"";
      return false;
    }
    bool known = std::any_of(a->levels.begin(), a->levels.end(),
                             [&](const Level& l) { return l.name == level; });
    if (!known) {
      error = "no level \"" + level + "\" on axis " + axis + " of group " + group->name;
      return false;
    }
  }
  for (const Condition& c : results.conditions) {
    if (c.group != selector.group) continue;
    bool match = true;
    for (const auto& [axis, level] : selector.levels) match = match && *c.level(axis) == level;
    if (match) out.push_back(&c);
  }
  return true;
}

bool sampleOf(const ExperimentResults& results, const std::vector<const Condition*>& conditions,
              const std::string& measure, stats::Sample& out, std::string& error) {
  out.clear();
  for (const Condition* c : conditions) {
    stats::Stratum st;
    for (const SeedResult& s : c->seeds) {
      if (!s.done) continue;
      auto it = s.measures.find(measure);
      if (it == s.measures.end()) {
        error = (fs::path(results.dir) / "cells" / s.key / "measures.json").string() +
                ": no measure \"" + measure + "\" (" + c->name() + ", seed " +
                std::to_string(s.seed) + ")";
        return false;
      }
      st.push_back(it->second);
    }
    out.push_back(std::move(st));
  }
  return true;
}

const Group* findGroup(const Spec& spec, const std::string& name) {
  for (const Group& g : spec.groups)
    if (g.name == name) return &g;
  return nullptr;
}

const Axis* findAxis(const Group& group, const std::string& axis) {
  for (const Axis& a : group.axes)
    if (a.name == axis) return &a;
  return nullptr;
}

std::string levelLabel(const Axis& axis, const std::string& level) {
  for (const Level& l : axis.levels)
    if (l.name == level && !l.label.empty()) return l.label;
  return level;
}

int missingCells(const std::vector<const Condition*>& conditions) {
  int n = 0;
  for (const Condition* c : conditions) n += c->missing();
  return n;
}

}  // namespace lab::experiment
