#include "app/lab/ablations.h"

namespace lab {

const std::vector<Ablation>& ablations() {
  // Colour views over the front half: n views from -90° to +90°, step 180° / (n - 1); over
  // the full circle: n views from -90°, step 360° / n (sensors.color_all_round).
  static const std::vector<Ablation> list = {
      {"views-7",
       "7 colour views over the front half (the default)",
       {"repr=le-rlpr", "sensors.color_views=7", "sensors.color_first_deg=-90",
        "sensors.color_step_deg=30", "sensors.color_all_round=false"}},
      {"views-5",
       "5 colour views over the front half (-90°, -45°, 0°, 45°, 90°)",
       {"repr=le-rlpr", "sensors.color_views=5", "sensors.color_first_deg=-90",
        "sensors.color_step_deg=45", "sensors.color_all_round=false"}},
      {"views-3",
       "3 colour views over the front half (-90°, 0°, 90°)",
       {"repr=le-rlpr", "sensors.color_views=3", "sensors.color_first_deg=-90",
        "sensors.color_step_deg=90", "sensors.color_all_round=false"}},
      {"views-7-round",
       "7 colour views over the full circle (every 51.4°)",
       {"repr=le-rlpr", "sensors.color_views=7", "sensors.color_first_deg=-90",
        "sensors.color_all_round=true"}},
      {"views-5-round",
       "5 colour views over the full circle (every 72°)",
       {"repr=le-rlpr", "sensors.color_views=5", "sensors.color_first_deg=-90",
        "sensors.color_all_round=true"}},
      {"views-3-round",
       "3 colour views over the full circle (every 120°)",
       {"repr=le-rlpr", "sensors.color_views=3", "sensors.color_first_deg=-90",
        "sensors.color_all_round=true"}},
      {"landmarks-1",
       "point landmarks instead of views: 4 sectors, the nearest in each",
       {"repr=point-landmarks", "landmarks.sectors=4", "landmarks.l_max=1"}},
      {"landmarks-2",
       "point landmarks instead of views: 4 sectors, the 2 nearest in each",
       {"repr=point-landmarks", "landmarks.sectors=4", "landmarks.l_max=2"}},
      {"d-rlpr-1.5", "RLPR range d_rlpr = 1.5 m", {"rlpr.d_rlpr=1.5"}},
      {"d-rlpr-2.5", "RLPR range d_rlpr = 2.5 m (the default)", {"rlpr.d_rlpr=2.5"}},
      {"d-rlpr-5", "RLPR range d_rlpr = 5 m", {"rlpr.d_rlpr=5"}},
      {"structure-only", "RLPR alone (no task space), plain Q", {"repr=rlpr", "method=plain"}},
      {"task-only",
       "colour views alone (no structure space, book §7.2.5), plain Q",
       {"repr=task-space", "method=plain"}},
  };
  return list;
}

std::string ablationHelp() {
  std::string s = "named ablation, applied before --set (repeatable):";
  for (const Ablation& a : ablations()) s += " " + a.name;
  return s;
}

bool applyAblation(TrainConfig& config, const std::string& name, std::string& error) {
  for (const Ablation& a : ablations()) {
    if (a.name != name) continue;
    TrainConfig c = config;
    for (const std::string& s : a.sets) {
      if (!setConfigField(c, s, error)) {
        error = "ablation " + name + ": " + error;
        return false;
      }
    }
    config = c;
    return true;
  }
  std::string names;
  for (const Ablation& a : ablations()) names += (names.empty() ? "" : ", ") + a.name;
  error = "unknown ablation '" + name + "' (known: " + names + ")";
  return false;
}

}  // namespace lab
