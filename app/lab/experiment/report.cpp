#include "app/lab/experiment/report.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>

#include "app/lab/experiment/figures.h"
#include "app/lab/experiment/placeholders.h"
#include "engine/io/atomic_file.h"

namespace fs = std::filesystem;

namespace lab::experiment {
namespace {

struct Column {
  const char* measure;
  const char* title;
};

// The columns of a group's table by kind (docs/experiments.md, measures.json).
std::vector<Column> columnsOf(CellKind kind) {
  switch (kind) {
    case CellKind::kTrain:
      return {{"final_success", "final success"},
              {"final_collisions", "collisions"},
              {"episodes_to_80_sustained", "episodes to 80 % sustained"},
              {"mean_success", "mean success"},
              {"final_path_ratio", "path ratio"},
              {"distinct_observations", "distinct observations"}};
    case CellKind::kEval:
      return {{"final_success", "success"},
              {"final_collisions", "collisions"},
              {"final_path_ratio", "path ratio"},
              {"final_steps", "steps"}};
    case CellKind::kAgreement:
      return {{"rlpr_equal", "poses with all 13 bits equal"}, {"poses", "poses"}};
    case CellKind::kCensus:
      return {{"poses", "poses"},
              {"distinct", "distinct observations"},
              {"poses_per_observation", "poses per observation"},
              {"distinct_task", "distinct task parts"},
              {"distinct_structure", "distinct structure parts"}};
  }
  return {};
}

// "label · label" of a condition's levels ("all" for a group without axes).
std::string conditionLabel(const Spec& spec, const Condition& c) {
  const Group* g = findGroup(spec, c.group);
  std::string s;
  for (size_t i = 0; i < c.levels.size(); ++i)
    s += (i ? " · " : "") + levelLabel(g->axes[i], c.levels[i]);
  return s.empty() ? "all" : s;
}

// "group, axis=level, …" of a selector, the spanned axes named as such.
std::string selectorText(const Spec& spec, const Selector& s, const std::string& axis,
                         const std::string& level) {
  std::string t = s.group;
  for (const auto& [a, l] : s.levels) t += ", " + a + " = " + l;
  if (!axis.empty() && !s.levels.count(axis)) t += ", " + level + " " + axis;
  const Group* g = findGroup(spec, s.group);
  std::string spans;
  if (g)
    for (const Axis& a : g->axes)
      if (!s.levels.count(a.name) && a.name != axis) spans += (spans.empty() ? "" : ", ") + a.name;
  if (!spans.empty()) t += " (pooled over every " + spans + ")";
  return t;
}

// One table cell: IQM [95 % CI] with the values used, censored and (path ratio) the
// successful episodes behind it.
std::string tableCell(const Condition& c, const stats::Stratum& values,
                      const std::string& measure) {
  stats::Estimate e = stats::estimateIqm({values}, kVerdictBootstrap);
  if (!e.defined) return "–";
  std::string s = formatEstimate(e);
  int done = static_cast<int>(c.seeds.size()) - c.missing();
  if (e.a.used < done) s += " (n = " + std::to_string(e.a.used) + ")";
  if (e.a.censored > 0) {
    double budget = -1.0;
    bool same = true;
    for (const stats::Value& v : values)
      if (v.censored()) {
        same = same && (budget < 0.0 || budget == v.x);
        budget = v.x;
      }
    s += "; " + std::to_string(e.a.censored) + " of " + std::to_string(e.a.used) +
         (same ? " > " + formatNumber(budget) : " censored");
  }
  if (measure == "final_path_ratio") {
    double episodes = 0.0;
    for (const SeedResult& r : c.seeds) {
      auto pr = r.measures.find("final_path_ratio");
      auto n = r.measures.find("final_successes");
      if (r.done && pr != r.measures.end() && pr->second.used() && n != r.measures.end())
        episodes += n->second.x;
    }
    s += " (" + std::to_string(std::lround(episodes)) + " episodes)";
  }
  return s;
}

}  // namespace

std::string formatDuration(double seconds) {
  char buf[64];
  if (seconds < 10.0)
    std::snprintf(buf, sizeof buf, "%.1f s", seconds);
  else if (seconds < 120.0)
    std::snprintf(buf, sizeof buf, "%.0f s", seconds);
  else if (seconds < 7200.0)
    std::snprintf(buf, sizeof buf, "%.1f min", seconds / 60.0);
  else
    std::snprintf(buf, sizeof buf, "%.2f h", seconds / 3600.0);
  return buf;
}

namespace {

const char* kindTitle(CellKind k) {
  switch (k) {
    case CellKind::kTrain:
      return "training";
    case CellKind::kEval:
      return "evaluation";
    case CellKind::kAgreement:
      return "RLPR agreement";
    case CellKind::kCensus:
      return "observation census";
  }
  return "";
}

// What a check computes, in words.
std::string checkText(const Spec& spec, const Check& k, const std::string& axis) {
  std::string a = selectorText(spec, k.a, axis, "the same");
  std::string b = selectorText(spec, k.b, axis, "the same");
  std::string s;
  switch (k.statistic) {
    case Statistic::kIqm:
      s = "IQM of " + k.measure + " over " + a;
      break;
    case Statistic::kIqmDifference:
      s = "IQM(a) − IQM(b) of " + k.measure + ", a = " + a + ", b = " + b;
      break;
    case Statistic::kIqmRatio:
      s = "IQM(a) / IQM(b) of " + k.measure + ", a = " + a + ", b = " + b;
      break;
    case Statistic::kProbabilityOfImprovement:
      s = "P(a better than b) on " + k.measure + " (" + (k.lowerIsBetter ? "lower" : "higher") +
          " is better), a = " + a + ", b = " + b;
      break;
  }
  return s + "; holds if the interval's " + ruleText(k.holdsIf) + ", does not hold if its " +
         ruleText(k.failsIf);
}

}  // namespace

bool groupTable(const ExperimentResults& results, const Group& group, std::string& out,
                std::string& error) {
  std::vector<Column> cols = columnsOf(group.kind);
  out = "| condition | seeds |";
  std::string rule = "|---|---|";
  for (const Column& c : cols) out += std::string(" ") + c.title + " |", rule += "---|";
  out += "\n" + rule + "\n";
  for (const Condition& c : results.conditions) {
    if (c.group != group.name) continue;
    int done = static_cast<int>(c.seeds.size()) - c.missing();
    out += "| " + conditionLabel(results.spec, c) + " | " + std::to_string(done);
    if (c.missing() > 0) out += " of " + std::to_string(c.seeds.size());
    out += " |";
    for (const Column& col : cols) {
      stats::Sample s;
      if (!sampleOf(results, {&c}, col.measure, s, error)) return false;
      out += " " + tableCell(c, s[0], col.measure) + " |";
    }
    out += "\n";
  }
  if (group.kind == CellKind::kAgreement) {
    // The share of poses per bit, IQM over seeds.
    out += "\nShare of poses on which each RLPR bit agrees (IQM over seeds):\n\n| condition |";
    std::string r = "|---|";
    for (int b = 1; b <= 13; ++b) out += " " + std::to_string(b) + " |", r += "---|";
    out += "\n" + r + "\n";
    for (const Condition& c : results.conditions) {
      if (c.group != group.name) continue;
      out += "| " + conditionLabel(results.spec, c) + " |";
      for (int b = 1; b <= 13; ++b) {
        stats::Sample s;
        if (!sampleOf(results, {&c}, "rlpr_bit_" + std::to_string(b), s, error)) return false;
        stats::IqmValue v = stats::iqm(s);
        out += " " + (v.n ? formatNumber(v.value) : std::string("–")) + " |";
      }
      out += "\n";
    }
  }
  return true;
}

bool claimSection(const ExperimentResults& results, const Claim& claim, std::string& out,
                  Verdict& verdict, std::string& error) {
  ClaimOutcome co;
  if (!decideClaim(results, claim, co, error)) return false;
  out = "### " + claim.name + "\n\n> " + claim.text + "\n\n";
  // The combination rule in words (docs/experiments.md, How a verdict is decided).
  std::string each = claim.forEach.empty() ? "" : " for every " + claim.forEach;
  std::string some = claim.forEach.empty() ? "" : " for some " + claim.forEach;
  out += claim.combineAll ? "Rule: the claim holds if every check holds" + each +
                                "; it does not hold if any check fails" + some + ".\n\n"
                          : "Rule: the claim holds if some check holds" + some +
                                "; it does not hold if every check fails" + each + ".\n\n";
  for (size_t k = 0; k < claim.checks.size(); ++k)
    out += std::to_string(k + 1) + ". " + checkText(results.spec, claim.checks[k], claim.forEach) +
           ".\n";
  std::string axis = claim.forEach.empty() ? "" : claim.forEach + " | ";
  out += "\n| check | " + axis + "statistic [95 % CI] | values (a, b) | outcome |\n|---|" +
         (claim.forEach.empty() ? "" : "---|") + "---|---|---|\n";
  std::vector<std::string> decisive;
  for (const CheckOutcome& c : co.checks) {
    const Check& k = claim.checks[static_cast<size_t>(c.check)];
    std::string n = std::to_string(c.estimate.a.used);
    if (k.statistic != Statistic::kIqm) n += ", " + std::to_string(c.estimate.b.used);
    std::string stat = formatEstimate(c.estimate);
    if (c.estimate.undecided > 0)
      stat += " (" + std::to_string(c.estimate.undecided) + " of " +
              std::to_string(c.estimate.pairs) + " pairs undecided)";
    out += "| " + std::to_string(c.check + 1) + " | " +
           (claim.forEach.empty() ? "" : c.level + " | ") + stat + " | " + n + " | " +
           outcomeText(c.outcome) + " (" + c.reason + ") |\n";
    // The line names the checks that decided: all when it holds, else those that did not hold.
    if (co.outcome == Outcome::kHolds || c.outcome != Outcome::kHolds) {
      std::string where = "check " + std::to_string(c.check + 1);
      if (!c.level.empty()) where += " " + c.level;
      decisive.push_back(where + ": " + stat + ", " + c.reason);
    }
  }
  verdict.claim = claim.name;
  verdict.outcome = co.outcome;
  verdict.line = claim.name + ": " + outcomeText(co.outcome);
  if (!decisive.empty()) {
    verdict.line += " (";
    for (size_t i = 0; i < decisive.size(); ++i) verdict.line += (i ? "; " : "") + decisive[i];
    verdict.line += ")";
  }
  out += "\n" + verdict.line + "\n";
  return true;
}

namespace {

// The table of the run (program, seeds, cells, CPU and wall time, the command that reproduces
// it), and a warning if cells are missing.
std::string runTable(const ExperimentResults& results, const RunInfo& info) {
  std::string md = "| | |\n|---|---|\n";
  md += "| program | rlpr-lab " + info.programVersion + " |\n";
  md += "| seeds | 1 … " + std::to_string(info.seeds) +
        (info.quick ? " (quick: a smoke test, not evidence)" : "") + " |\n";
  md += "| cells | " + std::to_string(results.cellsDone) + " of " +
        std::to_string(results.cellsTotal) + " done |\n";
  md += "| CPU time | " + formatDuration(results.cpuSeconds) + " (sum over the cells) |\n";
  md += "| wall time | " + (results.wallSeconds > 0.0 ? formatDuration(results.wallSeconds) : "–") +
        " (first cell started to last cell finished) |\n";
  md += "| reproduce | `" + info.command + "` |\n\n";
  if (results.cellsDone < results.cellsTotal)
    md += "**Incomplete:** " + std::to_string(results.cellsTotal - results.cellsDone) +
          " cells missing; claims on incomplete conditions are inconclusive.\n\n";
  return md;
}

// Every claim decided: its section appended to `claims`, its outcome by name and its verdict.
bool decideClaims(const ExperimentResults& results, std::string& claims,
                  std::map<std::string, Outcome>& outcomes, std::vector<Verdict>& verdicts,
                  std::string& error) {
  for (const Claim& c : results.spec.claims) {
    std::string section;
    Verdict v;
    if (!claimSection(results, c, section, v, error)) return false;
    claims += section + "\n";
    outcomes[v.claim] = v.outcome;
    verdicts.push_back(v);
  }
  return true;
}

// The verdicts as a list ("" without claims).
std::string verdictList(const std::vector<Verdict>& verdicts) {
  if (verdicts.empty()) return {};
  std::string md = "## Verdicts\n\n";
  for (const Verdict& v : verdicts) md += "- `" + v.claim + ": " + outcomeText(v.outcome) + "`\n";
  return md + "\n";
}

// The results: what a value is, then one table per group.
bool resultsSection(const ExperimentResults& results, std::string& md, std::string& error) {
  md +=
      "## Results\n\nEach value is the interquartile mean over seeds with its 95 % bootstrap "
      "interval (docs/experiments.md, Statistics); `≥` marks a lower bound from censored "
      "values, \"k of n > B\" counts seeds that did not reach the event within the budget B.\n\n";
  for (const Group& g : results.spec.groups) {
    std::string table;
    if (!groupTable(results, g, table, error)) return false;
    md += "### " + g.name + " (" + kindTitle(g.kind) + ")\n\n" + table + "\n";
  }
  return true;
}

// The discussion paragraphs with their placeholders filled (none: nothing).
bool discussionSection(const ExperimentResults& results,
                       const std::map<std::string, Outcome>& outcomes, std::string& md,
                       std::string& error) {
  const Spec& spec = results.spec;
  if (spec.discussion.empty()) return true;
  md += "## Discussion\n\n";
  for (size_t i = 0; i < spec.discussion.size(); ++i) {
    std::string text;
    if (!fillPlaceholders(results, outcomes, spec.discussion[i],
                          spec.source + ": discussion[" + std::to_string(i) + "]", text, error))
      return false;
    md += text + "\n\n";
  }
  return true;
}

}  // namespace

bool composeReport(const ExperimentResults& results, const RunInfo& info,
                   const std::vector<FigureFile>& figures, ExperimentReport& out,
                   std::string& error) {
  const Spec& spec = results.spec;
  out = ExperimentReport{};
  out.name = spec.name;
  out.title = spec.title;
  out.book = spec.book;
  out.figures = figures;
  std::string& md = out.markdown;
  md = "# " + spec.name + ": " + spec.title + "\n\n";
  md += "Claim (book " + spec.book + "): " + spec.claim + "\n\n";
  md += runTable(results, info);
  // Claims first: the verdicts go to the top, the discussion may name them.
  std::string claims;
  std::map<std::string, Outcome> outcomes;
  if (!decideClaims(results, claims, outcomes, out.verdicts, error)) return false;
  md += verdictList(out.verdicts);
  if (!resultsSection(results, md, error)) return false;
  if (!figures.empty()) {
    md += "## Figures\n\n";
    for (const FigureFile& f : figures) md += "![" + f.name + "](" + f.path + ")\n\n";
  }
  if (!claims.empty()) md += "## Claims\n\n" + claims;
  return discussionSection(results, outcomes, md, error);
}

bool writeExperimentReport(const ExperimentResults& results, const RunInfo& info,
                           const ReportOptions& options, const std::string& outDir,
                           ExperimentReport& out, std::string& error) {
  std::error_code ec;
  fs::create_directories(outDir, ec);
  if (ec) {
    error = outDir + ": cannot create folder (" + ec.message() + ")";
    return false;
  }
  std::vector<FigureFile> figures;
  if (options.figures &&
      !renderFigures(results, options.panelWidth, options.panelHeight, outDir, figures, error))
    return false;
  if (!composeReport(results, info, figures, out, error)) return false;
  out.dir = outDir;
  return engine::writeFileAtomic((fs::path(outDir) / "report.md").string(), out.markdown, error);
}

}  // namespace lab::experiment
