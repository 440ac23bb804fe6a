#include "app/gui/presets.h"

namespace gui {
namespace {

// Keys 1-2: the grid world of the book's Example 1.1.
void addGridPresets(std::vector<Preset>& v) {
  Preset vi;
  vi.name = "grid-world";
  vi.title = "Grid world: value iteration";
  vi.description =
      "The book's Example 1.1: a 6 x 6 grid world, value iteration sweep by sweep; the values "
      "spread from the goal one cell per sweep, the arrows show the greedy policy.";
  vi.map = "maps/grid6x6.json";
  vi.views = {true, false, false, false, false, false, true};
  vi.views.gridValues = vi.views.gridPolicy = true;
  vi.gridWorld = true;
  v.push_back(vi);

  Preset ql = vi;
  ql.name = "grid-q-lambda";
  ql.title = "Grid world: Q(λ) move by move";
  ql.description =
      "Watkins's Q(λ) on the same grid world, one move at a time: the Q-values as four "
      "triangles per cell and the eligibility traces of the last update (red: an "
      "exploratory move, which cuts them).";
  ql.views.gridValues = ql.views.gridPolicy = false;
  ql.views.gridQ = ql.views.gridTraces = true;
  ql.gridAlgo = lab::GridAlgo::kQLambda;
  v.push_back(ql);
}

// Keys 3-4: the robot and what it observes.
void addRobotPresets(std::vector<Preset>& v) {
  Preset slow;
  slow.name = "robot-step-by-step";
  slow.title = "The robot learns, step by step";
  slow.description =
      "le-RLPR with TSTC from its first action, in slow motion: each action with the "
      "observation that caused it (colour views, RLPR regions), its Q-values and whether it "
      "was greedy or exploring.";
  slow.views = {true, true, true, true, false, false, true};
  slow.train = true;
  slow.slowMotion = true;
  v.push_back(slow);

  Preset explained;
  explained.name = "le-rlpr-explained";
  explained.title = "le-RLPR explained";
  explained.description =
      "The office, the robot in the corridor with its colour views and RLPR regions; drive it "
      "with the arrow keys and watch ψ = (c1..c7, RLPR bits) change.";
  explained.views = {true, true, true, true, false, false, true};
  explained.inspect = true;
  explained.pose = {3.0, 6.0, 0.0};
  explained.observationPanel = true;
  explained.focus = true;
  explained.focusCenter = {4.2, 6.0};
  explained.focusWidth = 9.0;
  v.push_back(explained);
}

// Keys 5-6: two runs learning side by side.
void addComparisonPresets(std::vector<Preset>& v) {
  Preset metric;
  metric.name = "le-rlpr-vs-metric";
  metric.title = "le-RLPR vs metric (x, y, θ)";
  metric.description =
      "The book's first claim, le-RLPR + TSTC (left) against the metric tile-coded "
      "baseline (right), both learning at full speed. Measured on this office over 10 "
      "seeds (docs/results.md, claim 1): le-RLPR reaches 80 % somewhat sooner (13 000 "
      "episodes against at least 16 100), not in half the episodes, and the metric policy "
      "takes shorter paths (1.35 against 3.24 times the shortest), so in a short demo the "
      "metric side often leads; le-RLPR's strength is what it carries to a changed office "
      "(preset transfer).";
  metric.compare = true;
  metric.compareRepr = rl::ObserverKind::kMetric;
  metric.views = {true, true, false, false, false, false, false};
  metric.train = true;
  v.push_back(metric);
  Preset tstc;
  tstc.name = "tstc-vs-plain";
  tstc.title = "TSTC vs plain le-RLPR";
  tstc.description =
      "Two runs side by side on the same map, learning at full speed: le-RLPR with TSTC "
      "(left) against plain le-RLPR (right). Measured on this office over 10 seeds "
      "(docs/results.md, claim 2): after 20 000 episodes TSTC succeeds in 95 % of the test "
      "episodes, plain le-RLPR in 4.5 % and collides in 39 %: it must learn not to hit walls "
      "in each of its observations on its own. Watch the success curves.";
  tstc.method = rl::Method::kTstc;
  tstc.compare = true;
  tstc.compareRepr = rl::ObserverKind::kLeRlpr;
  tstc.compareMethod = rl::Method::kPlain;
  tstc.views = {true, true, false, false, false, false, false};
  tstc.train = true;
  v.push_back(tstc);
}

// Keys 7-8: what was learned, and carrying it to a changed office.
void addLearnedPresets(std::vector<Preset>& v) {
  Preset field;
  field.name = "q-field";
  field.title = "Q field after training";
  field.description =
      "le-RLPR with TSTC learning at full speed with the Q field shown: max Q as a heat map "
      "and the greedy action per cell, resampled every few seconds.";
  field.views = {true, true, false, false, true, false, true};
  field.train = true;
  v.push_back(field);

  Preset transfer;
  transfer.name = "transfer";
  transfer.title = "Transfer to a changed office";
  transfer.description =
      "On the modified office: le-RLPR + TSTC starting from a run learned on the office "
      "(gui --from RUN; left) against the metric baseline learning from nothing (right). "
      "Measured over 10 seeds (docs/results.md, claim 6): the transferred policy is at 80 % "
      "success after about 500 episodes, learning from nothing takes at least 14 800.";
  transfer.map = "maps/office-modified.json";
  transfer.compare = true;
  transfer.compareRepr = rl::ObserverKind::kMetric;
  transfer.views = {true, true, false, false, false, false, false};
  transfer.train = true;
  transfer.fromRun = true;
  v.push_back(transfer);
}

}  // namespace

const std::vector<Preset>& presets() {
  // The order is the lecture's (docs/lecture.md): lecture mode's keys 1-8.
  static const std::vector<Preset> list = [] {
    std::vector<Preset> v;
    addGridPresets(v);
    addRobotPresets(v);
    addComparisonPresets(v);
    addLearnedPresets(v);
    return v;
  }();
  return list;
}

const Preset* findPreset(const std::string& name) {
  for (const Preset& p : presets())
    if (p.name == name) return &p;
  return nullptr;
}

}  // namespace gui
