#include "app/lab/views/plot_view.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lab::views {

using engine::Align;
using engine::DrawList;
using engine::FontStyle;
using engine::Space;

PlotAxes plotAxes(const Plot& plot) {
  PlotAxes ax;
  double inf = std::numeric_limits<double>::infinity();
  double x0 = inf, x1 = -inf, y0 = inf, y1 = -inf;
  for (const Series& s : plot.series) {
    for (double x : s.x) {
      x0 = std::min(x0, x);
      x1 = std::max(x1, x);
    }
    for (const auto* v : {&s.y, &s.lo, &s.hi})
      for (double y : *v)
        if (std::isfinite(y)) {
          y0 = std::min(y0, y);
          y1 = std::max(y1, y);
        }
  }
  if (!(x0 <= x1)) x0 = 0.0, x1 = 1.0;
  if (x1 == x0) x1 = x0 + 1.0;
  ax.xMin = x0;
  ax.xMax = x1;
  ax.xTicks = niceTicks(x0, x1, 6);
  if (plot.unitRange) {
    ax.yMin = 0.0;
    ax.yMax = 1.0;
  } else {
    if (!(y0 <= y1)) y0 = 0.0, y1 = 1.0;
    // Counts and returns read against zero.
    y0 = std::min(y0, 0.0);
    y1 = std::max(y1, 0.0);
    if (y1 == y0) y1 = y0 + 1.0;
    double step = niceNumber((y1 - y0) / 5.0, true);
    ax.yMin = std::floor(y0 / step + 1e-9) * step;
    ax.yMax = std::ceil(y1 / step - 1e-9) * step;
  }
  ax.yTicks = niceTicks(ax.yMin, ax.yMax, 6);
  return ax;
}

namespace {

// How many of the plot's points fall into the screen box [a, b].
int pointsIn(const Plot& plot, const PlotAxes& ax, const Vec2& p0, const Vec2& p1, const Vec2& a,
             const Vec2& b) {
  // Points along the lines, not only their vertices: a box over a straight stretch between two
  // far-apart evaluations would hide the curve too.
  constexpr int kSamples = 16;
  auto screen = [&](double x, double y) {
    return Vec2(p0.x() + (x - ax.xMin) / (ax.xMax - ax.xMin) * (p1.x() - p0.x()),
                p1.y() - (y - ax.yMin) / (ax.yMax - ax.yMin) * (p1.y() - p0.y()));
  };
  auto inside = [&](const Vec2& q) {
    return q.x() >= a.x() && q.x() <= b.x() && q.y() >= a.y() && q.y() <= b.y();
  };
  int n = 0;
  for (const Series& s : plot.series)
    for (size_t i = 0; i < s.x.size(); ++i) {
      Vec2 q = screen(s.x[i], s.y[i]);
      n += inside(q) ? 1 : 0;
      if (i + 1 == s.x.size()) continue;
      Vec2 r = screen(s.x[i + 1], s.y[i + 1]);
      for (int k = 1; k < kSamples; ++k)
        n += inside(q + (r - q) * (static_cast<double>(k) / kSamples)) ? 1 : 0;
    }
  return n;
}

}  // namespace

