#include "app/lab/experiment/cell_index.h"

#include <filesystem>
#include <nlohmann/json.hpp>

#include "engine/io/atomic_file.h"

namespace fs = std::filesystem;

namespace lab::experiment {
namespace {

using nlohmann::ordered_json;

constexpr const char* kFormat = "rlpr-experiment-cells";

template <class E>
bool enumFromName(const std::string& name, E& out, const std::vector<E>& all,
                  const char* (*nameOf)(E)) {
  for (E e : all)
    if (name == nameOf(e)) {
      out = e;
      return true;
    }
  return false;
}

// The condition levels, seed, stage and grid parameters of a cells.json entry; `fail(key,
// what)` reports the first that is wrong.
template <typename Fail>
bool readCellCondition(const ordered_json& j, Cell& c, const Fail& fail) {
  auto levels = j.find("levels");
  if (levels == j.end() || !levels->is_object()) return fail("levels", "expected an object");
  for (auto it = levels->begin(); it != levels->end(); ++it) {
    if (!it.value().is_string()) return fail("levels." + it.key(), "expected a string");
    c.levels.emplace_back(it.key(), it.value().get<std::string>());
  }
  auto seed = j.find("seed");
  if (seed == j.end() || !seed->is_number_unsigned()) return fail("seed", "expected a seed");
  c.seed = seed->get<uint64_t>();
  auto stage = j.find("stage");
  if (stage == j.end() || !stage->is_number_integer()) return fail("stage", "expected an integer");
  c.stage = stage->get<int>();
  auto params = j.find("params");
  if (params == j.end() || !params->is_object() || !params->contains("cell") ||
      !params->contains("headings") || !(*params)["cell"].is_number() ||
      !(*params)["headings"].is_number_integer())
    return fail("params", "expected {\"cell\": number, \"headings\": integer}");
  c.cell = (*params)["cell"].get<double>();
  c.headings = (*params)["headings"].get<int>();
  return true;
}

// Reads one cell entry; `path` is its JSON path for messages.
bool readCell(const ordered_json& j, const std::string& source, const std::string& path, Cell& c,
              std::string& error) {
  auto fail = [&](const std::string& key, const std::string& what) {
    error = source + ": " + path + "." + key + ": " + what;
    return false;
  };
  auto str = [&](const char* key, std::string& out) {
    auto it = j.find(key);
    if (it == j.end() || !it->is_string()) return fail(key, "expected a string");
    out = it->get<std::string>();
    return true;
  };
  if (!j.is_object()) {
    error = source + ": " + path + ": expected an object";
    return false;
  }
  std::string kind, reuse, policy;
  if (!str("key", c.key) || !str("experiment", c.experiment) || !str("group", c.group) ||
      !str("kind", kind) || !str("reuse", reuse) || !str("policy", policy) ||
      !str("from", c.fromKey))
    return false;
  if (!enumFromName(kind, c.kind,
                    {CellKind::kTrain, CellKind::kEval, CellKind::kAgreement, CellKind::kCensus},
                    kindName))
    return fail("kind", "'" + kind + "' is not a cell kind");
  if (!enumFromName(reuse, c.reuse,
                    {Reuse::kNone, Reuse::kSitsa, Reuse::kTstc, Reuse::kApsst, Reuse::kTable},
                    reuseName))
    return fail("reuse", "'" + reuse + "' is not a reuse");
  if (!enumFromName(policy, c.policy,
                    {EvalPolicy::kGreedy, EvalPolicy::kStructureApsst, EvalPolicy::kStructureTstc,
                     EvalPolicy::kUntrained},
                    policyName))
    return fail("policy", "'" + policy + "' is not a policy");
  if (!readCellCondition(j, c, fail)) return false;
  auto config = j.find("config");
  if (config == j.end() || !config->is_object()) return fail("config", "expected an object");
  if (!configFromJson(config->dump(), source + ": " + path + ".config", c.config, error) ||
      !resolveConfig(c.config, error))
    return false;
  // The key is the hash of the definition: an edited entry would name another cell's folder.
  if (fnv1aHex(cellDefinitionJson(c)) != c.key)
    return fail("key", c.key + " is not the hash of the cell's definition (the file was edited)");
  return true;
}

}  // namespace

std::string cellIndexJson(const CellIndex& index) {
  ordered_json j;
  j["format"] = kFormat;
  j["version"] = 1;
  j["program_version"] = index.programVersion;
  j["experiments"] = ordered_json::array();
  for (const ExperimentFile& f : index.experiments)
    j["experiments"].push_back({{"name", f.name}, {"file", f.file}, {"hash", f.hash}});
  j["seeds"] = index.seeds;
  j["quick"] = index.quick;
  j["cells"] = ordered_json::array();
  for (const Cell& c : index.cells) {
    ordered_json e;
    e["key"] = c.key;
    e["experiment"] = c.experiment;
    e["group"] = c.group;
    e["levels"] = ordered_json::object();
    for (const auto& [axis, level] : c.levels) e["levels"][axis] = level;
    e["seed"] = c.seed;
    e["kind"] = kindName(c.kind);
    e["reuse"] = reuseName(c.reuse);
    e["policy"] = policyName(c.policy);
    e["from"] = c.fromKey;
    e["stage"] = c.stage;
    e["params"] = {{"cell", c.cell}, {"headings", c.headings}};
    e["config"] = ordered_json::parse(configToJson(c.config));
    j["cells"].push_back(std::move(e));
  }
  return j.dump(2) + "\n";
}

bool writeCellIndex(const std::string& dir, const CellIndex& index, std::string& error) {
  return engine::writeFileAtomic((fs::path(dir) / "cells.json").string(), cellIndexJson(index),
                                 error);
}

bool loadCellIndex(const std::string& dir, CellIndex& index, std::string& error) {
  const std::string source = (fs::path(dir) / "cells.json").string();
  auto text = engine::readFile(source, error);
  if (!text) return false;
  ordered_json j = ordered_json::parse(*text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) {
    error = source + ": not valid JSON";
    return false;
  }
  if (j.value("format", "") != kFormat || j.value("version", 0) != 1) {
    error = source + ": format: not an rlpr-lab cell index (format " + kFormat + ", version 1)";
    return false;
  }
  CellIndex out;
  if (!j.contains("program_version") || !j["program_version"].is_string()) {
    error = source + ": program_version: expected a string";
    return false;
  }
  out.programVersion = j["program_version"].get<std::string>();
  if (!j.contains("experiments") || !j["experiments"].is_array()) {
    error = source + ": experiments: expected an array";
    return false;
  }
  for (size_t i = 0; i < j["experiments"].size(); ++i) {
    const ordered_json& e = j["experiments"][i];
    const std::string path = source + ": experiments[" + std::to_string(i) + "]";
    if (!e.is_object() || !e.contains("name") || !e.contains("file") || !e.contains("hash") ||
        !e["name"].is_string() || !e["file"].is_string() || !e["hash"].is_string()) {
      error = path + ": expected {\"name\", \"file\", \"hash\"} strings";
      return false;
    }
    out.experiments.push_back(
        {e["name"].get<std::string>(), e["file"].get<std::string>(), e["hash"].get<std::string>()});
  }
  if (!j.contains("seeds") || !j["seeds"].is_number_integer() || !j.contains("quick") ||
      !j["quick"].is_boolean()) {
    error = source + ": seeds, quick: expected an integer and a boolean";
    return false;
  }
  out.seeds = j["seeds"].get<int>();
  out.quick = j["quick"].get<bool>();
  if (!j.contains("cells") || !j["cells"].is_array()) {
    error = source + ": cells: expected an array";
    return false;
  }
  for (size_t i = 0; i < j["cells"].size(); ++i) {
    Cell c;
    if (!readCell(j["cells"][i], source, "cells[" + std::to_string(i) + "]", c, error))
      return false;
    out.cells.push_back(std::move(c));
  }
  index = std::move(out);
  return true;
}

const Cell* findCell(const CellIndex& index, const std::string& key) {
  for (const Cell& c : index.cells)
    if (c.key == key) return &c;
  return nullptr;
}

std::string cellDir(const std::string& dir, const std::string& key) {
  return (fs::path(dir) / "cells" / key).string();
}

}  // namespace lab::experiment
