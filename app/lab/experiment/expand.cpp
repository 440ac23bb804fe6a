// Cells of an experiment (docs/experiments.md, Vocabulary): every group × condition × seed with
// its configuration resolved in the documented precedence, and its key.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "app/lab/experiment/spec.h"
#include "app/lab/training.h"

namespace lab::experiment {
namespace {

// Which assignment last set each field, for messages about the resolved configuration.
using Provenance = std::map<std::string, std::string>;

bool apply(TrainConfig& c, const std::vector<Assignment>& set, const std::string& source,
           Provenance& where, std::string& error) {
  for (const Assignment& a : set) {
    std::string e;
    if (!setConfigField(c, a.path + "=" + a.value, e)) {
      error = source + ": " + a.where + ": " + e;
      return false;
    }
    where[a.path] = a.where;
  }
  return true;
}

// Scales an episode budget: rounded, at least 1 (0 stays 0: "none" / "only at the end").
int scaled(int episodes, double scale) {
  if (episodes <= 0) return episodes;
  return std::max(1, static_cast<int>(std::lround(episodes * scale)));
}

std::string provenanceOf(const Provenance& where, const std::string& path) {
  auto it = where.find(path);
  return it == where.end() ? "the default" : it->second;
}

// The first top-level or nested key where two JSON objects differ ("" if none).
std::string firstDifference(const nlohmann::json& a, const nlohmann::json& b,
                            const std::string& path) {
  if (a.is_object() && b.is_object()) {
    for (auto it = a.begin(); it != a.end(); ++it) {
      const std::string p = path.empty() ? it.key() : path + "." + it.key();
      if (!b.contains(it.key())) return p;
      std::string d = firstDifference(it.value(), b.at(it.key()), p);
      if (!d.empty()) return d;
    }
    return {};
  }
  return a == b ? std::string() : path;
}

struct GroupCells {
  std::vector<Cell> cells;
  // levels (axis order) + seed -> index, for the cells that read from this group.
  std::map<std::pair<std::vector<std::string>, uint64_t>, size_t> index;
};

// The groups with every source before the groups that read it: sweeps in file order, each
// placing the groups whose source is placed (parseSpec rejected cycles).
std::vector<const Group*> sourcesFirst(const Spec& spec) {
  std::vector<const Group*> order;
  std::set<std::string> placed;
  while (order.size() < spec.groups.size()) {
    for (const Group& g : spec.groups)
      if (!placed.count(g.name) && (g.from.empty() || placed.count(g.from))) {
        order.push_back(&g);
        placed.insert(g.name);
      }
  }
  return order;
}

// What the cells of one group are made from, besides their condition and seed.
struct GroupContext {
  const Spec& spec;
  const Group& group;
  std::string path;                         // "groups[i]", for messages
  bool quick = false;                       // the quick blocks apply
  const Group* source = nullptr;            // the group it reads from, if any
  const GroupCells* sourceCells = nullptr;  // that group's cells
};

// The cell of the condition `pick` (a level per axis) and `seed`: kind and parameters, and the
// configuration in the documented precedence (the experiment's set, the group's, each level's;
// in quick mode the scaled budgets, then the quick blocks). `where` records who set each field.
bool configureCell(const GroupContext& x, const std::vector<size_t>& pick, int seed, Cell& c,
                   std::vector<std::string>& levelNames, Provenance& where, std::string& error) {
  const Spec& spec = x.spec;
  const Group& g = x.group;
  c.experiment = spec.name;
  c.group = g.name;
  c.seed = static_cast<uint64_t>(seed);
  c.kind = g.kind;
  c.reuse = g.reuse;
  c.policy = g.policy;
  c.cell = g.cell;
  c.headings = g.headings;
  TrainConfig& cfg = c.config;
  if (!apply(cfg, spec.set, spec.source, where, error) ||
      !apply(cfg, g.set, spec.source, where, error))
    return false;
  for (size_t a = 0; a < g.axes.size(); ++a) {
    const Level& l = g.axes[a].levels[pick[a]];
    c.levels.emplace_back(g.axes[a].name, l.name);
    levelNames.push_back(l.name);
    if (l.policy) c.policy = *l.policy;
    if (!apply(cfg, l.set, spec.source, where, error)) return false;
  }
  if (x.quick) {
    cfg.episodes = scaled(cfg.episodes, spec.quick.episodesScale);
    cfg.eval.every = scaled(cfg.eval.every, spec.quick.episodesScale);
    if (!apply(cfg, spec.quick.set, spec.source, where, error) ||
        !apply(cfg, g.quickSet, spec.source, where, error))
      return false;
    c.cell = g.quickCell.value_or(c.cell);
    c.headings = g.quickHeadings.value_or(c.headings);
  }
  cfg.seed = c.seed;
  return true;
}

// Workers read the configuration back from cells.json: settle it on its JSON form (angles go
// through degrees) so the key hashes exactly what they run.
bool settleConfig(TrainConfig& cfg, const std::string& condition, std::string& error) {
  for (int round = 0; round < 3; ++round) {
    const std::string text = configToJson(cfg);
    TrainConfig back;
    if (!configFromJson(text, condition, back, error) || !resolveConfig(back, error)) return false;
    const bool settled = configToJson(back) == text;
    cfg = back;
    if (settled) break;
  }
  return true;
}

// The map loads (each map once per expansion); else the error names who set it.
bool checkMapOnce(const std::string& source, const std::string& map, const Provenance& where,
                  std::map<std::string, bool>& mapsChecked, std::string& error) {
  if (mapsChecked.count(map)) return true;
  engine::Map m;
  std::string e;
  if (!loadConfigMap(map, m, e)) {
    error = source + ": " + provenanceOf(where, "map") + ": " + e;
    return false;
  }
  mapsChecked[map] = true;
  return true;
}

// The levels of the source cell, in the source group's axis order: the from selector's levels,
// and the same level on every other axis of the source group.
std::vector<std::string> sourceLevels(const Group& g, const Group& srcGroup, const Cell& c) {
  std::vector<std::string> srcLevels;
  for (const Axis& sa : srcGroup.axes) {
    auto fixed = g.fromLevels.find(sa.name);
    if (fixed != g.fromLevels.end()) {
      srcLevels.push_back(fixed->second);
      continue;
    }
    for (const auto& [axis, level] : c.levels)
      if (axis == sa.name) srcLevels.push_back(level);
  }
  return srcLevels;
}

// The cell's source (same seed, sourceLevels) as its fromKey and stage; false if the source
// observes with another repr, or if TSTC or table reuse would record other agent parameters.
bool linkSource(const GroupContext& x, const std::string& condition, const Provenance& where,
                Cell& c, std::string& error) {
  const Group& g = x.group;
  const TrainConfig& cfg = c.config;
  auto found = x.sourceCells->index.find({sourceLevels(g, *x.source, c), c.seed});
  if (found == x.sourceCells->index.end()) {  // parseSpec's checks make this unreachable
    error =
        condition + ": no source cell in group " + g.from + " for seed " + std::to_string(c.seed);
    return false;
  }
  const Cell& from = x.sourceCells->cells.at(found->second);
  c.fromKey = from.key;
  c.stage = from.stage + 1;
  if (from.config.repr != cfg.repr) {
    const std::string repr = rl::observerName(cfg.repr);
    const std::string source = rl::observerName(from.config.repr);
    error = condition + ": repr " + repr + " (from " + provenanceOf(where, "repr") +
            ") differs from the source's repr " + source + " (group " + g.from +
            "); the agent it reads observes with " + source;
    return false;
  }
  // TSTC transfer and table reuse go on with the source's agent, learning parameters
  // included: the configuration must say so rather than record others.
  if (c.kind == CellKind::kTrain && (c.reuse == Reuse::kTstc || c.reuse == Reuse::kTable)) {
    auto mine = nlohmann::json::parse(configToJson(cfg))["agent"];
    auto theirs = nlohmann::json::parse(configToJson(from.config))["agent"];
    std::string d = firstDifference(mine, theirs, "agent");
    if (!d.empty()) {
      error = condition + ": reuse " + reuseName(c.reuse) +
              " goes on learning with the source's agent, but " + d + " differs from group " +
              g.from + "'s (set it the same in both)";
      return false;
    }
  }
  return true;
}

// One cell, configured, resolved, settled, its map checked, linked to its source, with its key.
bool makeCell(const GroupContext& x, const std::vector<size_t>& pick, int seed,
              std::map<std::string, bool>& mapsChecked, Cell& c,
              std::vector<std::string>& levelNames, std::string& error) {
  Provenance where;
  if (!configureCell(x, pick, seed, c, levelNames, where, error)) return false;
  const std::string condition = x.spec.source + ": " + x.path + " (" + conditionName(c) + ")";
  if (!resolveConfig(c.config, error)) {
    error = condition + ": " + error + " (repr from " + provenanceOf(where, "repr") +
            ", method from " + provenanceOf(where, "method") + ")";
    return false;
  }
  if (!settleConfig(c.config, condition, error)) return false;
  if (!checkMapOnce(x.spec.source, c.config.map, where, mapsChecked, error)) return false;
  if (x.sourceCells && !linkSource(x, condition, where, c, error)) return false;
  c.key = fnv1aHex(cellDefinitionJson(c));
  return true;
}

// The next condition (a level per axis), the last axis varying fastest; false after the last.
bool nextCondition(const Group& g, std::vector<size_t>& pick) {
  for (size_t a = g.axes.size(); a-- > 0;) {
    if (++pick[a] < g.axes[a].levels.size()) return true;
    pick[a] = 0;
  }
  return false;
}

// The cells of group `g`: every condition (the Cartesian product of the axes) times its seeds
// (the group's `seeds` if fewer than `seeds`).
bool expandGroup(const Spec& spec, const Group& g, int seeds, bool quick,
                 std::map<std::string, GroupCells>& byGroup,
                 std::map<std::string, bool>& mapsChecked, std::string& error) {
  const size_t gi = static_cast<size_t>(&g - spec.groups.data());
  const Group* source = nullptr;
  for (const Group& other : spec.groups)
    if (other.name == g.from) source = &other;
  GroupCells& out = byGroup[g.name];
  const GroupCells* sourceCells = g.from.empty() ? nullptr : &byGroup[g.from];
  const GroupContext x{spec, g, "groups[" + std::to_string(gi) + "]", quick, source, sourceCells};
  std::vector<size_t> pick(g.axes.size(), 0);
  const int groupSeeds = g.seeds > 0 ? std::min(g.seeds, seeds) : seeds;
  do {
    for (int seed = 1; seed <= groupSeeds; ++seed) {
      Cell c;
      std::vector<std::string> levelNames;
      if (!makeCell(x, pick, seed, mapsChecked, c, levelNames, error)) return false;
      out.index[{levelNames, c.seed}] = out.cells.size();
      out.cells.push_back(std::move(c));
    }
  } while (nextCondition(g, pick));
  return true;
}

}  // namespace

std::string fnv1aHex(const std::string& bytes) {
  uint64_t h = 14695981039346656037ull;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

std::string cellDefinitionJson(const Cell& c) {
  nlohmann::json j;  // sorted keys: a canonical text
  j["kind"] = kindName(c.kind);
  if (c.kind == CellKind::kTrain) j["reuse"] = reuseName(c.reuse);
  if (c.kind == CellKind::kEval) j["policy"] = policyName(c.policy);
  if (c.kind == CellKind::kAgreement || c.kind == CellKind::kCensus)
    j["params"] = {{"cell", c.cell}, {"headings", c.headings}};
  j["config"] = nlohmann::json::parse(configToJson(c.config));
  j["from"] = c.fromKey;
  return j.dump();
}

std::string conditionName(const Cell& c) {
  std::string s = c.group;
  for (const auto& [axis, level] : c.levels) s += "/" + level;
  return s;
}

bool expandCells(const Spec& spec, int seeds, bool quick, std::vector<Cell>& cells,
                 std::string& error) {
  const int n = seeds > 0 ? seeds : (quick ? spec.quick.seeds : spec.seeds);
  std::map<std::string, GroupCells> byGroup;
  std::map<std::string, bool> mapsChecked;
  for (const Group* g : sourcesFirst(spec))
    if (!expandGroup(spec, *g, n, quick, byGroup, mapsChecked, error)) return false;
  cells.clear();
  for (const Group& g : spec.groups)
    for (Cell& c : byGroup[g.name].cells) cells.push_back(std::move(c));
  return true;
}

}  // namespace lab::experiment
