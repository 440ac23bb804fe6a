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
  // Sources before the groups that read them (parseSpec rejected cycles).
  std::vector<const Group*> order;
  std::set<std::string> placed;
  while (order.size() < spec.groups.size()) {
    for (const Group& g : spec.groups)
      if (!placed.count(g.name) && (g.from.empty() || placed.count(g.from))) {
        order.push_back(&g);
        placed.insert(g.name);
      }
  }
  for (const Group* gp : order) {
    const Group& g = *gp;
    const size_t gi = static_cast<size_t>(gp - spec.groups.data());
    const std::string gpath = "groups[" + std::to_string(gi) + "]";
    GroupCells& out = byGroup[g.name];
    const GroupCells* src = g.from.empty() ? nullptr : &byGroup[g.from];
    const Group* srcGroup = nullptr;
    for (const Group& other : spec.groups)
      if (other.name == g.from) srcGroup = &other;
    // Conditions: the Cartesian product of the axes, the last axis varying fastest.
    std::vector<size_t> pick(g.axes.size(), 0);
    const int groupSeeds = g.seeds > 0 ? std::min(g.seeds, n) : n;
    for (bool more = true; more;) {
      for (int seed = 1; seed <= groupSeeds; ++seed) {
        Cell c;
        c.experiment = spec.name;
        c.group = g.name;
        c.seed = static_cast<uint64_t>(seed);
        c.kind = g.kind;
        c.reuse = g.reuse;
        c.policy = g.policy;
        c.cell = g.cell;
        c.headings = g.headings;
        Provenance where;
        TrainConfig& cfg = c.config;
        if (!apply(cfg, spec.set, spec.source, where, error) ||
            !apply(cfg, g.set, spec.source, where, error))
          return false;
        std::vector<std::string> levelNames;
        for (size_t a = 0; a < g.axes.size(); ++a) {
          const Level& l = g.axes[a].levels[pick[a]];
          c.levels.emplace_back(g.axes[a].name, l.name);
          levelNames.push_back(l.name);
          if (l.policy) c.policy = *l.policy;
          if (!apply(cfg, l.set, spec.source, where, error)) return false;
        }
        if (quick) {
          cfg.episodes = scaled(cfg.episodes, spec.quick.episodesScale);
          cfg.eval.every = scaled(cfg.eval.every, spec.quick.episodesScale);
          if (!apply(cfg, spec.quick.set, spec.source, where, error) ||
              !apply(cfg, g.quickSet, spec.source, where, error))
            return false;
          c.cell = g.quickCell.value_or(c.cell);
          c.headings = g.quickHeadings.value_or(c.headings);
        }
        cfg.seed = c.seed;
        const std::string condition = spec.source + ": " + gpath + " (" + conditionName(c) + ")";
        if (!resolveConfig(cfg, error)) {
          error = condition + ": " + error + " (repr from " + provenanceOf(where, "repr") +
                  ", method from " + provenanceOf(where, "method") + ")";
          return false;
        }
        // Workers read the configuration back from cells.json: settle it on its JSON form (angles
        // go through degrees) so the key hashes exactly what they run.
        for (int round = 0; round < 3; ++round) {
          const std::string text = configToJson(cfg);
          TrainConfig back;
          if (!configFromJson(text, condition, back, error) || !resolveConfig(back, error))
            return false;
          const bool settled = configToJson(back) == text;
          cfg = back;
          if (settled) break;
        }
        if (!mapsChecked.count(cfg.map)) {
          engine::Map m;
          std::string e;
          if (!loadConfigMap(cfg.map, m, e)) {
            error = spec.source + ": " + provenanceOf(where, "map") + ": " + e;
            return false;
          }
          mapsChecked[cfg.map] = true;
        }
        if (src) {
          // The source: same seed, the from selector's levels, and the same level on every
          // other axis of the source group.
          std::vector<std::string> srcLevels;
          for (const Axis& sa : srcGroup->axes) {
            auto fixed = g.fromLevels.find(sa.name);
            if (fixed != g.fromLevels.end()) {
              srcLevels.push_back(fixed->second);
              continue;
            }
            for (const auto& [axis, level] : c.levels)
              if (axis == sa.name) srcLevels.push_back(level);
          }
          auto found = src->index.find({srcLevels, c.seed});
          if (found == src->index.end()) {  // parseSpec's checks make this unreachable
            error = condition + ": no source cell in group " + g.from + " for seed " +
                    std::to_string(c.seed);
            return false;
          }
          const Cell& from = src->cells.at(found->second);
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
                      " goes on learning with the source's agent, but " + d +
                      " differs from group " + g.from + "'s (set it the same in both)";
              return false;
            }
          }
        }
        c.key = fnv1aHex(cellDefinitionJson(c));
        out.index[{levelNames, c.seed}] = out.cells.size();
        out.cells.push_back(std::move(c));
      }
      // Next condition.
      more = false;
      for (size_t a = g.axes.size(); a-- > 0;) {
        if (++pick[a] < g.axes[a].levels.size()) {
          more = true;
          break;
        }
        pick[a] = 0;
      }
    }
  }
  cells.clear();
  for (const Group& g : spec.groups)
    for (Cell& c : byGroup[g.name].cells) cells.push_back(std::move(c));
  return true;
}

}  // namespace lab::experiment
