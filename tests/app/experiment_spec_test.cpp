// The experiment file reader and the cell expansion (docs/experiments.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "app/lab/experiment/cell_index.h"
#include "app/lab/experiment/spec.h"
#include "app/lab/sha256.h"
#include "engine/io/atomic_file.h"

namespace {

namespace ex = lab::experiment;
using nlohmann::ordered_json;

// A small valid experiment: two methods trained on the small room, evaluated with two noise
// levels, a census, a figure and a claim.
ordered_json baseSpec() {
  return ordered_json::parse(R"({
    "format": "rlpr-experiment", "version": 1, "name": "t", "title": "T",
    "seeds": 2,
    "set": {"map": "tests/app/data/small_room.json", "episodes": 40, "eval.every": 20,
            "eval.starts": 5},
    "quick": {"seeds": 1, "episodes_scale": 0.5, "set": {"eval.starts": 3}},
    "groups": [
      {"name": "learn", "set": {"agent.alpha": 0.2},
       "axes": [{"name": "method", "levels": [
         {"name": "tstc", "label": "TSTC", "set": {"method": "tstc"}},
         {"name": "plain", "set": {"method": "plain", "agent.alpha": 0.3}}]}]},
      {"name": "noisy", "kind": "eval", "from": "learn", "set": {"agent.alpha": 0.2},
       "axes": [
         {"name": "method", "levels": [{"name": "tstc"}, {"name": "plain"}]},
         {"name": "noise", "levels": [{"name": "none", "value": 0},
                                      {"name": "some", "value": 0.3,
                                       "set": {"motion.zeta": 0.3}}]}]},
      {"name": "count", "kind": "census", "cell": 0.5, "headings": 4}
    ],
    "figures": [
      {"name": "curves", "kind": "curve", "group": "learn", "series": "method",
       "metric": "success"},
      {"name": "robust", "kind": "level", "group": "noisy", "x": "noise", "series": "method",
       "measure": "final_success"}
    ],
    "claims": [
      {"name": "c1", "text": "TSTC is faster", "checks": [
        {"statistic": "probability_of_improvement", "measure": "episodes_to_80",
         "better": "lower", "a": {"group": "learn", "method": "tstc"},
         "b": {"group": "learn", "method": "plain"},
         "holds_if": {"lower_above": 0.5}, "fails_if": {"upper_below": 0.5}}]}
    ],
    "discussion": ["text"]
  })");
}

std::string parseError(const ordered_json& j) {
  ex::Spec s;
  std::string error;
  EXPECT_FALSE(ex::parseSpec(j.dump(), "x.json", s, error));
  return error;
}

TEST(ExperimentSpec, ReadsTheBaseSpec) {
  ex::Spec s;
  std::string error;
  ASSERT_TRUE(ex::parseSpec(baseSpec().dump(), "x.json", s, error)) << error;
  EXPECT_EQ(s.name, "t");
  ASSERT_EQ(s.groups.size(), 3u);
  EXPECT_EQ(s.groups[1].kind, ex::CellKind::kEval);
  EXPECT_EQ(s.groups[1].from, "learn");
  EXPECT_EQ(s.groups[0].axes[0].levels[0].label, "TSTC");
  EXPECT_EQ(s.groups[0].axes[0].levels[1].label, "plain");
  EXPECT_EQ(s.groups[1].axes[1].levels[1].value, 0.3);
  EXPECT_DOUBLE_EQ(s.groups[2].cell, 0.5);
  EXPECT_EQ(s.groups[2].headings, 4);
  EXPECT_DOUBLE_EQ(s.quick.episodesScale, 0.5);
  ASSERT_EQ(s.claims.size(), 1u);
  EXPECT_EQ(s.claims[0].checks[0].statistic, ex::Statistic::kProbabilityOfImprovement);
  EXPECT_TRUE(s.claims[0].checks[0].lowerIsBetter);
  EXPECT_EQ(s.claims[0].checks[0].a.levels.at("method"), "tstc");
  EXPECT_EQ(s.figures[1].x, "noise");
}

TEST(ExperimentSpec, ALevelFigureDrawsFurtherGroupsWithItsLevels) {
  ordered_json j = baseSpec();
  ordered_json other = j["groups"][1];
  other["name"] = "noisy2";
  j["groups"].push_back(other);
  j["figures"][1]["with"] = {"noisy2"};
  ex::Spec s;
  std::string error;
  ASSERT_TRUE(ex::parseSpec(j.dump(), "x.json", s, error)) << error;
  EXPECT_EQ(s.figures[1].with, (std::vector<std::string>{"noisy2"}));
  EXPECT_TRUE(s.figures[0].with.empty());
}

struct BadSpec {
  const char* name;
  std::function<void(ordered_json&)> edit;
  const char* message;
};

std::ostream& operator<<(std::ostream& os, const BadSpec& b) { return os << b.name; }

class ExperimentSpecErrors : public ::testing::TestWithParam<BadSpec> {};

TEST_P(ExperimentSpecErrors, NameTheFileAndJsonPath) {
  ordered_json j = baseSpec();
  GetParam().edit(j);
  EXPECT_EQ(parseError(j), GetParam().message);
}

