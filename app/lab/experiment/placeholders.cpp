#include "app/lab/experiment/placeholders.h"

#include <sstream>
#include <vector>

namespace lab::experiment {
namespace {

const char* kKnown = "iqm, ci, diff, ratio, poi, n, verdict";

// Measures whose better direction {{poi}} knows without being told.
bool defaultDirection(const std::string& measure, bool& lowerIsBetter) {
  for (const char* m : {"episodes_to_80", "episodes_to_80_sustained", "final_collisions",
                        "final_path_ratio", "final_steps"})
    if (measure == m) {
      lowerIsBetter = true;
      return true;
    }
  for (const char* m : {"final_success", "mean_success", "rlpr_equal"})
    if (measure == m) {
      lowerIsBetter = false;
      return true;
    }
  return false;
}

// The sample a condition path names, for one placeholder.
bool sampleAt(const ExperimentResults& r, const std::string& path, const std::string& measure,
              stats::Sample& s, std::vector<const Condition*>& conds, Selector& sel,
              std::string& error) {
  return parseConditionPath(r, path, sel, error) && selectConditions(r, sel, conds, error) &&
         sampleOf(r, conds, measure, s, error);
}

// The placeholder has lo..hi arguments after its kind; else `error` shows its form.
bool arity(const std::vector<std::string>& w, size_t lo, size_t hi, const char* form,
           std::string& error) {
  if (w.size() - 1 >= lo && w.size() - 1 <= hi) return true;
  error = std::string("expected {{") + form + "}}";
  return false;
}

// Seeds of the conditions whose cells have finished.
int finishedSeeds(const std::vector<const Condition*>& conds) {
  int done = 0;
  for (const Condition* c : conds) done += static_cast<int>(c->seeds.size()) - c->missing();
  return done;
}

// {{verdict CLAIM}}: the claim's outcome.
bool expandVerdict(const std::map<std::string, Outcome>& verdicts,
                   const std::vector<std::string>& w, std::string& out, std::string& error) {
  if (!arity(w, 1, 1, "verdict CLAIM", error)) return false;
  auto it = verdicts.find(w[1]);
  if (it == verdicts.end()) {
    error = "no claim \"" + w[1] + "\"";
    return false;
  }
  out = outcomeText(it->second);
  return true;
}

// {{n CONDITION}}: the finished seeds of the condition.
bool expandCount(const ExperimentResults& r, const std::vector<std::string>& w, std::string& out,
                 std::string& error) {
  if (!arity(w, 1, 1, "n CONDITION", error)) return false;
  Selector sel;
  std::vector<const Condition*> conds;
  if (!parseConditionPath(r, w[1], sel, error) || !selectConditions(r, sel, conds, error))
    return false;
  out = std::to_string(finishedSeeds(conds));
  return true;
}

// {{iqm CONDITION MEASURE}} and {{ci CONDITION MEASURE}}: the interquartile mean, alone or with
// its interval.
bool expandEstimate(const ExperimentResults& r, const std::vector<std::string>& w, std::string& out,
                    std::string& error) {
  const std::string& kind = w[0];
  if (!arity(w, 2, 2, kind == "iqm" ? "iqm CONDITION MEASURE" : "ci CONDITION MEASURE", error))
    return false;
  stats::Sample s;
  std::vector<const Condition*> conds;
  Selector sel;
  if (!sampleAt(r, w[1], w[2], s, conds, sel, error)) return false;
  stats::Estimate e = stats::estimateIqm(s, kVerdictBootstrap);
  // No value is a result (an unfinished suite, a path ratio without a success), not an error.
  if (!e.defined) {
    const int done = finishedSeeds(conds);
    out = done == 0 ? "– (no finished cell yet)" : "– (" + e.why + ")";
    return true;
  }
  out = kind == "ci" ? formatEstimate(e) : stats::boundPrefix(e.bound) + formatNumber(e.value);
  return true;
}

// The estimate of {{poi A B MEASURE [lower|higher]}}: the better direction given or known.
bool poiEstimate(const ExperimentResults& r, const std::vector<std::string>& w, stats::Estimate& e,
                 std::string& error) {
  Selector sa, sb;
  if (!parseConditionPath(r, w[1], sa, error) || !parseConditionPath(r, w[2], sb, error))
    return false;
  bool lower = true;
  if (w.size() == 5) {
    if (w[4] != "lower" && w[4] != "higher") {
      error = "better is \"lower\" or \"higher\", not \"" + w[4] + "\"";
      return false;
    }
    lower = w[4] == "lower";
  } else if (!defaultDirection(w[3], lower)) {
    error =
        "say whether lower or higher " + w[3] + " is better: {{poi A B " + w[3] + " lower|higher}}";
    return false;
  }
  // Paired as a check pairs them: a claim and its discussion give the same number.
  Check check;
  check.statistic = Statistic::kProbabilityOfImprovement;
  check.measure = w[3];
  check.lowerIsBetter = lower;
  check.a = sa;
  check.b = sb;
  check.where = "poi";
  CheckOutcome c;
  if (!evaluateCheck(r, check, "", "", c, error)) return false;
  e = c.estimate;
  return true;
}

// {{diff A B MEASURE}}, {{ratio A B MEASURE}}, {{poi A B MEASURE [lower|higher]}}: an estimate
// with its interval.
bool expandComparison(const ExperimentResults& r, const std::vector<std::string>& w,
                      std::string& out, std::string& error) {
  const std::string& kind = w[0];
  bool poi = kind == "poi";
  if (!arity(w, 3, poi ? 4 : 3, poi ? "poi A B MEASURE [lower|higher]" : "diff|ratio A B MEASURE",
             error))
    return false;
  stats::Estimate e;
  if (poi) {
    if (!poiEstimate(r, w, e, error)) return false;
  } else {
    Selector sa, sb;
    stats::Sample a, b;
    std::vector<const Condition*> ca, cb;
    if (!sampleAt(r, w[1], w[3], a, ca, sa, error) || !sampleAt(r, w[2], w[3], b, cb, sb, error))
      return false;
    e = kind == "diff" ? stats::estimateIqmDifference(a, b, kVerdictBootstrap)
                       : stats::estimateIqmRatio(a, b, kVerdictBootstrap);
  }
  if (!e.defined) {
    out = "– (" + e.why + ")";
    return true;
  }
  out = formatEstimate(e);
  return true;
}

// One placeholder's text from its words; false with a message.
bool expand(const ExperimentResults& r, const std::map<std::string, Outcome>& verdicts,
            const std::vector<std::string>& w, std::string& out, std::string& error) {
  const std::string& kind = w[0];
  if (kind == "verdict") return expandVerdict(verdicts, w, out, error);
  if (kind == "n") return expandCount(r, w, out, error);
  if (kind == "iqm" || kind == "ci") return expandEstimate(r, w, out, error);
  if (kind == "diff" || kind == "ratio" || kind == "poi") return expandComparison(r, w, out, error);
  error = std::string("unknown placeholder (known: ") + kKnown + ")";
  return false;
}

}  // namespace

bool parseConditionPath(const ExperimentResults& results, const std::string& path, Selector& out,
                        std::string& error) {
  out = Selector{};
  std::vector<std::string> parts;
  std::stringstream ss(path);
  std::string p;
  while (std::getline(ss, p, '/')) parts.push_back(p);
  if (parts.empty() || parts[0].empty()) {
    error = "\"" + path + "\": expected GROUP/LEVEL/…";
    return false;
  }
  const Group* g = nullptr;
  for (const Group& x : results.spec.groups)
    if (x.name == parts[0]) g = &x;
  if (!g) {
    error = "\"" + path + "\": no group \"" + parts[0] + "\"";
    return false;
  }
  if (parts.size() - 1 > g->axes.size()) {
    error =
        "\"" + path + "\": group " + g->name + " has " + std::to_string(g->axes.size()) + " axes";
    return false;
  }
  out.group = g->name;
  for (size_t i = 1; i < parts.size(); ++i)
    if (parts[i] != "*") out.levels[g->axes[i - 1].name] = parts[i];
  return true;
}

bool fillPlaceholders(const ExperimentResults& results,
                      const std::map<std::string, Outcome>& verdicts, const std::string& text,
                      const std::string& where, std::string& out, std::string& error) {
  out.clear();
  size_t at = 0;
  for (;;) {
    size_t open = text.find("{{", at);
    if (open == std::string::npos) break;
    size_t close = text.find("}}", open + 2);
    if (close == std::string::npos) {
      error = where + ": \"{{\" without \"}}\"";
      return false;
    }
    out += text.substr(at, open - at);
    std::string inner = text.substr(open + 2, close - open - 2);
    std::vector<std::string> words;
    std::stringstream ss(inner);
    for (std::string w; ss >> w;) words.push_back(w);
    std::string value;
    if (words.empty()) {
      error = where + ": {{}}: empty placeholder (known: " + kKnown + ")";
      return false;
    }
    if (!expand(results, verdicts, words, value, error)) {
      error = where + ": {{" + inner + "}}: " + error;
      return false;
    }
    out += value;
    at = close + 2;
  }
  out += text.substr(at);
  return true;
}

}  // namespace lab::experiment
