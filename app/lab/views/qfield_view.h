// The Q-field view: max Q of each sampled pose as a viridis heat map with a colour bar, the
// greedy action as a small arrow, never-visited observations hatched grey, collision cells
// blank. And the decision view on the same samples: decision states (cert < θ) against
// non-decision states (cert ≥ θ) after APSST / SITSA (book 5.4, 5.6).
#pragma once

#include "app/lab/views/qfield.h"
#include "app/lab/views/view_common.h"

namespace lab::views {

/// Q-field view options.
struct QFieldViewConfig {
  bool arrows = true;         ///< greedy-action arrows
  /// Least distance between arrows, px (× scale): smaller cells show the arrow of every k-th
  /// cell, k the smallest stride that keeps arrows this far apart (and as long).
  double arrowMinPx = 16.0;
  float alpha = 0.85f;        ///< opacity of the heat map over the map
};

/// Draws the heat map, hatching and arrows in world space.
void drawQField(const QField& field, const engine::Camera& camera, const ViewStyle& style,
                const QFieldViewConfig& config, engine::DrawList& list);

/// Legend rows of the Q-field view, with the colour bar of max Q.
void qFieldLegend(const QField& field, const ViewStyle& style, Legend& legend);

/// Draws the decision / non-decision classification of the field's cells in world space. With
/// `overQ` (the Q field is shown underneath) only the areas of decision states are outlined.
void drawDecision(const QField& field, const engine::Camera& camera, const ViewStyle& style,
                  bool overQ, engine::DrawList& list);

/// Legend rows of the decision view ("decision state (conf < θ)" …).
void decisionLegend(const QField& field, const ViewStyle& style, bool overQ, Legend& legend);

}  // namespace lab::views