INSTANTIATE_TEST_SUITE_P(
    All, ExperimentSpecErrors,
    ::testing::Values(
        BadSpec{"unknown_top_key", [](ordered_json& j) { j["seed"] = 3; },
                "x.json: seed: unknown key (allowed: format, version, name, title, claim, book, "
                "seeds, set, quick, groups, figures, claims, discussion)"},
        BadSpec{"wrong_format", [](ordered_json& j) { j["format"] = "rlpr-map"; },
                "x.json: format: 'rlpr-map' is not rlpr-experiment"},
        BadSpec{"bad_name", [](ordered_json& j) { j["name"] = "Claim 1"; },
                "x.json: name: 'Claim 1' is not a name (lower-case letters, digits, - and _)"},
        BadSpec{"bad_level_name", [](ordered_json& j) {
                  j["groups"][0]["axes"][0]["levels"][0]["name"] = "TSTC 1";
                },
                "x.json: groups[0].axes[0].levels[0].name: 'TSTC 1' is not a level name "
                "(lower-case letters, digits, ., - and _)"},
        BadSpec{"seeds_type", [](ordered_json& j) { j["seeds"] = "ten"; },
                "x.json: seeds: expected an integer"},
        BadSpec{"unknown_group_key", [](ordered_json& j) { j["groups"][0]["reuses"] = "x"; },
                "x.json: groups[0].reuses: unknown key (allowed: name, kind, axes, set, from, "
                "reuse, policy, cell, headings, seeds, quick)"},
        BadSpec{"unknown_level_key", [](ordered_json& j) {
                  j["groups"][0]["axes"][0]["levels"][0]["sett"] = ordered_json::object();
                },
                "x.json: groups[0].axes[0].levels[0].sett: unknown key (allowed: name, label, "
                "value, policy, set)"},
        BadSpec{"unknown_quick_key", [](ordered_json& j) { j["quick"]["scale"] = 2; },
                "x.json: quick.scale: unknown key (allowed: seeds, episodes_scale, set)"},
        BadSpec{"bad_kind", [](ordered_json& j) { j["groups"][0]["kind"] = "learn"; },
                "x.json: groups[0].kind: 'learn' is not one of train, eval, agreement, census"},
        BadSpec{"axes_not_array", [](ordered_json& j) { j["groups"][0]["axes"] = 1; },
                "x.json: groups[0].axes: expected an array"},
        BadSpec{"empty_levels", [](ordered_json& j) {
                  j["groups"][0]["axes"][0]["levels"] = ordered_json::array();
                },
                "x.json: groups[0].axes[0].levels: an axis needs at least one level"},
        BadSpec{"level_twice", [](ordered_json& j) {
                  j["groups"][0]["axes"][0]["levels"][1]["name"] = "tstc";
                },
                "x.json: groups[0].axes[0].levels[1].name: level \"tstc\" is named twice on "
                "axis method"},
        BadSpec{"axis_twice", [](ordered_json& j) {
                  j["groups"][1]["axes"][1]["name"] = "method";
                },
                "x.json: groups[1].axes[1].name: axis \"method\" is named twice in group noisy"},
        BadSpec{"group_twice", [](ordered_json& j) { j["groups"][2]["name"] = "learn"; },
                "x.json: groups[2].name: group \"learn\" is named twice"},
        BadSpec{"axis_named_group", [](ordered_json& j) {
                  j["groups"][2]["axes"] = {{{"name", "group"}, {"levels", {{{"name", "a"}}}}}};
                },
                "x.json: groups[2].axes[0].name: 'group' is reserved (selectors use it for the "
                "group)"},
        BadSpec{"assignment_unknown_field", [](ordered_json& j) {
                  j["groups"][0]["set"]["agent.alfa"] = 0.2;
                },
                "x.json: groups[0].set.agent.alfa: no configuration field 'agent.alfa' (see "
                "--help-config for the list)"},
        BadSpec{"assignment_out_of_range", [](ordered_json& j) {
                  j["groups"][0]["axes"][0]["levels"][1]["set"]["agent.alpha"] = 1.5;
                },
                "x.json: groups[0].axes[0].levels[1].set.agent.alpha: 1.5 is outside [1e-09, 1]"},
        BadSpec{"assignment_bad_choice", [](ordered_json& j) { j["set"]["repr"] = "coords"; },
                "x.json: set.repr: 'coords' is not one of le-rlpr, rlpr, task-space, "
                "point-landmarks, metric"},
        BadSpec{"assignment_wrong_type", [](ordered_json& j) { j["set"]["episodes"] = "many"; },
                "x.json: set.episodes: expected an integer"},
        BadSpec{"assignment_object", [](ordered_json& j) {
                  j["set"]["agent"] = {{"alpha", 0.1}};
                },
                "x.json: set.agent: expected a number, string or boolean (assignments are "
                "\"path\": value)"},
        BadSpec{"assignment_seed", [](ordered_json& j) { j["quick"]["set"]["seed"] = 4; },
                "x.json: quick.set.seed: the seed is set per cell (seeds 1 ... N), not by an "
                "assignment"},
        BadSpec{"from_no_group", [](ordered_json& j) { j["groups"][1]["from"] = "lern"; },
                "x.json: groups[1].from: no group \"lern\" (groups: learn, noisy, count)"},
        BadSpec{"from_census", [](ordered_json& j) { j["groups"][1]["from"] = "count"; },
                "x.json: groups[1].from: group count is a census group; from names a train group "
                "(its agents)"},
        BadSpec{"from_cycle", [](ordered_json& j) {
                  j["groups"][0]["from"] = "again";
                  j["groups"][0]["reuse"] = "table";
                  j["groups"].push_back(ordered_json::parse(
                      R"({"name": "again", "from": "learn", "reuse": "table",
                          "axes": [{"name": "method", "levels": [{"name": "tstc"}]}]})"));
                },
                "x.json: groups[0].from: from makes a cycle (learn -> again -> ... -> learn)"},
        BadSpec{"from_self", [](ordered_json& j) {
                  j["groups"][0]["from"] = "learn";
                  j["groups"][0]["reuse"] = "table";
                },
                "x.json: groups[0].from: from makes a cycle (learn -> learn -> ... -> learn)"},
        BadSpec{"from_missing_axis", [](ordered_json& j) { j["groups"][1]["axes"].erase(0); },
                "x.json: groups[1].from: group learn has axis method that noisy lacks, so the "
                "source cell is not unique (add axis method to noisy)"},
        BadSpec{"from_level_unknown", [](ordered_json& j) {
                  j["groups"][1]["axes"][0]["levels"][1]["name"] = "metric";
                },
                "x.json: groups[1].axes[0].levels[1].name: no level \"metric\" on axis method of "
                "group learn (from; levels: tstc, plain)"},
        BadSpec{"reuse_on_eval", [](ordered_json& j) { j["groups"][1]["reuse"] = "tstc"; },
                "x.json: groups[1].reuse: only a train group with from reuses a source (this is "
                "an eval group)"},
        BadSpec{"reuse_without_from", [](ordered_json& j) { j["groups"][0]["reuse"] = "sitsa"; },
                "x.json: groups[0].reuse: only a train group with from reuses a source (this is "
                "a train group without from)"},
        BadSpec{"reuse_unknown", [](ordered_json& j) { j["groups"][0]["reuse"] = "copy"; },
                "x.json: groups[0].reuse: 'copy' is not one of sitsa, tstc, apsst, table"},
        BadSpec{"train_from_without_reuse", [](ordered_json& j) {
                  j["groups"][1]["kind"] = "train";
                },
                "x.json: groups[1].from: a train group with from needs reuse (sitsa, tstc, "
                "apsst, table)"},
        BadSpec{"policy_on_train", [](ordered_json& j) { j["groups"][0]["policy"] = "greedy"; },
                "x.json: groups[0].policy: only an eval group has a policy (this is a train "
                "group)"},
        BadSpec{"eval_without_from", [](ordered_json& j) { j["groups"][1].erase("from"); },
                "x.json: groups[1]: an eval group needs from (the trained group it evaluates), "
                "unless its policy is untrained"},
        BadSpec{"cell_on_train", [](ordered_json& j) { j["groups"][0]["cell"] = 0.5; },
                "x.json: groups[0].cell: only agreement and census groups have cell (this is a "
                "train group)"},
        BadSpec{"bad_cell", [](ordered_json& j) { j["groups"][2]["cell"] = 0; },
                "x.json: groups[2].cell: the grid spacing must be > 0 m"},
        BadSpec{"bad_headings", [](ordered_json& j) { j["groups"][2]["headings"] = 0; },
                "x.json: groups[2].headings: 0 is outside [1, 3600]"},
        BadSpec{"group_quick_unknown", [](ordered_json& j) {
                  j["groups"][2]["quick"] = {{"seeds", 1}};
                },
                "x.json: groups[2].quick.seeds: unknown key (allowed: cell, headings, set)"},
        BadSpec{"group_quick_cell_on_eval", [](ordered_json& j) {
                  j["groups"][1]["quick"] = {{"cell", 1.0}};
                },
                "x.json: groups[1].quick.cell: only agreement and census groups have cell (this "
                "is an eval group)"},
        BadSpec{"group_quick_bad_assignment", [](ordered_json& j) {
                  j["groups"][0]["quick"] = {{"set", {{"episodes", -1}}}};
                },
                "x.json: groups[0].quick.set.episodes: -1 is outside [0, 100000000]"},
        BadSpec{"group_seeds_type", [](ordered_json& j) { j["groups"][2]["seeds"] = 1.5; },
                "x.json: groups[2].seeds: expected an integer"},
        BadSpec{"group_more_seeds_than_source", [](ordered_json& j) {
                  j["groups"][0]["seeds"] = 2;
                  j["groups"][1]["seeds"] = 3;
                },
                "x.json: groups[1].seeds: group learn has 2 seeds, fewer than noisy's 3"},
        BadSpec{"group_all_seeds_from_fewer", [](ordered_json& j) { j["groups"][0]["seeds"] = 2; },
                "x.json: groups[1].from: group learn has 2 seeds, fewer than noisy (the "
                "experiment's; give it seeds too)"},
        BadSpec{"from_selector_no_axis", [](ordered_json& j) {
                  j["groups"][1]["from"] = {{"group", "learn"}, {"map", "office"}};
                },
                "x.json: groups[1].from.map: no axis \"map\" in group learn (axes: method)"},
        BadSpec{"from_selector_no_level", [](ordered_json& j) {
                  j["groups"][1]["from"] = {{"group", "learn"}, {"method", "metric"}};
                },
                "x.json: groups[1].from.method: no level \"metric\" on axis method of group "
                "learn (levels: tstc, plain)"},
        BadSpec{"from_selector_without_group", [](ordered_json& j) {
                  j["groups"][1]["from"] = {{"method", "tstc"}};
                },
                "x.json: groups[1].from.group: missing (required)"},
        BadSpec{"from_selector_level_type", [](ordered_json& j) {
                  j["groups"][1]["from"] = {{"group", "learn"}, {"method", 1}};
                },
                "x.json: groups[1].from.method: expected a level name (a string)"},
        BadSpec{"from_wrong_type", [](ordered_json& j) { j["groups"][1]["from"] = 3; },
                "x.json: groups[1].from: expected a group name or a selector {\"group\": G, "
                "AXIS: LEVEL, ...}"},
        BadSpec{"level_policy_on_train", [](ordered_json& j) {
                  j["groups"][0]["axes"][0]["levels"][0]["policy"] = "greedy";
                },
                "x.json: groups[0].axes[0].levels[0].policy: only an eval group's levels have a "
                "policy (this is a train group)"},
        BadSpec{"level_policy_unknown", [](ordered_json& j) {
                  j["groups"][1]["axes"][1]["levels"][0]["policy"] = "random";
                },
                "x.json: groups[1].axes[1].levels[0].policy: 'random' is not one of greedy, "
                "structure-apsst, structure-tstc, untrained"},
        BadSpec{"level_policy_on_two_axes", [](ordered_json& j) {
                  j["groups"][1]["axes"][0]["levels"][0]["policy"] = "greedy";
                  j["groups"][1]["axes"][1]["levels"][1]["policy"] = "untrained";
                },
                "x.json: groups[1].axes[1].levels[1].policy: axis method chooses the policy "
                "already (levels of one axis may set it)"},
        BadSpec{"level_policy_without_from", [](ordered_json& j) {
                  j["groups"][1].erase("from");
                  j["groups"][1]["axes"].erase(0);
                  j["groups"][1]["axes"][0]["levels"][0]["policy"] = "untrained";
                  j["figures"].erase(1);
                },
                "x.json: groups[1]: an eval group needs from (the trained group it evaluates), "
                "unless its policy is untrained"},
        BadSpec{"census_from", [](ordered_json& j) { j["groups"][2]["from"] = "learn"; },
                "x.json: groups[2].from: a census group reads no trained agent (no from)"},
        BadSpec{"figure_no_axis", [](ordered_json& j) { j["figures"][0]["series"] = "map"; },
                "x.json: figures[0].series: no axis \"map\" in group learn (axes: method)"},
        BadSpec{"figure_panels_no_axis", [](ordered_json& j) {
                  j["figures"][0]["panels"] = "noise";
                },
                "x.json: figures[0].panels: no axis \"noise\" in group learn (axes: method)"},
        BadSpec{"figure_no_group", [](ordered_json& j) { j["figures"][0]["group"] = "lern"; },
                "x.json: figures[0].group: no group \"lern\" (groups: learn, noisy, count)"},
        BadSpec{"figure_curve_of_eval", [](ordered_json& j) {
                  j["figures"][0]["group"] = "noisy";
                },
                "x.json: figures[0].group: a curve draws learning curves: group noisy is an eval "
                "group, not train"},
        BadSpec{"figure_key_of_other_kind", [](ordered_json& j) {
                  j["figures"][0]["measure"] = "final_success";
                },
                "x.json: figures[0].measure: unknown key (allowed: name, kind, group, panels, "
                "series, metric)"},
        BadSpec{"figure_level_without_value", [](ordered_json& j) {
                  j["groups"][1]["axes"][1]["levels"][0].erase("value");
                },
                "x.json: figures[1].x: level \"none\" of axis noise has no value (a level figure "
                "plots against it)"},
        BadSpec{"figure_bad_metric", [](ordered_json& j) { j["figures"][0]["metric"] = "speed"; },
                "x.json: figures[0].metric: 'speed' is not one of success, collision, steps, "
                "path_ratio"},
        BadSpec{"figure_measure_of_other_kind", [](ordered_json& j) {
                  j["figures"][1]["measure"] = "mean_success";
                },
                "x.json: figures[1].measure: no measure \"mean_success\" in eval group noisy "
                "(measures: final_success, final_collisions, final_path_ratio, final_steps, "
                "final_successes)"},
        BadSpec{"figure_with_not_an_array", [](ordered_json& j) {
                  j["figures"][1]["with"] = "learn";
                },
                "x.json: figures[1].with: expected an array"},
        BadSpec{"figure_with_no_x", [](ordered_json& j) {
                  j["figures"][1]["with"] = {"learn"};
                },
                "x.json: figures[1].with[0]: group learn has no axis \"noise\" (the figure's x)"},
        BadSpec{"figure_with_itself", [](ordered_json& j) {
                  j["figures"][1]["with"] = {"noisy"};
                },
                "x.json: figures[1].with[0]: group noisy is in the figure already"},
        BadSpec{"figure_with_other_values", [](ordered_json& j) {
                  ordered_json other = j["groups"][1];
                  other["name"] = "noisy2";
                  other["axes"][1]["levels"][1]["value"] = 0.5;
                  j["groups"].push_back(other);
                  j["figures"][1]["with"] = {"noisy2"};
                },
                "x.json: figures[1].with[0]: axis noise of group noisy2 has other levels or "
                "values than in group noisy"},
        BadSpec{"figure_with_on_a_curve", [](ordered_json& j) {
                  j["figures"][0]["with"] = {"learn"};
                },
                "x.json: figures[0].with: unknown key (allowed: name, kind, group, panels, "
                "series, metric)"},
        BadSpec{"selector_no_level", [](ordered_json& j) {
                  j["claims"][0]["checks"][0]["a"]["method"] = "tsc";
                },
                "x.json: claims[0].checks[0].a.method: no level \"tsc\" on axis method (levels: "
                "tstc, plain)"},
        BadSpec{"selector_no_axis", [](ordered_json& j) {
                  j["claims"][0]["checks"][0]["b"]["map"] = "office";
                },
                "x.json: claims[0].checks[0].b.map: no axis \"map\" in group learn (axes: "
                "method)"},
        BadSpec{"selector_no_group", [](ordered_json& j) {
                  j["claims"][0]["checks"][0]["a"]["group"] = "nope";
                },
                "x.json: claims[0].checks[0].a.group: no group \"nope\" (groups: learn, noisy, "
                "count)"},
        BadSpec{"selector_without_group", [](ordered_json& j) {
                  j["claims"][0]["checks"][0]["a"].erase("group");
                },
                "x.json: claims[0].checks[0].a.group: missing (required)"},
        BadSpec{"check_unknown_measure", [](ordered_json& j) {
                  j["claims"][0]["checks"][0]["measure"] = "episodes_to_90";
                },
                "x.json: claims[0].checks[0].measure: no measure \"episodes_to_90\" in train "
                "group learn (measures: final_success, final_collisions, final_path_ratio, "
                "final_steps, final_successes, episodes_to_80_sustained, episodes_to_80, "
                "mean_success, distinct_observations, actions, cpu_seconds, actions_per_s)"},
        BadSpec{"check_bad_statistic", [](ordered_json& j) {
                  j["claims"][0]["checks"][0]["statistic"] = "mean";
                },
                "x.json: claims[0].checks[0].statistic: 'mean' is not one of iqm, "
                "iqm_difference, iqm_ratio, probability_of_improvement"},
        BadSpec{"check_poi_without_better", [](ordered_json& j) {
                  j["claims"][0]["checks"][0].erase("better");
                },
                "x.json: claims[0].checks[0].better: missing (probability_of_improvement needs "
                "lower or higher)"},
        BadSpec{"check_better_on_iqm", [](ordered_json& j) {
                  j["claims"][0]["checks"][0]["statistic"] = "iqm_difference";
                },
                "x.json: claims[0].checks[0].better: only probability_of_improvement has a better "
                "direction"},
        BadSpec{"check_iqm_with_b", [](ordered_json& j) {
                  j["claims"][0]["checks"][0]["statistic"] = "iqm";
                  j["claims"][0]["checks"][0].erase("better");
                },
                "x.json: claims[0].checks[0].b: iqm reads one selector (a) only"},
        BadSpec{"check_without_b", [](ordered_json& j) {
                  j["claims"][0]["checks"][0].erase("b");
                },
                "x.json: claims[0].checks[0].b: missing (required)"},
        BadSpec{"rules_both_possible", [](ordered_json& j) {
                  j["claims"][0]["checks"][0]["fails_if"] = {{"upper_below", 0.6}};
                },
                "x.json: claims[0].checks[0].fails_if: holds_if and fails_if can both be met by "
                "one interval (use lower_above x with upper_below y <= x, or the reverse)"},
        BadSpec{"rules_same_kind", [](ordered_json& j) {
                  j["claims"][0]["checks"][0]["fails_if"] = {{"lower_above", 0.9}};
                },
                "x.json: claims[0].checks[0].fails_if: holds_if and fails_if can both be met by "
                "one interval (use lower_above x with upper_below y <= x, or the reverse)"},
        BadSpec{"rule_unknown", [](ordered_json& j) {
                  j["claims"][0]["checks"][0]["holds_if"] = {{"above", 0.5}};
                },
                "x.json: claims[0].checks[0].holds_if.above: unknown rule (allowed: lower_above, "
                "upper_below)"},
        BadSpec{"rule_two_keys", [](ordered_json& j) {
                  j["claims"][0]["checks"][0]["holds_if"]["upper_below"] = 0.2;
                },
                "x.json: claims[0].checks[0].holds_if: expected {\"lower_above\": x} or "
                "{\"upper_below\": x}"},
        BadSpec{"rule_missing", [](ordered_json& j) {
                  j["claims"][0]["checks"][0].erase("fails_if");
                },
                "x.json: claims[0].checks[0].fails_if: missing (required)"},
        BadSpec{"claim_for_each_no_axis", [](ordered_json& j) {
                  j["claims"][0]["for_each"] = "map";
                },
                "x.json: claims[0].checks[0].a: no axis \"map\" in group learn (axes: method)"},
        BadSpec{"claim_for_each_set_twice", [](ordered_json& j) {
                  j["claims"][0]["for_each"] = "method";
                },
                "x.json: claims[0].checks[0].a.method: the claim's for_each sets this axis "
                "already"},
        BadSpec{"claim_combine", [](ordered_json& j) { j["claims"][0]["combine"] = "most"; },
                "x.json: claims[0].combine: 'most' is not one of all, any"},
        BadSpec{"claim_no_checks", [](ordered_json& j) {
                  j["claims"][0]["checks"] = ordered_json::array();
                },
                "x.json: claims[0].checks: a claim needs at least one check"},
        BadSpec{"discussion_not_text", [](ordered_json& j) { j["discussion"][0] = 3; },
                "x.json: discussion[0]: expected a string"}),
    [](const ::testing::TestParamInfo<BadSpec>& p) { return std::string(p.param.name); });

