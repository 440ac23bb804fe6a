// The learned abstract Q-values projected back onto the continuous map: poses on a grid (for a
// fixed heading or the best of several), each mapped to its observation by Perception::observeAt,
// with max Q, the greedy action, whether the observation was ever visited, and the APSST
// decision certainty of its structure (book 5.4, 5.6). Sampling is the expensive part of the
// Q and decision views, so it is done once and cached (QFieldCache).
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "app/lab/session.h"
#include "engine/geom/geometry.h"
#include "rl/sitsa.h"

namespace lab::views {

/// How the field is sampled (our choices).
struct QFieldConfig {
  double cell = 0.25;        ///< grid cell edge, metres
  bool bestHeading = true;   ///< true: the best of `headings` headings; false: headingDeg
  int headings = 12;         ///< headings tried per cell, evenly over 360° from 0°
  double headingDeg = 0.0;   ///< the fixed heading, degrees CCW from +x
  /// SITSA thresholds of the decision view; unset: the session's (`sitsa` of its config). The
  /// sampled field always holds the ones it used.
  std::optional<rl::SitsaConfig> sitsa;
  /// The heat map's colours span the [p, 100 − p] percentiles of max Q over known cells
  /// (values beyond are clamped), so a few extreme cells near the goal do not flatten the rest.
  double colorPercentile = 5.0;
};

/// What a cell holds.
enum class CellKind : uint8_t {
  kBlocked,      ///< the robot disc at the cell centre would touch a wall: drawn blank
  kUnreachable,  ///< collision-free but not in the free space connected to a goal: blank
  kUnknown,      ///< the observation there was never visited (agent.known() is false)
  kKnown,        ///< a visited observation
};

/// One sampled cell.
struct QCell {
  CellKind kind = CellKind::kBlocked;
  double heading = 0.0;         ///< heading of the values below, radians
  double maxQ = 0.0;            ///< max_a Q(ω, a)
  int action = 0;               ///< greedy action: argmax_a Q(ω, a), the lowest on ties
  bool tie = false;             ///< several actions share the maximum
  bool structureKnown = false;  ///< APSST has statistics for ssd(ω)
  double conf = 0.0;            ///< conf(ssd(ω)) (APSST)
  double cert = 0.0;            ///< cert(ssd(ω)): conf if it has ≥ n_min samples, else 0
  uint64_t samples = 0;         ///< APSST samples of ssd(ω)
};

/// A sampled field: cells row-major from the lower-left corner.
struct QField {
  QFieldConfig config;
  int cols = 0;
  int rows = 0;
  engine::Vec2 origin = engine::Vec2::Zero();  ///< lower-left corner of cell (0, 0), metres
  std::vector<QCell> cells;                    ///< index i + j * cols
  double qMin = 0.0;     ///< smallest max Q over known cells (0 if none)
  double qMax = 0.0;     ///< largest max Q over known cells (0 if none)
  double colorLow = 0.0;   ///< max Q at the low end of the colour map (percentile)
  double colorHigh = 0.0;  ///< max Q at the high end of the colour map (percentile)
  int known = 0;         ///< cells of kind kKnown
  int unknown = 0;       ///< cells of kind kUnknown
  double turn = 0.0;     ///< heading change of the turn actions, radians (for the arrows)
  bool hasStructure = false;  ///< the agent's APSST had any structure (decision view)

  /// Centre of cell (i, j), metres.
  engine::Vec2 center(int i, int j) const {
    return origin + config.cell * engine::Vec2(i + 0.5, j + 0.5);
  }
  /// Cell (i, j).
  const QCell& at(int i, int j) const { return cells[static_cast<size_t>(i + j * cols)]; }
};

/// The world direction (radians) the greedy action of a cell leads to: heading, ± turn.
double actionDirection(const QField& field, const QCell& cell);

/// Samples the session's agent over the session's map into `field`.
void sampleQField(const Session& session, const QFieldConfig& config, QField& field);

/// Keeps the last sampled field and resamples only when the session, its agent, the agent's
/// learning progress (episodes, distinct observations) or the configuration changed.
class QFieldCache {
 public:
  /// The field of session under config, sampling it if the cached one is stale.
  const QField& get(const Session& session, const QFieldConfig& config);
  /// Forces the next get() to resample.
  void invalidate() { valid_ = false; }
  /// How many times get() sampled (for tests and statistics).
  int samplings() const { return samplings_; }

 private:
  QField field_;
  bool valid_ = false;
  const Session* session_ = nullptr;
  const rl::Agent* agent_ = nullptr;
  int agentEpisodes_ = -1;
  size_t agentObservations_ = 0;
  int samplings_ = 0;
};

}  // namespace lab::views
