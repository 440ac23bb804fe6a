#include "app/gui/presets.h"

namespace gui {

const std::vector<Preset>& presets() {
  static const std::vector<Preset> list = [] {
    std::vector<Preset> v;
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

    Preset tstc;
    tstc.name = "tstc-vs-plain";
    tstc.title = "TSTC vs plain le-RLPR";
    tstc.description =
        "Two runs side by side on the same map, learning at full speed: le-RLPR with TSTC "
        "(left) against plain le-RLPR (right). Watch the success curves.";
    tstc.method = "tstc";
    tstc.compare = true;
    tstc.compareRepr = "le-rlpr";
    tstc.compareMethod = "plain";
    tstc.views = {true, true, false, false, false, false, false};
    tstc.train = true;
    v.push_back(tstc);

    Preset field;
    field.name = "q-field";
    field.title = "Q field after training";
    field.description =
        "le-RLPR with TSTC learning at full speed with the Q field shown: max Q as a heat map "
        "and the greedy action per cell, resampled every few seconds.";
    field.views = {true, true, false, false, true, false, true};
    field.train = true;
    v.push_back(field);

    Preset metric;
    metric.name = "le-rlpr-vs-metric";
    metric.title = "le-RLPR vs metric (x, y, θ)";
    metric.description =
        "The book's first claim: le-RLPR (left) against the metric tile-coded baseline "
        "(right), both learning at full speed.";
    metric.compare = true;
    metric.compareRepr = "metric";
    metric.views = {true, true, false, false, false, false, false};
    metric.train = true;
    v.push_back(metric);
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