TEST(ExperimentSpec, RejectsInvalidJson) {
  ex::Spec s;
  std::string error;
  EXPECT_FALSE(ex::parseSpec("{\"format\": ", "y.json", s, error));
  EXPECT_EQ(error, "y.json: not valid JSON");
}

// --- expansion ---

std::vector<ex::Cell> expand(const ordered_json& j, int seeds = 0, bool quick = false) {
  ex::Spec s;
  std::string error;
  EXPECT_TRUE(ex::parseSpec(j.dump(), "x.json", s, error)) << error;
  std::vector<ex::Cell> cells;
  EXPECT_TRUE(ex::expandCells(s, seeds, quick, cells, error)) << error;
  return cells;
}

std::string expandError(const ordered_json& j) {
  ex::Spec s;
  std::string error;
  EXPECT_TRUE(ex::parseSpec(j.dump(), "x.json", s, error)) << error;
  std::vector<ex::Cell> cells;
  EXPECT_FALSE(ex::expandCells(s, 0, false, cells, error));
  return error;
}

const ex::Cell& find(const std::vector<ex::Cell>& cells, const std::string& condition,
                     uint64_t seed) {
  for (const ex::Cell& c : cells)
    if (ex::conditionName(c) == condition && c.seed == seed) return c;
  ADD_FAILURE() << "no cell " << condition << " seed " << seed;
  return cells.front();
}

