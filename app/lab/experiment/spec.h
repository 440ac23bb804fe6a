// Experiments (docs/experiments.md): the parsed experiment file and its cells, fully resolved.
// The file is read by parseSpec (strict, errors name the file and JSON path); expandCells turns
// it into cells, each keyed by the hash of its resolved definition.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "app/lab/config.h"

namespace lab::experiment {

/// One configuration assignment "path = value" as written in the file.
struct Assignment {
  std::string path;   ///< configuration field path, e.g. "agent.alpha"
  std::string value;  ///< the value as JSON text ("0.2", "\"metric\"", "true"), as --set takes it
  std::string
      where;  ///< JSON path in the experiment file, for errors ("groups[0].set.agent.alpha")
};

enum class CellKind { kTrain, kEval, kAgreement, kCensus };
enum class Reuse { kNone, kSitsa, kTstc, kApsst, kTable };
enum class EvalPolicy { kGreedy, kStructureApsst, kStructureTstc, kUntrained };

/// One level of an axis: a name, an optional label and x value, and its assignments.
struct Level {
  std::string name;
  std::string label;            ///< for tables and legends (default: name)
  std::optional<double> value;  ///< x coordinate in `level` figures (e.g. a noise level)
  std::vector<Assignment> set;
  std::optional<EvalPolicy> policy;  ///< eval groups: this level's policy (over the group's)
};

/// One axis of a group; the group's conditions are the Cartesian product of its axes.
struct Axis {
  std::string name;
  std::vector<Level> levels;
};

/// A group of cells of one kind.
struct Group {
  std::string name;
  CellKind kind = CellKind::kTrain;
  std::vector<Axis> axes;
  std::vector<Assignment> set;
  std::string from;  ///< group whose cell (same seed, same levels on shared axes) this one reads
  /// Levels of the source's axes fixed by a from selector ({"group": G, AXIS: LEVEL}); the
  /// source's other axes are matched on this group's levels.
  std::map<std::string, std::string> fromLevels;
  Reuse reuse = Reuse::kNone;               ///< train with from
  EvalPolicy policy = EvalPolicy::kGreedy;  ///< eval (a level's policy overrides it)
  double cell = 0.25;                       ///< agreement / census: grid spacing, metres
  int headings = 12;                        ///< agreement / census: headings per cell
  int seeds = 0;  ///< at most this many seeds (0: the experiment's); never more than its source
  /// The group's part of --quick: grid spacing and headings (agreement / census), assignments
  /// applied after the experiment's quick assignments.
  std::optional<double> quickCell;
  std::optional<int> quickHeadings;
  std::vector<Assignment> quickSet;
};

/// The --quick block: fewer seeds, scaled budgets, last assignments.
struct QuickSpec {
  int seeds = 3;
  double episodesScale = 1.0;  ///< multiplies episodes and eval.every (rounded, >= 1)
  std::vector<Assignment> set;
};

/// Names a set of conditions: a group and some of its axes' levels; other axes are spanned.
struct Selector {
  std::string group;
  std::map<std::string, std::string> levels;  ///< axis -> level
};

enum class Statistic { kIqm, kIqmDifference, kIqmRatio, kProbabilityOfImprovement };

/// "lower_above x" (interval's lower end > x) or "upper_below x" (upper end < x).
struct Rule {
  enum class Kind { kLowerAbove, kUpperBelow };
  Kind kind = Kind::kLowerAbove;
  double x = 0.0;
};

/// One check of a claim: a statistic with its 95 % interval against two rules.
struct Check {
  Statistic statistic = Statistic::kIqm;
  std::string measure;        ///< a measures.json name
  bool lowerIsBetter = true;  ///< probability_of_improvement: which direction is better
  Selector a, b;              ///< b unused by kIqm
  Rule holdsIf, failsIf;
  std::string where;  ///< JSON path, for messages
};

/// A claim of the book, decided by its checks.
struct Claim {
  std::string name;  ///< e.g. "claim1"
  std::string text;
  std::string forEach;     ///< axis: evaluate every check once per level (empty: once)
  bool combineAll = true;  ///< all: holds iff every check holds; any: iff one holds
  std::vector<Check> checks;
};

/// A figure of the report (docs/experiments.md, Figures).
struct Figure {
  std::string name;
  std::string kind;  ///< curve | level | bars
  std::string group;
  std::string panels;   ///< curve: axis giving one panel per level (optional)
  std::string series;   ///< axis giving one line / bar per level (optional for level)
  std::string x;        ///< level: axis whose levels have values
  std::string metric;   ///< curve: success | collision | steps | path_ratio
  std::string measure;  ///< level, bars: a measures.json name
  /// level: further groups drawn in the same plot after `group`'s series (their `series` axis
  /// levels, or one series named by the group), each with `x`'s levels and values
  std::vector<std::string> with;
};

/// A parsed experiment file.
struct Spec {
  std::string source;  ///< the file path as given
  std::string text;    ///< the file's bytes (its hash identifies the experiment)
  std::string name, title, claim, book;
  int seeds = 10;
  std::vector<Assignment> set;
  QuickSpec quick;
  std::vector<Group> groups;
  std::vector<Figure> figures;
  std::vector<Claim> claims;
  std::vector<std::string> discussion;
};

/// Reads an experiment file's text; false with "SOURCE: JSON.PATH: what is wrong" otherwise.
bool parseSpec(const std::string& text, const std::string& source, Spec& out, std::string& error);

/// One unit of work, fully resolved.
struct Cell {
  std::string key;         ///< hex hash of the resolved definition (kind, config, from, params)
  std::string experiment;  ///< Spec::name
  std::string group;
  std::vector<std::pair<std::string, std::string>> levels;  ///< axis -> level, axis order
  uint64_t seed = 1;
  CellKind kind = CellKind::kTrain;
  Reuse reuse = Reuse::kNone;
  EvalPolicy policy = EvalPolicy::kGreedy;
  TrainConfig config;   ///< resolved: defaults < set < group set < levels < quick
  std::string fromKey;  ///< key of the cell it reads (empty: none)
  double cell = 0.25;   ///< agreement / census
  int headings = 12;
  int stage = 0;  ///< 0 without from, else the source's stage + 1
};

/// The cells of `spec` for seeds 1..seeds (seeds <= 0: the file's, or with quick the quick
/// block's), with quick's scaling and assignments; in group order, then condition (the last axis
/// fastest), then seed. Two conditions with the same definition give the same key (one cell).
/// False with a message naming the file and the JSON path of the assignment at fault (a value
/// the configuration refuses, a map that does not load, a repr that differs from the source's).
bool expandCells(const Spec& spec, int seeds, bool quick, std::vector<Cell>& cells,
                 std::string& error);

/// Names used in files and cells.json.
const char* kindName(CellKind k);
const char* reuseName(Reuse r);
const char* policyName(EvalPolicy p);

/// The measures.json names a cell of `kind` writes (docs/experiments.md, measures.json).
std::vector<std::string> measureNames(CellKind kind);

/// The canonical JSON (sorted keys, no spaces) of what defines a cell: kind, reuse (train),
/// policy (eval), params (agreement, census), the resolved configuration and the source's key.
/// Its hash is the cell's key; a cell folder keeps it as cell.json.
std::string cellDefinitionJson(const Cell& cell);

/// 64-bit FNV-1a of `bytes` as 16 lower-case hex digits (cell keys, experiment file hashes).
std::string fnv1aHex(const std::string& bytes);

/// Whether two experiment file texts are the same JSON apart from their `discussion`, the one
/// part that computes nothing (so a folder may be resumed and reported with a newer one).
bool differOnlyInDiscussion(const std::string& a, const std::string& b);

/// "group/level/level" of a cell, the condition's name in messages and reports.
std::string conditionName(const Cell& cell);

}  // namespace lab::experiment
