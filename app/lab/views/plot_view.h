// The plot view: learning curves drawn with the same DrawList as the map views (title, axes,
// ticks, labels, legend, mean lines with spread bands), so they render headless as PNG too.
#pragma once

#include <vector>

#include "app/lab/views/plot_data.h"
#include "app/lab/views/view_common.h"

namespace lab::views {

/// The data ranges and ticks of a plot's axes.
struct PlotAxes {
  double xMin = 0.0, xMax = 1.0;
  double yMin = 0.0, yMax = 1.0;
  std::vector<double> xTicks;
  std::vector<double> yTicks;
};

/// Axes for the plot: x spans the data exactly; y is [0, 1] for rates, else the data (with
/// bands) widened to whole ticks and to include 0 when all values are positive.
PlotAxes plotAxes(const Plot& plot);

/// Draws the plot into the screen rectangle [min, max] (pixels).
void drawPlot(const Plot& plot, const Vec2& min, const Vec2& max, const ViewStyle& style,
              engine::DrawList& list);

}  // namespace lab::views