TEST(ExperimentExpand, CountsAreConditionsTimesSeeds) {
  std::vector<ex::Cell> cells = expand(baseSpec());
  // learn: 2 methods x 2 seeds; noisy: 2 x 2 x 2 seeds; count: 1 x 2 seeds.
  ASSERT_EQ(cells.size(), 4u + 8u + 2u);
  EXPECT_EQ(expand(baseSpec(), 5).size(), 7u * 5u);
  EXPECT_EQ(expand(baseSpec(), 0, true).size(), 7u);  // the quick block's 1 seed
  EXPECT_EQ(expand(baseSpec(), 3, true).size(), 7u * 3u);
  // Group order, then condition (last axis fastest), then seed.
  EXPECT_EQ(ex::conditionName(cells[0]), "learn/tstc");
  EXPECT_EQ(cells[1].seed, 2u);
  EXPECT_EQ(ex::conditionName(cells[4]), "noisy/tstc/none");
  EXPECT_EQ(ex::conditionName(cells[6]), "noisy/tstc/some");
  EXPECT_EQ(ex::conditionName(cells[12]), "count");
  EXPECT_EQ(cells[12].kind, ex::CellKind::kCensus);
  EXPECT_EQ(cells[12].headings, 4);
}

TEST(ExperimentExpand, AssignmentsFollowThePrecedence) {
  ordered_json j = baseSpec();
  j["set"]["agent.gamma"] = 0.9;
  j["groups"][0]["set"]["agent.gamma"] = 0.8;                          // group beats top level
  j["groups"][0]["axes"][0]["levels"][1]["set"]["agent.gamma"] = 0.7;  // level beats group
  j["quick"]["set"]["agent.lambda"] = 0.5;
  std::vector<ex::Cell> cells = expand(j);
  EXPECT_DOUBLE_EQ(find(cells, "learn/tstc", 1).config.agent.gamma, 0.8);
  EXPECT_DOUBLE_EQ(find(cells, "learn/plain", 1).config.agent.gamma, 0.7);
  EXPECT_DOUBLE_EQ(find(cells, "learn/plain", 1).config.agent.alpha, 0.3);
  EXPECT_DOUBLE_EQ(find(cells, "learn/tstc", 1).config.agent.alpha, 0.2);
  EXPECT_DOUBLE_EQ(find(cells, "count", 1).config.agent.gamma, 0.9);
  EXPECT_DOUBLE_EQ(find(cells, "noisy/plain/some", 2).config.motion.zeta, 0.3);
  EXPECT_EQ(std::string(rl::methodName(find(cells, "learn/plain", 2).config.agent.method)), "plain");
  EXPECT_EQ(find(cells, "learn/plain", 2).config.seed, 2u);
  EXPECT_DOUBLE_EQ(find(cells, "learn/tstc", 1).config.agent.lambda, 0.9);
  // The quick set comes last, after the levels.
  j["quick"]["set"]["agent.gamma"] = 0.6;
  std::vector<ex::Cell> quick = expand(j, 0, true);
  EXPECT_DOUBLE_EQ(find(quick, "learn/plain", 1).config.agent.gamma, 0.6);
  EXPECT_DOUBLE_EQ(find(quick, "learn/plain", 1).config.agent.lambda, 0.5);
}

