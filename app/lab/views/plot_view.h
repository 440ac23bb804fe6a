// The plot view: learning curves, level plots with interval bars and bar plots, drawn with the
// same DrawList as the map views (title, axes, ticks, labels, legend, bands), so they render
// headless as PNG too.
#pragma once

#include <string>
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

/// Axes for the plot: x spans the data exactly (widened by 5 % each side when a series is
/// drawn as points, [-0.5, n - 0.5] without ticks for n bar categories); y is [0, 1] for rates,
/// else the data (with bands) widened to whole ticks and to include 0.
PlotAxes plotAxes(const Plot& plot);

/// Where the data area of a plot lands on screen.
struct PlotFrame {
  PlotAxes axes;
  Vec2 p0, p1;         ///< top-left and bottom-right corners of the data area, pixels
  bool valid = false;  ///< false if the rectangle is too small to draw into
  /// True if the legend is laid out in rows above the data area: in any corner of it, the
  /// legend would hide part of a line, band, bar or interval.
  bool legendAbove = false;
  Vec2 legendAt;       ///< top-left corner of the legend, pixels
  Vec2 legendSize;     ///< its width and height when in a corner (legendAbove false), pixels
  /// Bar plots: each category's label in lines that fit its share of the width (one whole line
  /// when upright), in text size categorySize; upright (read bottom to top) when a single word
  /// would not fit beside its neighbours even at 60 % of the tick label size.
  std::vector<std::vector<std::string>> categoryLines;
  float categorySize = 0.0f;
  bool categoriesUpright = false;
  /// Screen x (pixels) of data x.
  double sx(double x) const {
    return p0.x() + (x - axes.xMin) / (axes.xMax - axes.xMin) * (p1.x() - p0.x());
  }
  /// Screen y (pixels) of data y.
  double sy(double y) const {
    return p1.y() - (y - axes.yMin) / (axes.yMax - axes.yMin) * (p1.y() - p0.y());
  }
};

/// The layout drawPlot uses for the screen rectangle [min, max] (title, tick labels, axis
/// titles around the data area).
PlotFrame plotFrame(const Plot& plot, const Vec2& min, const Vec2& max, const ViewStyle& style);

/// Screen x (pixels) of the centre of series k's bar in category i of a bar plot.
double barCenter(const Plot& plot, const PlotFrame& frame, size_t i, size_t k);

/// Draws the plot into the screen rectangle [min, max] (pixels): lines over their bands,
/// points with interval bars, or bars with whiskers; the legend in a corner of the data area
/// where it hides nothing, else in rows above it (PlotFrame::legendAbove).
void drawPlot(const Plot& plot, const Vec2& min, const Vec2& max, const ViewStyle& style,
              engine::DrawList& list);

}  // namespace lab::views
