#include "app/lab/experiment/verdict.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <string>

namespace lab::experiment {
namespace {

// The levels of the axes a condition spans within its selector, as "axis=level,…" (sorted by
// axis), so that conditions of a and b can be paired.
std::string spannedKey(const Condition& c, const Selector& s) {
  std::map<std::string, std::string> spanned;
  for (size_t i = 0; i < c.axes.size(); ++i)
    if (!s.levels.count(c.axes[i])) spanned[c.axes[i]] = c.levels[i];
  std::string key;
  for (const auto& [a, l] : spanned) key += a + "=" + l + ",";
  return key;
}

// The strata of a and b paired for the probability of improvement: by the levels they span;
// a side with one condition is compared with every condition of the other.
bool pairStrata(const std::vector<const Condition*>& ca, const Selector& sa,
                const std::vector<const Condition*>& cb, const Selector& sb, stats::Sample& a,
                stats::Sample& b, std::string& error) {
  stats::Sample pa, pb;
  if (ca.size() == 1 || cb.size() == 1) {
    for (size_t i = 0; i < std::max(ca.size(), cb.size()); ++i) {
      pa.push_back(a[ca.size() == 1 ? 0 : i]);
      pb.push_back(b[cb.size() == 1 ? 0 : i]);
    }
  } else {
    std::map<std::string, size_t> byKey;
    for (size_t j = 0; j < cb.size(); ++j) byKey[spannedKey(*cb[j], sb)] = j;
    for (size_t i = 0; i < ca.size(); ++i) {
      auto it = byKey.find(spannedKey(*ca[i], sa));
      if (it == byKey.end() || ca.size() != cb.size()) {
        error = "cannot pair the conditions of a and b (a spans " + std::to_string(ca.size()) +
                " conditions, b " + std::to_string(cb.size()) +
                "; they must span the same axes and levels, or one side a single condition)";
        return false;
      }
      pa.push_back(a[i]);
      pb.push_back(b[it->second]);
    }
  }
  a = std::move(pa);
  b = std::move(pb);
  return true;
}

// The selector with the for_each level added; false if it names another level of that axis.
bool withLevel(const Selector& s, const std::string& axis, const std::string& level, Selector& out,
               std::string& error) {
  out = s;
  if (axis.empty()) return true;
  auto it = s.levels.find(axis);
  if (it != s.levels.end() && it->second != level) {
    error = "names " + axis + " \"" + it->second + "\", for_each asks for \"" + level + "\"";
    return false;
  }
  out.levels[axis] = level;
  return true;
}

// "lower end 0.62 > 0.5": the rule with the number that met it.
std::string metText(const stats::Estimate& e, const Rule& r) {
  std::string rule = ruleText(r);
  bool lower = r.kind == Rule::Kind::kLowerAbove;
  return std::string(lower ? "lower end " : "upper end ") + formatNumber(lower ? e.lo : e.hi) +
         rule.substr(rule.find(lower ? " >" : " <"));
}

}  // namespace

const char* outcomeText(Outcome o) {
  switch (o) {
    case Outcome::kHolds:
      return "holds";
    case Outcome::kFails:
      return "does not hold";
    case Outcome::kInconclusive:
      return "inconclusive";
  }
  return "";
}

const char* statisticName(Statistic s) {
  switch (s) {
    case Statistic::kIqm:
      return "iqm";
    case Statistic::kIqmDifference:
      return "iqm_difference";
    case Statistic::kIqmRatio:
      return "iqm_ratio";
    case Statistic::kProbabilityOfImprovement:
      return "probability_of_improvement";
  }
  return "";
}

std::string ruleText(const Rule& r) {
  // Thresholds as written in the file (0.5, not 0.500).
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", r.x);
  return (r.kind == Rule::Kind::kLowerAbove ? "lower end > " : "upper end < ") + std::string(buf);
}

bool meetsRule(const stats::Estimate& e, const Rule& r) {
  if (!e.defined) return false;
  using stats::Bound;
  if (r.kind == Rule::Kind::kLowerAbove)
    return (e.bound == Bound::kExact || e.bound == Bound::kLower) && e.lo > r.x;
  return (e.bound == Bound::kExact || e.bound == Bound::kUpper) && e.hi < r.x;
}

namespace {

// The outcome of a computed check and what decided it. Incomplete conditions never decide: the
// missing seeds could change the interval.
void decideOutcome(const Check& check, CheckOutcome& out) {
  const stats::Estimate& e = out.estimate;
  if (out.missingCells > 0) {
    out.outcome = Outcome::kInconclusive;
    out.reason = "missing " + std::to_string(out.missingCells) + " cell" +
                 (out.missingCells == 1 ? "" : "s");
  } else if (!e.defined) {
    out.outcome = Outcome::kInconclusive;
    out.reason = e.why;
  } else if (meetsRule(e, check.holdsIf)) {
    out.outcome = Outcome::kHolds;
    out.reason = metText(e, check.holdsIf);
  } else if (meetsRule(e, check.failsIf)) {
    out.outcome = Outcome::kFails;
    out.reason = metText(e, check.failsIf);
  } else {
    out.outcome = Outcome::kInconclusive;
    out.reason = "neither " + ruleText(check.holdsIf) + " (holds) nor " + ruleText(check.failsIf) +
                 " (fails)";
    if (e.bound != stats::Bound::kExact) out.reason += " (censored values bound the statistic)";
  }
}

}  // namespace

bool evaluateCheck(const ExperimentResults& results, const Check& check, const std::string& axis,
                   const std::string& level, CheckOutcome& out, std::string& error) {
  out.level = level;
  bool twoSided = check.statistic != Statistic::kIqm;
  Selector sa, sb;
  std::vector<const Condition*> ca, cb;
  stats::Sample a, b;
  auto fail = [&](const char* side) {
    error = check.where + "." + side + ": " + error;
    return false;
  };
  if (!withLevel(check.a, axis, level, sa, error) || !selectConditions(results, sa, ca, error) ||
      !sampleOf(results, ca, check.measure, a, error))
    return fail("a");
  if (twoSided &&
      (!withLevel(check.b, axis, level, sb, error) || !selectConditions(results, sb, cb, error) ||
       !sampleOf(results, cb, check.measure, b, error)))
    return fail("b");
  out.missingCells = missingCells(ca) + (twoSided ? missingCells(cb) : 0);
  const stats::BootstrapOptions& o = kVerdictBootstrap;
  switch (check.statistic) {
    case Statistic::kIqm:
      out.estimate = stats::estimateIqm(a, o);
      break;
    case Statistic::kIqmDifference:
      out.estimate = stats::estimateIqmDifference(a, b, o);
      break;
    case Statistic::kIqmRatio:
      out.estimate = stats::estimateIqmRatio(a, b, o);
      break;
    case Statistic::kProbabilityOfImprovement:
      if (!pairStrata(ca, sa, cb, sb, a, b, error)) {
        error = check.where + ": " + error;
        return false;
      }
      out.estimate = stats::estimateImprovement(a, b, check.lowerIsBetter, o);
      break;
  }
  decideOutcome(check, out);
  return true;
}

Outcome combineOutcomes(const std::vector<Outcome>& outcomes, bool all) {
  int holds = 0, fails = 0;
  for (Outcome o : outcomes) {
    holds += o == Outcome::kHolds ? 1 : 0;
    fails += o == Outcome::kFails ? 1 : 0;
  }
  int n = static_cast<int>(outcomes.size());
  if (n == 0) return Outcome::kInconclusive;
  if (all) {
    if (fails > 0) return Outcome::kFails;
    return holds == n ? Outcome::kHolds : Outcome::kInconclusive;
  }
  if (holds > 0) return Outcome::kHolds;
  return fails == n ? Outcome::kFails : Outcome::kInconclusive;
}

bool decideClaim(const ExperimentResults& results, const Claim& claim, ClaimOutcome& out,
                 std::string& error) {
  out = ClaimOutcome{};
  std::vector<Outcome> outcomes;
  for (size_t k = 0; k < claim.checks.size(); ++k) {
    const Check& check = claim.checks[k];
    // The for_each levels are those of a's group.
    std::vector<std::string> levels = {""};
    if (!claim.forEach.empty()) {
      levels.clear();
      for (const Group& g : results.spec.groups)
        if (g.name == check.a.group)
          for (const Axis& ax : g.axes)
            if (ax.name == claim.forEach)
              for (const Level& l : ax.levels) levels.push_back(l.name);
      if (levels.empty()) {
        error = check.where + ".a: group " + check.a.group + " has no axis \"" + claim.forEach +
                "\" (for_each)";
        return false;
      }
    }
    for (const std::string& level : levels) {
      CheckOutcome c;
      c.check = static_cast<int>(k);
      if (!evaluateCheck(results, check, claim.forEach, level, c, error)) return false;
      outcomes.push_back(c.outcome);
      out.checks.push_back(std::move(c));
    }
  }
  out.outcome = combineOutcomes(outcomes, claim.combineAll);
  return true;
}

std::string formatNumber(double x) {
  if (std::isnan(x)) return "–";
  if (std::isinf(x)) return x > 0 ? "∞" : "-∞";
  double a = std::fabs(x);
  const char* f = a < 1.0 ? "%.3f" : a < 10.0 ? "%.2f" : a < 100.0 ? "%.1f" : "%.0f";
  char buf[64];
  std::snprintf(buf, sizeof buf, f, x);
  return buf;
}

std::string formatEstimate(const stats::Estimate& e) {
  if (!e.defined) return "– (" + e.why + ")";
  return std::string(stats::boundPrefix(e.bound)) + formatNumber(e.value) + " [" +
         formatNumber(e.lo) + ", " + formatNumber(e.hi) + "]";
}

}  // namespace lab::experiment