TEST(ExperimentExpand, QuickScalesEpisodeBudgets) {
  ordered_json j = baseSpec();
  std::vector<ex::Cell> quick = expand(j, 0, true);
  EXPECT_EQ(find(quick, "learn/tstc", 1).config.episodes, 20);  // 40 x 0.5
  EXPECT_EQ(find(quick, "learn/tstc", 1).config.eval.every, 10);
  EXPECT_EQ(find(quick, "learn/tstc", 1).config.eval.starts, 3);  // the quick set
  EXPECT_EQ(find(expand(j), "learn/tstc", 1).config.episodes, 40);
  j["quick"]["episodes_scale"] = 0.001;  // rounded, at least 1
  EXPECT_EQ(find(expand(j, 0, true), "learn/tstc", 1).config.episodes, 1);
  j["set"]["eval.every"] = 0;  // 0 (only at the end) stays 0
  EXPECT_EQ(find(expand(j, 0, true), "learn/tstc", 1).config.eval.every, 0);
}

TEST(ExperimentExpand, KeysAreStableAndDistinct) {
  std::vector<ex::Cell> a = expand(baseSpec()), b = expand(baseSpec());
  std::set<std::string> keys;
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].key, b[i].key);
    EXPECT_EQ(a[i].key.size(), 16u);
    keys.insert(a[i].key);
  }
  EXPECT_EQ(keys.size(), a.size());
  // Anything in the definition changes the key: a parameter, a census param, the source.
  ordered_json j = baseSpec();
  j["groups"][0]["axes"][0]["levels"][0]["set"]["agent.epsilon"] = 0.2;
  j["groups"][2]["headings"] = 8;
  std::vector<ex::Cell> c = expand(j);
  EXPECT_NE(find(c, "learn/tstc", 1).key, find(a, "learn/tstc", 1).key);
  EXPECT_EQ(find(c, "learn/plain", 1).key, find(a, "learn/plain", 1).key);
  EXPECT_NE(find(c, "noisy/tstc/none", 1).key, find(a, "noisy/tstc/none", 1).key);
  EXPECT_EQ(find(c, "noisy/plain/none", 1).key, find(a, "noisy/plain/none", 1).key);
  EXPECT_NE(find(c, "count", 1).key, find(a, "count", 1).key);
  // Names do not enter the key: a renamed experiment or group shares its cells.
  j = baseSpec();
  j["name"] = "other";
  j["groups"][0]["axes"][0]["levels"][0]["name"] = "tstc2";
  j["groups"][1]["axes"][0]["levels"][0]["name"] = "tstc2";
  j["claims"][0]["checks"][0]["a"]["method"] = "tstc2";
  EXPECT_EQ(find(expand(j), "learn/tstc2", 2).key, find(a, "learn/tstc", 2).key);
}