void drawPlot(const Plot& plot, const Vec2& min, const Vec2& max, const ViewStyle& style,
              DrawList& list) {
  list.setSpace(Space::kScreen);
  PlotAxes ax = plotAxes(plot);
  float t = style.px(style.legendPx);
  float title = style.px(style.titlePx);
  double m = style.px(style.marginPx);
  list.rect(min, max, style.background);

  // Layout: title on top, y tick labels and the rotated y label on the left, x below.
  double yTickW = 0.0;
  double yStep = ax.yTicks.size() > 1 ? ax.yTicks[1] - ax.yTicks[0] : 1.0;
  double xStep = ax.xTicks.size() > 1 ? ax.xTicks[1] - ax.xTicks[0] : 1.0;
  for (double v : ax.yTicks)
    yTickW = std::max(yTickW, DrawList::measureText(formatNumber(v, yStep), t).x());
  Vec2 p0(min.x() + m + 1.4 * t + yTickW + 0.6 * t, min.y() + m + 1.6 * title);
  Vec2 p1(max.x() - m - 0.5 * DrawList::measureText(formatNumber(ax.xMax, xStep), t).x(),
          max.y() - m - 2.8 * t);
  if (p1.x() <= p0.x() + 10 || p1.y() <= p0.y() + 10) return;
  auto sx = [&](double x) {
    return p0.x() + (x - ax.xMin) / (ax.xMax - ax.xMin) * (p1.x() - p0.x());
  };
  auto sy = [&](double y) {
    return p1.y() - (y - ax.yMin) / (ax.yMax - ax.yMin) * (p1.y() - p0.y());
  };

  list.text(Vec2(0.5 * (p0.x() + p1.x()), min.y() + m), plot.title, style.ink, title, Align::kTop,
            FontStyle::kBold);
  // Grid, ticks and tick labels.
  float thin = std::max(1.0f, style.px(1.0f));
  for (double v : ax.yTicks) {
    double y = sy(v);
    list.line(Vec2(p0.x(), y), Vec2(p1.x(), y), style.grid, thin);
    list.line(Vec2(p0.x() - 0.4 * t, y), Vec2(p0.x(), y), style.ink, thin);
    list.text(Vec2(p0.x() - 0.6 * t, y), formatNumber(v, yStep), style.ink, t, Align::kRight);
  }
  for (double v : ax.xTicks) {
    double x = sx(v);
    list.line(Vec2(x, p0.y()), Vec2(x, p1.y()), style.grid, thin);
    list.line(Vec2(x, p1.y()), Vec2(x, p1.y() + 0.4 * t), style.ink, thin);
    list.text(Vec2(x, p1.y() + 0.5 * t), formatNumber(v, xStep), style.ink, t, Align::kTop);
  }
  list.text(Vec2(0.5 * (p0.x() + p1.x()), max.y() - m), plot.xLabel, style.ink, t,
            Align::kBottom);
  list.text(Vec2(min.x() + m, 0.5 * (p0.y() + p1.y())), plot.yLabel, style.ink, t, Align::kTop,
            FontStyle::kRegular, static_cast<float>(engine::kPi / 2.0));

  // Bands under all lines, then the lines, clipped to the plot area.
  list.pushClip(p0, p1);
  std::vector<Vec2> pts;
  for (size_t k = 0; k < plot.series.size(); ++k) {
    const Series& s = plot.series[k];
    if (s.lo.size() != s.x.size() || s.hi.size() != s.x.size() || s.x.size() < 2) continue;
    pts.clear();
    for (size_t i = 0; i < s.x.size(); ++i) pts.emplace_back(sx(s.x[i]), sy(s.hi[i]));
    for (size_t i = s.x.size(); i-- > 0;) pts.emplace_back(sx(s.x[i]), sy(s.lo[i]));
    list.polygon(pts, seriesColor(static_cast<int>(k)).withAlpha(0.2f));
  }
  for (size_t k = 0; k < plot.series.size(); ++k) {
    const Series& s = plot.series[k];
    pts.clear();
    for (size_t i = 0; i < s.x.size(); ++i) pts.emplace_back(sx(s.x[i]), sy(s.y[i]));
    Color c = seriesColor(static_cast<int>(k));
    if (pts.size() == 1) list.disc(pts[0], style.px(4.0f), c);
    list.polyline(pts, c, style.px(3.0f));
  }
  list.popClip();
  list.rectOutline(p0, p1, style.ink, thin);

  // The legend goes into the corner of the plot area that hides the fewest points.
  Legend legend;
  for (size_t k = 0; k < plot.series.size(); ++k) {
    const Series& s = plot.series[k];
    legend.add(Swatch::kLine, seriesColor(static_cast<int>(k)),
               s.lo.empty() ? s.label : s.label + " (mean ± sd)");
  }
  if (legend.empty()) return;
  Vec2 sz = legend.size(style);
  double pad = 0.5 * t;
  Vec2 corners[4] = {Vec2(p1.x() - pad - sz.x(), p1.y() - pad - sz.y()),
                     Vec2(p0.x() + pad, p0.y() + pad), Vec2(p1.x() - pad - sz.x(), p0.y() + pad),
                     Vec2(p0.x() + pad, p1.y() - pad - sz.y())};
  int best = 0, bestCount = std::numeric_limits<int>::max();
  for (int c = 0; c < 4; ++c) {
    int n = pointsIn(plot, ax, p0, p1, corners[c], corners[c] + sz);
    if (n < bestCount) best = c, bestCount = n;
  }
  legend.draw(list, corners[best], style);
}

}  // namespace lab::views
