// The experiment file reader (docs/experiments.md, "The file"): strict, every error names the
// file and the JSON path, in the style of lab::configFromJson.
#include "app/lab/experiment/spec.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>

namespace lab::experiment {
namespace {

using nlohmann::ordered_json;

std::string join(const std::vector<std::string>& items) {
  std::string s;
  for (size_t i = 0; i < items.size(); ++i) s += (i ? ", " : "") + items[i];
  return s;
}

std::string indexPath(const std::string& path, size_t i) {
  return path + "[" + std::to_string(i) + "]";
}

std::string keyPath(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

// Collects the first error; every check returns false once one is set.
class Errors {
 public:
  explicit Errors(std::string source) : source_(std::move(source)) {}
  bool fail(const std::string& path, const std::string& what) {
    if (error_.empty()) error_ = source_ + ": " + (path.empty() ? "" : path + ": ") + what;
    return false;
  }
  bool ok() const { return error_.empty(); }
  const std::string& error() const { return error_; }

 private:
  std::string source_;
  std::string error_;
};

// One JSON object with its path: typed getters, and at the end a check for keys nobody read.
class Object {
 public:
  Object(const ordered_json& j, std::string path, Errors& e)
      : j_(j), path_(std::move(path)), e_(e) {}

  bool isObject() {
    if (j_.is_object()) return true;
    return e_.fail(path_, "expected an object");
  }
  const std::string& path() const { return path_; }
  std::string at(const std::string& key) const { return keyPath(path_, key); }
  bool has(const std::string& key) const { return j_.is_object() && j_.contains(key); }
  const ordered_json* get(const std::string& key) {
    known_.push_back(key);
    if (!j_.is_object()) return nullptr;
    auto it = j_.find(key);
    return it == j_.end() ? nullptr : &*it;
  }
  bool missing(const std::string& key) { return e_.fail(at(key), "missing (required)"); }

  bool string(const std::string& key, std::string& out, bool required) {
    const ordered_json* v = get(key);
    if (!v) return !required || missing(key);
    if (!v->is_string()) return e_.fail(at(key), "expected a string");
    out = v->get<std::string>();
    return true;
  }
  bool number(const std::string& key, double& out, bool required) {
    const ordered_json* v = get(key);
    if (!v) return !required || missing(key);
    if (!v->is_number() || !std::isfinite(v->get<double>()))
      return e_.fail(at(key), "expected a number");
    out = v->get<double>();
    return true;
  }
  bool integer(const std::string& key, int& out, int lo, int hi, bool required) {
    const ordered_json* v = get(key);
    if (!v) return !required || missing(key);
    if (!v->is_number_integer()) return e_.fail(at(key), "expected an integer");
    long long x = v->get<long long>();
    if (x < lo || x > hi)
      return e_.fail(at(key), std::to_string(x) + " is outside [" + std::to_string(lo) + ", " +
                                  std::to_string(hi) + "]");
    out = static_cast<int>(x);
    return true;
  }
  bool choice(const std::string& key, std::string& out, const std::vector<std::string>& allowed,
              bool required) {
    if (!string(key, out, required)) return false;
    if (!has(key)) return true;
    if (std::find(allowed.begin(), allowed.end(), out) != allowed.end()) return true;
    return e_.fail(at(key), "'" + out + "' is not one of " + join(allowed));
  }
  const ordered_json* array(const std::string& key, bool required) {
    const ordered_json* v = get(key);
    if (!v) {
      if (required) missing(key);
      return nullptr;
    }
    if (!v->is_array()) {
      e_.fail(at(key), "expected an array");
      return nullptr;
    }
    return v;
  }
  // Unknown keys are errors that list the allowed ones.
  bool done() {
    if (!j_.is_object()) return false;
    for (auto it = j_.begin(); it != j_.end(); ++it)
      if (std::find(known_.begin(), known_.end(), it.key()) == known_.end())
        return e_.fail(at(it.key()), "unknown key (allowed: " + join(known_) + ")");
    return e_.ok();
  }

 private:
  const ordered_json& j_;
  std::string path_;
  Errors& e_;
  std::vector<std::string> known_;
};

const std::regex kNamePattern("[a-z0-9][a-z0-9_-]*");
// Level names may hold a decimal point too ("0.05": a noise level named by its value).
const std::regex kLevelPattern("[a-z0-9][a-z0-9_.-]*");

// "a train", "an eval": the kind with its article, for messages.
std::string aKind(const std::string& kind) {
  return (kind == "eval" || kind == "agreement" ? "an " : "a ") + kind;
}

bool checkName(const std::string& name, const std::string& path, Errors& e) {
  if (std::regex_match(name, kNamePattern)) return true;
  return e.fail(path, "'" + name + "' is not a name (lower-case letters, digits, - and _)");
}

bool checkLevelName(const std::string& name, const std::string& path, Errors& e) {
  if (std::regex_match(name, kLevelPattern)) return true;
  return e.fail(path,
                "'" + name + "' is not a level name (lower-case letters, digits, ., - and _)");
}

// "set": {"path": value, ...}; each assignment is tried on a default configuration so a wrong
// path or value is reported where it is written.
bool readAssignments(Object& parent, const std::string& key, std::vector<Assignment>& out,
                     Errors& e) {
  const ordered_json* v = parent.get(key);
  if (!v) return true;
  const std::string path = parent.at(key);
  if (!v->is_object()) return e.fail(path, "expected an object of \"path\": value assignments");
  for (auto it = v->begin(); it != v->end(); ++it) {
    const std::string where = keyPath(path, it.key());
    const ordered_json& value = it.value();
    if (value.is_object() || value.is_array() || value.is_null())
      return e.fail(where,
                    "expected a number, string or boolean (assignments are \"path\": value)");
    if (it.key() == "seed")
      return e.fail(where, "the seed is set per cell (seeds 1 ... N), not by an assignment");
    Assignment a{it.key(), value.dump(), where};
    TrainConfig probe;
    std::string error;
    if (!setConfigField(probe, a.path + "=" + a.value, error)) {
      const std::string prefix = "--set: ";
      if (error.rfind(prefix, 0) == 0) error = error.substr(prefix.size());
      // The checker names the field path; the JSON path says it already.
      const std::string fieldPrefix = a.path + ": ";
      if (error.rfind(fieldPrefix, 0) == 0) error = error.substr(fieldPrefix.size());
      return e.fail(where, error);
    }
    out.push_back(std::move(a));
  }
  return true;
}

const std::vector<std::string> kKinds = {"train", "eval", "agreement", "census"};
const std::vector<std::string> kReuses = {"sitsa", "tstc", "apsst", "table"};
const std::vector<std::string> kPolicies = {"greedy", "structure-apsst", "structure-tstc",
                                            "untrained"};

EvalPolicy policyOf(const std::string& name) {
  return name == "structure-apsst"  ? EvalPolicy::kStructureApsst
         : name == "structure-tstc" ? EvalPolicy::kStructureTstc
         : name == "untrained"      ? EvalPolicy::kUntrained
                                    : EvalPolicy::kGreedy;
}

bool readLevel(const ordered_json& j, const std::string& path, Level& level, Errors& e) {
  Object o(j, path, e);
  if (!o.isObject()) return false;
  if (!o.string("name", level.name, true) || !checkLevelName(level.name, o.at("name"), e))
    return false;
  if (!o.string("label", level.label, false)) return false;
  if (level.label.empty()) level.label = level.name;
  double value = 0.0;
  if (o.has("value")) {
    if (!o.number("value", value, true)) return false;
    level.value = value;
  } else {
    o.get("value");
  }
  std::string policy;
  if (!o.choice("policy", policy, kPolicies, false)) return false;
  if (!policy.empty()) level.policy = policyOf(policy);
  return readAssignments(o, "set", level.set, e) && o.done();
}

bool readAxis(const ordered_json& j, const std::string& path, Axis& axis, Errors& e) {
  Object o(j, path, e);
  if (!o.isObject()) return false;
  if (!o.string("name", axis.name, true) || !checkName(axis.name, o.at("name"), e)) return false;
  if (axis.name == "group")
    return e.fail(o.at("name"), "'group' is reserved (selectors use it for the group)");
  const ordered_json* levels = o.array("levels", true);
  if (!levels) return false;
  if (levels->empty()) return e.fail(o.at("levels"), "an axis needs at least one level");
  for (size_t i = 0; i < levels->size(); ++i) {
    Level l;
    if (!readLevel((*levels)[i], indexPath(o.at("levels"), i), l, e)) return false;
    for (const Level& other : axis.levels)
      if (other.name == l.name)
        return e.fail(indexPath(o.at("levels"), i) + ".name",
                      "level \"" + l.name + "\" is named twice on axis " + axis.name);
    axis.levels.push_back(std::move(l));
  }
  return o.done();
}

// "from": "G" or a selector {"group": G, AXIS: LEVEL, ...}; the levels are checked against the
// source group once every group is read (checkFrom).
bool readFrom(Object& o, Group& g, Errors& e) {
  const ordered_json* v = o.get("from");
  if (!v) return true;
  const std::string path = o.at("from");
  if (v->is_string()) {
    g.from = v->get<std::string>();
    return true;
  }
  if (!v->is_object())
    return e.fail(path, "expected a group name or a selector {\"group\": G, AXIS: LEVEL, ...}");
  auto it = v->find("group");
  if (it == v->end()) return e.fail(keyPath(path, "group"), "missing (required)");
  if (!it->is_string()) return e.fail(keyPath(path, "group"), "expected a string");
  g.from = it->get<std::string>();
  for (auto l = v->begin(); l != v->end(); ++l) {
    if (l.key() == "group") continue;
    if (!l.value().is_string())
      return e.fail(keyPath(path, l.key()), "expected a level name (a string)");
    g.fromLevels[l.key()] = l.value().get<std::string>();
  }
  return true;
}

// Level policies: eval groups only, on the levels of one axis; without from every policy must be
// untrained (nothing else to evaluate).
bool checkPolicies(const Group& g, const std::string& path, const std::string& kind, Errors& e) {
  const Axis* chooser = nullptr;
  for (size_t a = 0; a < g.axes.size(); ++a)
    for (size_t l = 0; l < g.axes[a].levels.size(); ++l) {
      const Level& level = g.axes[a].levels[l];
      if (!level.policy) continue;
      const std::string where =
          path + ".axes[" + std::to_string(a) + "].levels[" + std::to_string(l) + "].policy";
      if (g.kind != CellKind::kEval)
        return e.fail(
            where, "only an eval group's levels have a policy (this is " + aKind(kind) + " group)");
      if (chooser && chooser != &g.axes[a])
        return e.fail(where, "axis " + chooser->name +
                                 " chooses the policy already (levels of one axis may set it)");
      chooser = &g.axes[a];
    }
  if (g.kind != CellKind::kEval || !g.from.empty()) return true;
  bool untrained = chooser == nullptr ? g.policy == EvalPolicy::kUntrained : true;
  if (chooser)
    for (const Level& l : chooser->levels)
      if (l.policy.value_or(g.policy) != EvalPolicy::kUntrained) untrained = false;
  if (untrained) return true;
  return e.fail(path,
                "an eval group needs from (the trained group it evaluates), unless "
                "its policy is untrained");
}

// "cell" and "headings" of an agreement / census group (top level or in its quick block).
bool readGrid(Object& o, bool measuring, const std::string& kind, std::optional<double>& cell,
              std::optional<int>& headings, Errors& e) {
  for (const char* key : {"cell", "headings"})
    if (o.has(key) && !measuring)
      return e.fail(o.at(key), std::string("only agreement and census groups have ") + key +
                                   " (this is " + aKind(kind) + " group)");
  double c = 0.0;
  int h = 0;
  if (o.has("cell")) {
    if (!o.number("cell", c, true)) return false;
    if (!(c > 0.0)) return e.fail(o.at("cell"), "the grid spacing must be > 0 m");
    cell = c;
  } else {
    o.get("cell");
  }
  if (o.has("headings")) {
    if (!o.integer("headings", h, 1, 3600, true)) return false;
    headings = h;
  } else {
    o.get("headings");
  }
  return true;
}

// The group's optional axes, each name once in the group.
bool readAxes(Object& o, Group& g, Errors& e) {
  if (const ordered_json* axes = o.array("axes", false)) {
    for (size_t i = 0; i < axes->size(); ++i) {
      Axis a;
      if (!readAxis((*axes)[i], indexPath(o.at("axes"), i), a, e)) return false;
      for (const Axis& other : g.axes)
        if (other.name == a.name)
          return e.fail(indexPath(o.at("axes"), i) + ".name",
                        "axis \"" + a.name + "\" is named twice in group " + g.name);
      g.axes.push_back(std::move(a));
    }
    return true;
  }
  return e.ok();  // absent, or not an array
}

bool readGroup(const ordered_json& j, const std::string& path, Group& g, Errors& e) {
  Object o(j, path, e);
  if (!o.isObject()) return false;
  if (!o.string("name", g.name, true) || !checkName(g.name, o.at("name"), e)) return false;
  std::string kind = "train";
  if (!o.choice("kind", kind, kKinds, false)) return false;
  g.kind = kind == "train"       ? CellKind::kTrain
           : kind == "eval"      ? CellKind::kEval
           : kind == "agreement" ? CellKind::kAgreement
                                 : CellKind::kCensus;
  if (!readAxes(o, g, e)) return false;
  if (!readAssignments(o, "set", g.set, e)) return false;
  if (!readFrom(o, g, e)) return false;
  std::string reuse, policy;
  if (!o.choice("reuse", reuse, kReuses, false)) return false;
  if (!o.choice("policy", policy, kPolicies, false)) return false;
  const bool train = g.kind == CellKind::kTrain, eval = g.kind == CellKind::kEval;
  const bool measuring = g.kind == CellKind::kAgreement || g.kind == CellKind::kCensus;
  if (o.has("reuse") && !(train && !g.from.empty()))
    return e.fail(o.at("reuse"), "only a train group with from reuses a source (this is " +
                                     aKind(kind) + " group" +
                                     (g.from.empty() ? " without from)" : ")"));
  if (train && !g.from.empty() && reuse.empty())
    return e.fail(o.at("from"), "a train group with from needs reuse (" + join(kReuses) + ")");
  if (o.has("policy") && !eval)
    return e.fail(o.at("policy"),
                  "only an eval group has a policy (this is " + aKind(kind) + " group)");
  if (measuring && !g.from.empty())
    return e.fail(o.at("from"), aKind(kind) + " group reads no trained agent (no from)");
  g.reuse = reuse == "sitsa"   ? Reuse::kSitsa
            : reuse == "tstc"  ? Reuse::kTstc
            : reuse == "apsst" ? Reuse::kApsst
            : reuse == "table" ? Reuse::kTable
                               : Reuse::kNone;
  g.policy = policyOf(policy);
  if (!checkPolicies(g, path, kind, e)) return false;
  std::optional<double> cell;
  std::optional<int> headings;
  if (!readGrid(o, measuring, kind, cell, headings, e)) return false;
  g.cell = cell.value_or(g.cell);
  g.headings = headings.value_or(g.headings);
  if (!o.integer("seeds", g.seeds, 1, 100000, false)) return false;
  if (const ordered_json* q = o.get("quick")) {
    Object qo(*q, o.at("quick"), e);
    if (!qo.isObject() || !readGrid(qo, measuring, kind, g.quickCell, g.quickHeadings, e) ||
        !readAssignments(qo, "set", g.quickSet, e) || !qo.done())
      return false;
  }
  return o.done();
}

// The measures each kind writes (docs/experiments.md, measures.json).
std::vector<std::string> measuresOf(CellKind k) {
  const std::vector<std::string> evalMeasures = {
      "final_success", "final_collisions", "final_path_ratio", "final_steps", "final_successes"};
  switch (k) {
    case CellKind::kTrain: {
      std::vector<std::string> m = evalMeasures;
      for (const char* s : {"episodes_to_80_sustained", "episodes_to_80", "mean_success",
                            "distinct_observations", "actions", "cpu_seconds", "actions_per_s"})
        m.push_back(s);
      return m;
    }
    case CellKind::kEval:
      return evalMeasures;
    case CellKind::kAgreement: {
      std::vector<std::string> m = {"rlpr_equal", "poses"};
      for (int b = 1; b <= 13; ++b) m.push_back("rlpr_bit_" + std::to_string(b));
      return m;
    }
    case CellKind::kCensus:
      return {"poses", "distinct", "poses_per_observation", "distinct_task", "distinct_structure"};
  }
  return {};
}

const Group* findGroup(const Spec& s, const std::string& name) {
  for (const Group& g : s.groups)
    if (g.name == name) return &g;
  return nullptr;
}

const Axis* findAxis(const Group& g, const std::string& name) {
  for (const Axis& a : g.axes)
    if (a.name == name) return &a;
  return nullptr;
}

std::vector<std::string> axisNames(const Group& g) {
  std::vector<std::string> n;
  for (const Axis& a : g.axes) n.push_back(a.name);
  return n;
}

std::vector<std::string> levelNames(const Axis& a) {
  std::vector<std::string> n;
  for (const Level& l : a.levels) n.push_back(l.name);
  return n;
}

std::vector<std::string> groupNames(const Spec& s) {
  std::vector<std::string> n;
  for (const Group& g : s.groups) n.push_back(g.name);
  return n;
}

// Checks that `axis` names an axis of `group` (a figure or claim key).
bool checkAxis(const Spec& s, const std::string& group, const std::string& axis,
               const std::string& path, Errors& e) {
  const Group* g = findGroup(s, group);
  if (!g) return false;
  if (findAxis(*g, axis)) return true;
  return e.fail(path, "no axis \"" + axis + "\" in group " + group +
                          " (axes: " + (g->axes.empty() ? "none" : join(axisNames(*g))) + ")");
}

bool checkGroupName(const Spec& s, const std::string& name, const std::string& path, Errors& e) {
  if (findGroup(s, name)) return true;
  return e.fail(path, "no group \"" + name + "\" (groups: " + join(groupNames(s)) + ")");
}

bool checkMeasure(const Group& g, const std::string& measure, const std::string& path, Errors& e) {
  std::vector<std::string> m = measuresOf(g.kind);
  if (std::find(m.begin(), m.end(), measure) != m.end()) return true;
  return e.fail(path, "no measure \"" + measure + "\" in " + std::string(kindName(g.kind)) +
                          " group " + g.name + " (measures: " + join(m) + ")");
}

bool readSelector(const Spec& s, const ordered_json& j, const std::string& path, Selector& sel,
                  Errors& e) {
  if (!j.is_object()) return e.fail(path, "expected an object {\"group\": G, AXIS: LEVEL, ...}");
  auto g = j.find("group");
  if (g == j.end()) return e.fail(keyPath(path, "group"), "missing (required)");
  if (!g->is_string()) return e.fail(keyPath(path, "group"), "expected a string");
  sel.group = g->get<std::string>();
  if (!checkGroupName(s, sel.group, keyPath(path, "group"), e)) return false;
  const Group& group = *findGroup(s, sel.group);
  for (auto it = j.begin(); it != j.end(); ++it) {
    if (it.key() == "group") continue;
    const std::string where = keyPath(path, it.key());
    const Axis* axis = findAxis(group, it.key());
    if (!axis)
      return e.fail(where, "no axis \"" + it.key() + "\" in group " + group.name + " (axes: " +
                               (group.axes.empty() ? "none" : join(axisNames(group))) + ")");
    if (!it.value().is_string()) return e.fail(where, "expected a level name (a string)");
    const std::string level = it.value().get<std::string>();
    std::vector<std::string> levels = levelNames(*axis);
    if (std::find(levels.begin(), levels.end(), level) == levels.end())
      return e.fail(where, "no level \"" + level + "\" on axis " + axis->name +
                               " (levels: " + join(levels) + ")");
    sel.levels[it.key()] = level;
  }
  return true;
}

bool readRule(const ordered_json* j, const std::string& path, Rule& rule, Errors& e) {
  if (!j) return e.fail(path, "missing (required)");
  if (!j->is_object() || j->size() != 1)
    return e.fail(path, "expected {\"lower_above\": x} or {\"upper_below\": x}");
  auto it = j->begin();
  if (it.key() != "lower_above" && it.key() != "upper_below")
    return e.fail(keyPath(path, it.key()), "unknown rule (allowed: lower_above, upper_below)");
  if (!it.value().is_number()) return e.fail(keyPath(path, it.key()), "expected a number");
  rule.kind = it.key() == "lower_above" ? Rule::Kind::kLowerAbove : Rule::Kind::kUpperBelow;
  rule.x = it.value().get<double>();
  return true;
}

// holds_if and fails_if must not both be met by one interval [lo, hi] (lo <= hi).
bool rulesExclusive(const Rule& holds, const Rule& fails) {
  using K = Rule::Kind;
  if (holds.kind == fails.kind) return false;
  if (holds.kind == K::kLowerAbove) return holds.x >= fails.x;  // lo > h and hi < f: h < f
  return fails.x >= holds.x;                                    // hi < h and lo > f: f < h
}

const std::vector<std::string> kStatistics = {"iqm", "iqm_difference", "iqm_ratio",
                                              "probability_of_improvement"};

bool readCheck(const Spec& s, const ordered_json& j, const std::string& path,
               const std::string& forEach, Check& c, Errors& e) {
  Object o(j, path, e);
  if (!o.isObject()) return false;
  c.where = path;
  std::string statistic;
  if (!o.choice("statistic", statistic, kStatistics, true)) return false;
  c.statistic = statistic == "iqm"              ? Statistic::kIqm
                : statistic == "iqm_difference" ? Statistic::kIqmDifference
                : statistic == "iqm_ratio"      ? Statistic::kIqmRatio
                                                : Statistic::kProbabilityOfImprovement;
  if (!o.string("measure", c.measure, true)) return false;
  std::string better;
  if (!o.choice("better", better, {"lower", "higher"}, false)) return false;
  const bool poi = c.statistic == Statistic::kProbabilityOfImprovement;
  if (poi && better.empty())
    return e.fail(o.at("better"), "missing (probability_of_improvement needs lower or higher)");
  if (!poi && !better.empty())
    return e.fail(o.at("better"), "only probability_of_improvement has a better direction");
  c.lowerIsBetter = better != "higher";
  const ordered_json* a = o.get("a");
  if (!a) return o.missing("a");
  if (!readSelector(s, *a, o.at("a"), c.a, e)) return false;
  const ordered_json* b = o.get("b");
  if (c.statistic == Statistic::kIqm) {
    if (b) return e.fail(o.at("b"), "iqm reads one selector (a) only");
  } else {
    if (!b) return o.missing("b");
    if (!readSelector(s, *b, o.at("b"), c.b, e)) return false;
  }
  // The measure must exist in every group the check reads.
  if (!checkMeasure(*findGroup(s, c.a.group), c.measure, o.at("measure"), e)) return false;
  if (b && !checkMeasure(*findGroup(s, c.b.group), c.measure, o.at("measure"), e)) return false;
  if (!forEach.empty()) {
    for (const Selector* sel : {&c.a, &c.b}) {
      if (sel == &c.b && !b) continue;
      const std::string where = sel == &c.a ? o.at("a") : o.at("b");
      if (!checkAxis(s, sel->group, forEach, where, e)) return false;
      if (sel->levels.count(forEach))
        return e.fail(keyPath(where, forEach), "the claim's for_each sets this axis already");
    }
    if (b) {
      const Axis* xa = findAxis(*findGroup(s, c.a.group), forEach);
      const Axis* xb = findAxis(*findGroup(s, c.b.group), forEach);
      if (levelNames(*xa) != levelNames(*xb))
        return e.fail(path, "for_each axis " + forEach + " has other levels in group " + c.a.group +
                                " than in group " + c.b.group);
    }
  }
  if (!readRule(o.get("holds_if"), o.at("holds_if"), c.holdsIf, e) ||
      !readRule(o.get("fails_if"), o.at("fails_if"), c.failsIf, e))
    return false;
  if (!rulesExclusive(c.holdsIf, c.failsIf))
    return e.fail(o.at("fails_if"),
                  "holds_if and fails_if can both be met by one interval "
                  "(use lower_above x with upper_below y <= x, or the reverse)");
  return o.done();
}

bool readClaim(const Spec& s, const ordered_json& j, const std::string& path, Claim& c, Errors& e) {
  Object o(j, path, e);
  if (!o.isObject()) return false;
  if (!o.string("name", c.name, true) || !checkName(c.name, o.at("name"), e)) return false;
  if (!o.string("text", c.text, true) || !o.string("for_each", c.forEach, false)) return false;
  std::string combine = "all";
  if (!o.choice("combine", combine, {"all", "any"}, false)) return false;
  c.combineAll = combine == "all";
  const ordered_json* checks = o.array("checks", true);
  if (!checks) return false;
  if (checks->empty()) return e.fail(o.at("checks"), "a claim needs at least one check");
  for (size_t i = 0; i < checks->size(); ++i) {
    Check k;
    if (!readCheck(s, (*checks)[i], indexPath(o.at("checks"), i), c.forEach, k, e)) return false;
    c.checks.push_back(std::move(k));
  }
  return o.done();
}

const std::vector<std::string> kFigureKinds = {"curve", "level", "bars"};
const std::vector<std::string> kCurveMetrics = {"success", "collision", "steps", "path_ratio"};

// A level figure's optional `with`: other groups with the figure's x levels (names and values)
// and its measure, each once and not the figure's own group.
bool readFigureWith(const Spec& s, Object& o, Figure& f, Errors& e) {
  const ordered_json* with = o.array("with", false);
  if (!with) return !o.has("with");  // absent, or not an array (reported)
  const Axis& x = *findAxis(*findGroup(s, f.group), f.x);
  for (size_t i = 0; i < with->size(); ++i) {
    const std::string path = indexPath(o.at("with"), i);
    if (!(*with)[i].is_string()) return e.fail(path, "expected a group name");
    const std::string name = (*with)[i].get<std::string>();
    if (!checkGroupName(s, name, path, e)) return false;
    if (name == f.group || std::find(f.with.begin(), f.with.end(), name) != f.with.end())
      return e.fail(path, "group " + name + " is in the figure already");
    const Group& g = *findGroup(s, name);
    const Axis* gx = findAxis(g, f.x);
    if (!gx) return e.fail(path, "group " + name + " has no axis \"" + f.x + "\" (the figure's x)");
    bool same = levelNames(*gx) == levelNames(x);
    for (size_t k = 0; same && k < x.levels.size(); ++k)
      same = gx->levels[k].value == x.levels[k].value;
    if (!same)
      return e.fail(path, "axis " + f.x + " of group " + name +
                              " has other levels or values than in group " + f.group);
    if (!checkMeasure(g, f.measure, path, e)) return false;
    f.with.push_back(name);
  }
  return true;
}

bool readFigure(const Spec& s, const ordered_json& j, const std::string& path, Figure& f,
                Errors& e) {
  Object o(j, path, e);
  if (!o.isObject()) return false;
  if (!o.string("name", f.name, true) || !checkName(f.name, o.at("name"), e)) return false;
  if (!o.choice("kind", f.kind, kFigureKinds, true)) return false;
  if (!o.string("group", f.group, true) || !checkGroupName(s, f.group, o.at("group"), e))
    return false;
  const Group& g = *findGroup(s, f.group);
  // Which keys each kind takes; the others are unknown keys.
  const bool curve = f.kind == "curve", level = f.kind == "level";
  if (curve) {
    if (!o.string("panels", f.panels, false) || !o.string("series", f.series, false) ||
        !o.choice("metric", f.metric, kCurveMetrics, true))
      return false;
    if (g.kind != CellKind::kTrain)
      return e.fail(o.at("group"), "a curve draws learning curves: group " + g.name + " is " +
                                       aKind(kindName(g.kind)) + " group, not train");
  } else {
    if (level && !o.string("x", f.x, true)) return false;
    if (!o.string("series", f.series, !level) || !o.string("measure", f.measure, true))
      return false;
    if (!checkMeasure(g, f.measure, o.at("measure"), e)) return false;
  }
  if (!f.panels.empty() && !checkAxis(s, f.group, f.panels, o.at("panels"), e)) return false;
  if (!f.series.empty() && !checkAxis(s, f.group, f.series, o.at("series"), e)) return false;
  if (level) {
    if (!checkAxis(s, f.group, f.x, o.at("x"), e)) return false;
    for (const Level& l : findAxis(g, f.x)->levels)
      if (!l.value)
        return e.fail(o.at("x"), "level \"" + l.name + "\" of axis " + f.x +
                                     " has no value (a level figure plots against it)");
    if (f.series == f.x) return e.fail(o.at("series"), "series and x are the same axis");
    if (!readFigureWith(s, o, f, e)) return false;
  }
  if (!f.panels.empty() && f.panels == f.series)
    return e.fail(o.at("series"), "series and panels are the same axis");
  return o.done();
}

// Each group's `from` names another train group, shares its axes, and makes no cycle.
bool checkFrom(const Spec& s, size_t gi, Errors& e) {
  const Group& g = s.groups[gi];
  if (g.from.empty()) return true;
  const std::string path = "groups[" + std::to_string(gi) + "]";
  if (!checkGroupName(s, g.from, path + ".from", e)) return false;
  const Group& src = *findGroup(s, g.from);
  if (src.kind != CellKind::kTrain)
    return e.fail(path + ".from", "group " + src.name + " is " + aKind(kindName(src.kind)) +
                                      " group; from names a train group (its agents)");
  // Walk the chain: a cycle comes back to this group.
  std::set<std::string> seen = {g.name};
  for (const Group* cur = &src; cur; cur = cur->from.empty() ? nullptr : findGroup(s, cur->from)) {
    if (seen.count(cur->name))
      return e.fail(path + ".from", "from makes a cycle (" + g.name + " -> " + g.from +
                                        " -> ... -> " + cur->name + ")");
    seen.insert(cur->name);
  }
  // Levels the from selector fixes name axes and levels of the source.
  for (const auto& [axis, level] : g.fromLevels) {
    const std::string where = path + ".from." + axis;
    const Axis* sa = findAxis(src, axis);
    if (!sa)
      return e.fail(where, "no axis \"" + axis + "\" in group " + src.name + " (axes: " +
                               (src.axes.empty() ? "none" : join(axisNames(src))) + ")");
    std::vector<std::string> levels = levelNames(*sa);
    if (std::find(levels.begin(), levels.end(), level) == levels.end())
      return e.fail(where, "no level \"" + level + "\" on axis " + axis + " of group " + src.name +
                               " (levels: " + join(levels) + ")");
  }
  // Every seed needs its source cell.
  if (src.seeds > 0 && (g.seeds == 0 || g.seeds > src.seeds))
    return e.fail(path + (g.seeds > 0 ? ".seeds" : ".from"),
                  "group " + src.name + " has " + std::to_string(src.seeds) +
                      " seeds, fewer than " + g.name +
                      (g.seeds > 0 ? "'s " + std::to_string(g.seeds)
                                   : " (the experiment's; give it seeds too)"));
  // The source cell must be unique: every axis of the source the selector leaves open is an axis
  // here, with its levels.
  for (const Axis& sa : src.axes) {
    if (g.fromLevels.count(sa.name)) continue;
    const Axis* mine = findAxis(g, sa.name);
    if (!mine)
      return e.fail(path + ".from", "group " + src.name + " has axis " + sa.name + " that " +
                                        g.name +
                                        " lacks, so the source cell is not unique (add "
                                        "axis " +
                                        sa.name + " to " + g.name + ")");
    std::vector<std::string> have = levelNames(sa);
    for (size_t li = 0; li < mine->levels.size(); ++li)
      if (std::find(have.begin(), have.end(), mine->levels[li].name) == have.end()) {
        size_t ai = static_cast<size_t>(mine - g.axes.data());
        return e.fail(
            path + ".axes[" + std::to_string(ai) + "].levels[" + std::to_string(li) + "].name",
            "no level \"" + mine->levels[li].name + "\" on axis " + sa.name + " of group " +
                src.name + " (from; levels: " + join(have) + ")");
      }
  }
  return true;
}

// The top-level fields before the groups: format, version, name, title, claim, book, seeds, set.
bool readHeader(Object& o, Spec& s, Errors& e) {
  std::string format;
  int version = 0;
  if (!o.isObject() || !o.string("format", format, true)) return false;
  if (format != "rlpr-experiment")
    return e.fail("format", "'" + format + "' is not rlpr-experiment");
  return o.integer("version", version, 1, 1, true) && o.string("name", s.name, true) &&
         checkName(s.name, "name", e) && o.string("title", s.title, true) &&
         o.string("claim", s.claim, false) && o.string("book", s.book, false) &&
         o.integer("seeds", s.seeds, 1, 100000, false) && readAssignments(o, "set", s.set, e);
}

// The experiment's quick block, if any: seeds, episodes_scale (> 0), set.
bool readQuick(Object& o, Spec& s, Errors& e) {
  const ordered_json* q = o.get("quick");
  if (!q) return true;
  Object qo(*q, "quick", e);
  if (!qo.isObject() || !qo.integer("seeds", s.quick.seeds, 1, 100000, false) ||
      !qo.number("episodes_scale", s.quick.episodesScale, false) ||
      !readAssignments(qo, "set", s.quick.set, e))
    return false;
  if (!(s.quick.episodesScale > 0.0)) return e.fail("quick.episodes_scale", "must be > 0");
  return qo.done();
}

// The groups (at least one, each name once), then every group's from.
bool readGroups(Object& o, Spec& s, Errors& e) {
  const ordered_json* groups = o.array("groups", true);
  if (!groups) return false;
  if (groups->empty()) return e.fail("groups", "an experiment needs at least one group");
  for (size_t i = 0; i < groups->size(); ++i) {
    Group g;
    if (!readGroup((*groups)[i], indexPath("groups", i), g, e)) return false;
    if (findGroup(s, g.name))
      return e.fail(indexPath("groups", i) + ".name", "group \"" + g.name + "\" is named twice");
    s.groups.push_back(std::move(g));
  }
  for (size_t i = 0; i < s.groups.size(); ++i)
    if (!checkFrom(s, i, e)) return false;
  return true;
}

// An optional array of named items under `key` ("figures", "claims"), each read by
// `read(json, path, item)`, each name once (`what` names an item in the message).
template <typename T, typename Read>
bool readNamedList(Object& o, const std::string& key, const std::string& what,
                   std::vector<T>& items, Read read, Errors& e) {
  if (const ordered_json* list = o.array(key, false)) {
    for (size_t i = 0; i < list->size(); ++i) {
      T item;
      if (!read((*list)[i], indexPath(key, i), item)) return false;
      for (const T& other : items)
        if (other.name == item.name)
          return e.fail(indexPath(key, i) + ".name",
                        what + " \"" + item.name + "\" is named twice");
      items.push_back(std::move(item));
    }
  }
  return e.ok();
}

// The optional discussion: an array of strings.
bool readDiscussion(Object& o, Spec& s, Errors& e) {
  if (const ordered_json* discussion = o.array("discussion", false)) {
    for (size_t i = 0; i < discussion->size(); ++i) {
      if (!(*discussion)[i].is_string())
        return e.fail(indexPath("discussion", i), "expected a string");
      s.discussion.push_back((*discussion)[i].get<std::string>());
    }
  }
  return e.ok();
}

}  // namespace

const char* kindName(CellKind k) {
  switch (k) {
    case CellKind::kTrain:
      return "train";
    case CellKind::kEval:
      return "eval";
    case CellKind::kAgreement:
      return "agreement";
    case CellKind::kCensus:
      return "census";
  }
  return "?";
}

const char* reuseName(Reuse r) {
  switch (r) {
    case Reuse::kNone:
      return "none";
    case Reuse::kSitsa:
      return "sitsa";
    case Reuse::kTstc:
      return "tstc";
    case Reuse::kApsst:
      return "apsst";
    case Reuse::kTable:
      return "table";
  }
  return "?";
}

const char* policyName(EvalPolicy p) {
  switch (p) {
    case EvalPolicy::kGreedy:
      return "greedy";
    case EvalPolicy::kStructureApsst:
      return "structure-apsst";
    case EvalPolicy::kStructureTstc:
      return "structure-tstc";
    case EvalPolicy::kUntrained:
      return "untrained";
  }
  return "?";
}

bool differOnlyInDiscussion(const std::string& a, const std::string& b) {
  // nlohmann::json compares objects whatever the order of their keys.
  const auto withoutDiscussion = [](const std::string& text) {
    nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
    if (j.is_object()) j.erase("discussion");
    return j;
  };
  const nlohmann::json ja = withoutDiscussion(a);
  return !ja.is_discarded() && ja == withoutDiscussion(b);
}

std::vector<std::string> measureNames(CellKind kind) { return measuresOf(kind); }

bool parseSpec(const std::string& text, const std::string& source, Spec& out, std::string& error) {
  Errors e(source);
  ordered_json root = ordered_json::parse(text, nullptr, false);
  if (root.is_discarded()) {
    error = source + ": not valid JSON";
    return false;
  }
  Spec s;
  s.source = source;
  s.text = text;
  Object o(root, "", e);
  // In file order; reading stops at the first error, and unknown keys are checked last.
  const auto figure = [&](const ordered_json& j, const std::string& path, Figure& f) {
    return readFigure(s, j, path, f, e);
  };
  const auto claim = [&](const ordered_json& j, const std::string& path, Claim& c) {
    return readClaim(s, j, path, c, e);
  };
  if (readHeader(o, s, e) && readQuick(o, s, e) && readGroups(o, s, e) &&
      readNamedList(o, "figures", "figure", s.figures, figure, e) &&
      readNamedList(o, "claims", "claim", s.claims, claim, e) && readDiscussion(o, s, e))
    o.done();
  error = e.error();
  if (error.empty()) out = std::move(s);
  return error.empty();
}

}  // namespace lab::experiment