TEST(ExperimentExpand, SameDefinitionSameKey) {
  ordered_json j = baseSpec();
  j["groups"].push_back(
      ordered_json::parse(R"({"name": "again", "set": {"agent.alpha": 0.2, "method": "tstc"}})"));
  std::vector<ex::Cell> cells = expand(j);
  EXPECT_EQ(find(cells, "again", 1).key, find(cells, "learn/tstc", 1).key);
}

TEST(ExperimentExpand, FromMatchesSharedAxesAndSeeds) {
  std::vector<ex::Cell> cells = expand(baseSpec());
  for (uint64_t seed : {1u, 2u})
    for (const char* method : {"tstc", "plain"})
      for (const char* noise : {"none", "some"}) {
        const ex::Cell& e = find(cells, std::string("noisy/") + method + "/" + noise, seed);
        const ex::Cell& src = find(cells, std::string("learn/") + method, seed);
        EXPECT_EQ(e.fromKey, src.key);
        EXPECT_EQ(e.stage, 1);
        EXPECT_EQ(src.stage, 0);
        EXPECT_TRUE(src.fromKey.empty());
      }
  // A second reuse step is one stage later.
  ordered_json j = baseSpec();
  j["groups"].push_back(ordered_json::parse(
      R"({"name": "relearn", "from": "learn", "reuse": "table", "set": {"agent.alpha": 0.2},
          "axes": [{"name": "method", "levels": [{"name": "plain", "set": {"agent.alpha": 0.3}}]}]})"));
  j["groups"].push_back(ordered_json::parse(
      R"({"name": "check", "kind": "eval", "from": "relearn",
          "axes": [{"name": "method", "levels": [{"name": "plain"}]}]})"));
  cells = expand(j);
  EXPECT_EQ(find(cells, "relearn/plain", 2).fromKey, find(cells, "learn/plain", 2).key);
  EXPECT_EQ(find(cells, "relearn/plain", 2).stage, 1);
  EXPECT_EQ(find(cells, "check/plain", 2).fromKey, find(cells, "relearn/plain", 2).key);
  EXPECT_EQ(find(cells, "check/plain", 2).stage, 2);
}

TEST(ExperimentExpand, FromSelectorFixesTheSourceLevels) {
  ordered_json j = baseSpec();
  // Every cell of "after" reads learn/tstc of its seed, whatever its own axes.
  j["groups"].push_back(ordered_json::parse(
      R"({"name": "after", "kind": "eval", "from": {"group": "learn", "method": "tstc"},
          "axes": [{"name": "noise", "levels": [{"name": "a"}, {"name": "b",
                    "set": {"motion.zeta": 0.2}}]}]})"));
  // A fixed axis may also be an axis of the reading group: the selector wins.
  j["groups"].push_back(ordered_json::parse(
      R"({"name": "fixed", "kind": "eval", "from": {"group": "learn", "method": "plain"},
          "axes": [{"name": "method", "levels": [{"name": "tstc"}, {"name": "other"}]}]})"));
  std::vector<ex::Cell> cells = expand(j);
  for (uint64_t seed : {1u, 2u}) {
    EXPECT_EQ(find(cells, "after/a", seed).fromKey, find(cells, "learn/tstc", seed).key);
    EXPECT_EQ(find(cells, "after/b", seed).fromKey, find(cells, "learn/tstc", seed).key);
    EXPECT_EQ(find(cells, "fixed/tstc", seed).fromKey, find(cells, "learn/plain", seed).key);
    EXPECT_EQ(find(cells, "fixed/other", seed).fromKey, find(cells, "learn/plain", seed).key);
    EXPECT_EQ(find(cells, "after/a", seed).stage, 1);
  }
  EXPECT_NE(find(cells, "after/a", 1).key, find(cells, "after/b", 1).key);
}

TEST(ExperimentExpand, LevelsChooseTheEvaluationPolicy) {
  ordered_json j = baseSpec();
  j["groups"].push_back(ordered_json::parse(
      R"({"name": "zero", "kind": "eval", "from": "learn", "policy": "structure-tstc",
          "set": {"agent.alpha": 0.2},
          "axes": [{"name": "method", "levels": [{"name": "tstc"}]},
                   {"name": "policy", "levels": [{"name": "u", "policy": "untrained"},
                                                 {"name": "s", "policy": "structure-apsst"},
                                                 {"name": "g", "policy": "greedy"},
                                                 {"name": "group"}]}]})"));
  std::vector<ex::Cell> cells = expand(j);
  EXPECT_EQ(find(cells, "zero/tstc/u", 1).policy, ex::EvalPolicy::kUntrained);
  EXPECT_EQ(find(cells, "zero/tstc/s", 1).policy, ex::EvalPolicy::kStructureApsst);
  EXPECT_EQ(find(cells, "zero/tstc/g", 1).policy, ex::EvalPolicy::kGreedy);
  EXPECT_EQ(find(cells, "zero/tstc/group", 1).policy, ex::EvalPolicy::kStructureTstc);
  // The policy is part of the definition; greedy equals the noisy group's plain evaluation.
  EXPECT_NE(find(cells, "zero/tstc/u", 1).key, find(cells, "zero/tstc/s", 1).key);
  EXPECT_EQ(find(cells, "zero/tstc/g", 1).key, find(cells, "noisy/tstc/none", 1).key);
  // Without from, levels that are all untrained are allowed.
  ordered_json k = baseSpec();
  k["groups"].push_back(ordered_json::parse(
      R"({"name": "blank", "kind": "eval",
          "axes": [{"name": "p", "levels": [{"name": "u", "policy": "untrained"}]}]})"));
  EXPECT_EQ(find(expand(k), "blank/u", 2).policy, ex::EvalPolicy::kUntrained);
}

TEST(ExperimentExpand, GroupSeedsCapTheRunsSeeds) {
  ordered_json j = baseSpec();
  j["seeds"] = 5;
  j["groups"][2]["seeds"] = 3;
  auto count = [](const std::vector<ex::Cell>& cells, const std::string& group) {
    size_t n = 0;
    for (const ex::Cell& c : cells) n += c.group == group ? 1 : 0;
    return n;
  };
  EXPECT_EQ(count(expand(j), "count"), 3u);
  EXPECT_EQ(count(expand(j), "learn"), 2u * 5u);
  EXPECT_EQ(count(expand(j, 2), "count"), 2u);        // --seeds 2: fewer
  EXPECT_EQ(count(expand(j, 10), "count"), 3u);       // --seeds 10: still at most 3
  EXPECT_EQ(count(expand(j, 0, true), "count"), 1u);  // the quick block's 1 seed
  // A reading group with as many seeds as its source.
  j["groups"][0]["seeds"] = 3;
  j["groups"][1]["seeds"] = 3;
  std::vector<ex::Cell> cells = expand(j);
  EXPECT_EQ(count(cells, "noisy"), 4u * 3u);
  EXPECT_EQ(find(cells, "noisy/plain/some", 3).fromKey, find(cells, "learn/plain", 3).key);
}

TEST(ExperimentExpand, GroupQuickBlockAppliesInQuickModeOnly) {
  ordered_json j = baseSpec();
  j["groups"][2]["quick"] = ordered_json::parse(R"({"cell": 1.0, "headings": 2})");
  j["groups"][0]["quick"] = ordered_json::parse(R"({"set": {"eval.starts": 2}})");
  j["quick"]["set"]["eval.starts"] = 4;
  std::vector<ex::Cell> full = expand(j), quick = expand(j, 0, true);
  EXPECT_DOUBLE_EQ(find(full, "count", 1).cell, 0.5);
  EXPECT_EQ(find(full, "count", 1).headings, 4);
  EXPECT_DOUBLE_EQ(find(quick, "count", 1).cell, 1.0);
  EXPECT_EQ(find(quick, "count", 1).headings, 2);
  EXPECT_EQ(find(full, "learn/tstc", 1).config.eval.starts, 5);
  EXPECT_EQ(find(quick, "learn/tstc", 1).config.eval.starts, 2);  // after the experiment's
  EXPECT_EQ(find(quick, "noisy/tstc/none", 1).config.eval.starts, 4);
}

TEST(ExperimentExpand, ErrorsNameTheAssignment) {
  ordered_json j = baseSpec();
  j["groups"][0]["axes"][0]["levels"][1]["set"]["repr"] = "rlpr";
  j["groups"][0]["axes"][0]["levels"][1]["set"]["method"] = "tstc";
  EXPECT_EQ(expandError(j),
            "x.json: groups[0] (learn/plain): method tstc needs both task and structure space; "
            "repr rlpr has only one of them: use --method plain (repr from "
            "groups[0].axes[0].levels[1].set.repr, method from "
            "groups[0].axes[0].levels[1].set.method)");
  j = baseSpec();
  j["groups"][0]["axes"][0]["levels"][0]["set"]["map"] = "maps/nowhere.json";
  EXPECT_EQ(
      expandError(j).rfind("x.json: groups[0].axes[0].levels[0].set.map: maps/nowhere.json", 0), 0u)
      << expandError(j);
  // An evaluation observes like the agent it reads.
  j = baseSpec();
  j["groups"][1]["set"]["repr"] = "point-landmarks";
  EXPECT_EQ(expandError(j),
            "x.json: groups[1] (noisy/tstc/none): repr point-landmarks (from groups[1].set.repr) "
            "differs from the source's repr le-rlpr (group learn); the agent it reads observes "
            "with le-rlpr");
  // TSTC transfer goes on with the source's agent: other learning parameters are refused.
  j = baseSpec();
  j["groups"].push_back(ordered_json::parse(
      R"({"name": "moved", "from": "learn", "reuse": "tstc",
          "axes": [{"name": "method", "levels": [{"name": "tstc"}]}]})"));
  EXPECT_EQ(expandError(j),
            "x.json: groups[3] (moved/tstc): reuse tstc goes on learning with the source's agent, "
            "but agent.alpha differs from group learn's (set it the same in both)");
}

TEST(ExperimentCellIndex, RoundTripsThroughCellsJson) {
  std::vector<ex::Cell> cells = expand(baseSpec());
  ex::CellIndex index;
  index.programVersion = "9.9";
  index.experiments.push_back({"t", "x.json", "0123"});
  index.seeds = 2;
  index.cells = cells;
  const std::string dir = ::testing::TempDir() + "/cell_index_test";
  std::filesystem::create_directories(dir);
  std::string error;
  ASSERT_TRUE(ex::writeCellIndex(dir, index, error)) << error;
  ex::CellIndex back;
  ASSERT_TRUE(ex::loadCellIndex(dir, back, error)) << error;
  EXPECT_EQ(back.programVersion, "9.9");
  ASSERT_EQ(back.experiments.size(), 1u);
  EXPECT_EQ(back.experiments[0].hash, "0123");
  ASSERT_EQ(back.cells.size(), cells.size());
  for (size_t i = 0; i < cells.size(); ++i) {
    EXPECT_EQ(back.cells[i].key, cells[i].key);
    EXPECT_EQ(back.cells[i].levels, cells[i].levels);
    EXPECT_EQ(back.cells[i].fromKey, cells[i].fromKey);
    EXPECT_EQ(back.cells[i].stage, cells[i].stage);
    EXPECT_EQ(lab::configToJson(back.cells[i].config), lab::configToJson(cells[i].config));
  }
  EXPECT_EQ(ex::cellIndexJson(back), ex::cellIndexJson(index));
  // An edited configuration no longer matches its key.
  auto j = ordered_json::parse(ex::cellIndexJson(index));
  j["cells"][0]["config"]["agent"]["alpha"] = 0.5;
  ASSERT_TRUE(engine::writeFileAtomic(dir + "/cells.json", j.dump(), error)) << error;
  EXPECT_FALSE(ex::loadCellIndex(dir, back, error));
  EXPECT_EQ(error, dir + "/cells.json: cells[0].key: " + cells[0].key +
                       " is not the hash of the cell's definition (the file was edited)");
}

}  // namespace

namespace {

// Every shipped experiment (experiments/*.json, and the benchmark's in bench/) parses and
// expands, with and without --quick.
// The shipped experiment files (experiments/*.json, bench/*.json), sorted.
std::vector<std::filesystem::path> shippedExperimentFiles() {
  std::vector<std::filesystem::path> files;
  for (const char* dir : {"experiments", "bench"})
    for (const auto& e : std::filesystem::directory_iterator(dir))
      if (e.path().extension() == ".json") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

TEST(ShippedExperiments, ParseAndExpand) {
  const std::vector<std::filesystem::path> files = shippedExperimentFiles();
  ASSERT_GE(files.size(), 8u);
  for (const auto& f : files) {
    std::string error;
    auto text = engine::readFile(f.string(), error);
    ASSERT_TRUE(text) << error;
    ex::Spec spec;
    ASSERT_TRUE(ex::parseSpec(*text, f.string(), spec, error)) << error;
    EXPECT_EQ(spec.name, f.stem().string());
    for (bool quick : {false, true}) {
      std::vector<ex::Cell> cells;
      ASSERT_TRUE(ex::expandCells(spec, 0, quick, cells, error)) << error;
      EXPECT_FALSE(cells.empty()) << f;
    }
  }
}

// The runner finds a finished cell by its key, a hash of the cell's resolved configuration as
// JSON: every key of every shipped experiment (experiments/*.json, bench/*.json, with and without
// --quick) stays the same, so folders already run are found again. SHA-256 of the keys, pinned.
TEST(ShippedExperiments, CellKeysArePinned) {
  std::string keys;
  for (const auto& f : shippedExperimentFiles()) {
    std::string error;
    auto text = engine::readFile(f.string(), error);
    ASSERT_TRUE(text) << error;
    ex::Spec spec;
    ASSERT_TRUE(ex::parseSpec(*text, f.string(), spec, error)) << error;
    for (bool quick : {false, true}) {
      std::vector<ex::Cell> cells;
      ASSERT_TRUE(ex::expandCells(spec, 0, quick, cells, error)) << error;
      for (const ex::Cell& c : cells) keys += f.filename().string() + " " + c.key + "\n";
    }
  }
  EXPECT_EQ(lab::sha256Hex(keys),
            "2ebfef23a01fea60814bfa4de806d48d525c043aded2f015ea4bbe8024dc0509");
}

}  // namespace
