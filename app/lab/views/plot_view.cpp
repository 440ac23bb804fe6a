#include "app/lab/views/plot_view.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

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
  bool points = std::any_of(plot.series.begin(), plot.series.end(),
                            [](const Series& s) { return s.style == SeriesStyle::kPoints; });
  if (!(x0 <= x1)) x0 = 0.0, x1 = 1.0;
  if (x1 == x0) {
    // One x value: points sit in the middle, a curve starts at it.
    if (points) x0 -= 0.5;
    x1 = x0 + 1.0;
  }
  if (!plot.categories.empty()) {
    // Categories at 0 … n-1, labelled below the axis instead of ticks.
    x0 = -0.5;
    x1 = static_cast<double>(plot.categories.size()) - 0.5;
  }
  ax.xTicks = plot.categories.empty() ? niceTicks(x0, x1, 6) : std::vector<double>{};
  // Markers and interval bars at the ends stay off the frame.
  if (points && plot.categories.empty()) {
    double pad = 0.05 * (x1 - x0);
    x0 -= pad;
    x1 += pad;
    std::erase_if(ax.xTicks, [&](double t) { return t < x0 || t > x1; });
  }
  ax.xMin = x0;
  ax.xMax = x1;
  if (plot.unitRange) {
    ax.yMin = 0.0;
    ax.yMax = 1.0;
  } else {
    if (!(y0 <= y1)) y0 = 0.0, y1 = 1.0;
    // Counts and returns read against zero.
    y0 = std::min(y0, 0.0);
    y1 = std::max(y1, 0.0);
    // Bars leave room above them for the legend.
    if (!plot.categories.empty()) y1 *= 1.3;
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
  auto segment = [&](const Vec2& q, const Vec2& r) {
    for (int k = 1; k < kSamples; ++k)
      n += inside(q + (r - q) * (static_cast<double>(k) / kSamples)) ? 1 : 0;
  };
  // A line, the edges of its band, interval bars and bars: whatever the legend would hide.
  auto polyline = [&](const std::vector<double>& x, const std::vector<double>& y) {
    for (size_t i = 0; i < x.size() && i < y.size(); ++i) {
      Vec2 q = screen(x[i], y[i]);
      n += inside(q) ? 1 : 0;
      if (i + 1 < x.size() && i + 1 < y.size()) segment(q, screen(x[i + 1], y[i + 1]));
    }
  };
  double barWidth = 0.8 / static_cast<double>(std::max<size_t>(1, plot.series.size()));
  for (size_t k = 0; k < plot.series.size(); ++k) {
    const Series& s = plot.series[k];
    if (!plot.categories.empty()) {
      for (size_t i = 0; i < s.y.size(); ++i) {
        double x = static_cast<double>(i) - 0.4 + barWidth * (static_cast<double>(k) + 0.5);
        double top = i < s.hi.size() ? std::max(s.y[i], s.hi[i]) : s.y[i];
        // The whole bar, not only its middle: both sides, the middle and the top edge.
        double half = 0.5 * barWidth;
        for (double dx : {-half, 0.0, half}) segment(screen(x + dx, 0.0), screen(x + dx, top));
        segment(screen(x - half, top), screen(x + half, top));
        n += inside(screen(x, top)) ? 1 : 0;  // the whisker's cap
      }
      continue;
    }
    polyline(s.x, s.y);
    if (s.style == SeriesStyle::kLine) {
      polyline(s.x, s.lo);
      polyline(s.x, s.hi);
    } else {
      for (size_t i = 0; i < s.x.size() && i < s.lo.size() && i < s.hi.size(); ++i)
        segment(screen(s.x[i], s.lo[i]), screen(s.x[i], s.hi[i]));
    }
  }
  return n;
}

// The plot's legend entries: one per series, the band's meaning after a line's label.
std::vector<LegendEntry> legendEntries(const Plot& plot) {
  std::vector<LegendEntry> out;
  for (size_t k = 0; k < plot.series.size(); ++k) {
    const Series& s = plot.series[k];
    Swatch sw = !plot.categories.empty()          ? Swatch::kFill
                : s.style == SeriesStyle::kPoints ? Swatch::kDisc
                                                  : Swatch::kLine;
    if (s.label.empty()) continue;  // an unnamed series needs no legend entry
    bool band = !s.lo.empty() && s.style == SeriesStyle::kLine && plot.categories.empty() &&
                !plot.bandLegend.empty();
    out.emplace_back(sw, seriesColor(static_cast<int>(k)),
                     band ? s.label + " (" + plot.bandLegend + ")" : s.label);
  }
  return out;
}

// The legend as rows above the data area: each entry's top-left corner (x from `left`, rows
// from `top`, wrapped at `right`) and the rows' total height.
std::vector<Vec2> legendRows(const std::vector<LegendEntry>& entries, double left, double right,
                             double top, float t, double& height) {
  std::vector<Vec2> at;
  const double rowH = 1.4 * t, gap = 1.5 * t;
  double x = left, y = top;
  for (const LegendEntry& e : entries) {
    const double w = 2.5 * t + DrawList::measureText(e.label, t).x();
    if (x > left && x + w > right) x = left, y += rowH;
    at.emplace_back(x, y);
    x += w + gap;
  }
  height = entries.empty() ? 0.0 : y + rowH - top;
  return at;
}

// The words of a label (split at spaces, empty ones dropped).
std::vector<std::string> words(const std::string& text) {
  std::vector<std::string> out;
  for (size_t i = 0; i <= text.size();) {
    size_t j = std::min(text.find(' ', i), text.size());
    if (j > i) out.push_back(text.substr(i, j - i));
    i = j + 1;
  }
  return out;
}

// The pieces a category label may be broken between: its words, except that a part in
// parentheses stays whole up to its commas ("(20 × 12 m, goal in S1)" gives "(20 × 12 m," and
// "goal in S1)"), unless such a piece is wider than `width`, which then breaks at its spaces.
std::vector<std::string> labelPieces(const std::string& label, double width, float sizePx) {
  std::vector<std::string> pieces;
  std::string piece;
  int depth = 0;
  for (size_t i = 0; i < label.size(); ++i) {
    char c = label[i];
    depth += c == '(' ? 1 : c == ')' ? -1 : 0;
    bool breakHere = c == ' ' && (depth == 0 || (i > 0 && label[i - 1] == ','));
    if (!breakHere) {
      piece += c;
      continue;
    }
    if (!piece.empty()) pieces.push_back(piece);
    piece.clear();
  }
  if (!piece.empty()) pieces.push_back(piece);
  std::vector<std::string> out;
  for (const std::string& p : pieces) {
    if (DrawList::measureText(p, sizePx).x() <= width) {
      out.push_back(p);
      continue;
    }
    for (const std::string& w : words(p)) out.push_back(w);
  }
  return out;
}

// A bar category's label in lines no wider than `width` pixels, broken between its pieces (a
// single word wider than that keeps a line of its own).
std::vector<std::string> wrapLabel(const std::string& label, double width, float sizePx) {
  std::vector<std::string> lines;
  std::string line;
  for (const std::string& piece : labelPieces(label, width, sizePx)) {
    const std::string longer = line.empty() ? piece : line + " " + piece;
    if (!line.empty() && DrawList::measureText(longer, sizePx).x() > width) {
      lines.push_back(line);
      line = piece;
    } else {
      line = longer;
    }
  }
  if (!line.empty() || lines.empty()) lines.push_back(line);
  return lines;
}

constexpr double kLabelLine = 1.2;  // line height of wrapped category labels, in text sizes

// Lays out the bar categories' labels under the data area [f.p0, f.p1] (PlotFrame::categoryLines)
// in the tick label size, or smaller down to 60 % if a single word would not fit its share of
// the width, else upright; returns the height they take below the first line, pixels.
double layOutCategories(const Plot& plot, float sizePx, PlotFrame& f) {
  if (plot.categories.empty()) return 0.0;
  const double width = 0.92 * (f.p1.x() - f.p0.x()) / static_cast<double>(plot.categories.size());
  auto widestWord = [&](float s) {
    double w = 0.0;
    for (const std::string& c : plot.categories)
      for (const std::string& word : words(c)) w = std::max(w, DrawList::measureText(word, s).x());
    return w;
  };
  float size = sizePx;
  while (size > 0.6f * sizePx && widestWord(size) > width) size *= 0.9f;
  f.categoriesUpright = widestWord(size) > width;
  f.categoryLines.clear();
  if (f.categoriesUpright) {
    f.categorySize = 0.8f * sizePx;
    double longest = 0.0;
    for (const std::string& c : plot.categories) {
      f.categoryLines.push_back({c});
      longest = std::max(longest, DrawList::measureText(c, f.categorySize).x());
    }
    return std::max(0.0, longest - kLabelLine * f.categorySize);
  }
  f.categorySize = size;
  size_t rows = 1;
  for (const std::string& c : plot.categories) {
    f.categoryLines.push_back(wrapLabel(c, width, size));
    rows = std::max(rows, f.categoryLines.back().size());
  }
  return static_cast<double>(rows - 1) * kLabelLine * size;
}

}  // namespace

PlotFrame plotFrame(const Plot& plot, const Vec2& min, const Vec2& max, const ViewStyle& style) {
  PlotFrame f;
  f.axes = plotAxes(plot);
  const PlotAxes& ax = f.axes;
  float t = style.px(style.legendPx);
  float title = style.px(style.titlePx);
  double m = style.px(style.marginPx);
  // Layout: title on top, y tick labels and the rotated y label on the left, x below.
  double yTickW = 0.0;
  double yStep = ax.yTicks.size() > 1 ? ax.yTicks[1] - ax.yTicks[0] : 1.0;
  double xStep = ax.xTicks.size() > 1 ? ax.xTicks[1] - ax.xTicks[0] : 1.0;
  for (double v : ax.yTicks)
    yTickW = std::max(yTickW, DrawList::measureText(formatNumber(v, yStep), t).x());
  double right = plot.categories.empty()
                     ? 0.5 * DrawList::measureText(formatNumber(ax.xMax, xStep), t).x()
                     : 0.0;
  f.p0 = Vec2(min.x() + m + 1.4 * t + yTickW + 0.6 * t, min.y() + m + 1.6 * title);
  f.p1 = Vec2(max.x() - m - right, max.y() - m - 2.8 * t);
  // Bar categories whose labels do not fit their share of the width wrap onto more lines.
  f.p1.y() -= layOutCategories(plot, t, f);
  f.valid = f.p1.x() > f.p0.x() + 10 && f.p1.y() > f.p0.y() + 10;
  const std::vector<LegendEntry> entries = legendEntries(plot);
  if (!f.valid || entries.empty()) return f;
  // The legend goes into the corner of the data area that hides nothing, tried in this order;
  // if every corner hides something, into rows above the data area, which shrinks.
  Legend legend;
  for (const LegendEntry& e : entries) legend.add(e);
  const Vec2 sz = legend.size(style);
  const double pad = 0.5 * t;
  const Vec2 corners[4] = {Vec2(f.p1.x() - pad - sz.x(), f.p1.y() - pad - sz.y()),
                           Vec2(f.p0.x() + pad, f.p0.y() + pad),
                           Vec2(f.p1.x() - pad - sz.x(), f.p0.y() + pad),
                           Vec2(f.p0.x() + pad, f.p1.y() - pad - sz.y())};
  for (const Vec2& c : corners) {
    if (c.x() >= f.p0.x() && c.y() >= f.p0.y() &&
        pointsIn(plot, f.axes, f.p0, f.p1, c, c + sz) == 0) {
      f.legendAt = c;
      f.legendSize = sz;
      return f;
    }
  }
  double height = 0.0;
  legendRows(entries, f.p0.x(), f.p1.x(), f.p0.y(), t, height);
  f.legendAbove = true;
  f.legendAt = f.p0;
  f.p0.y() += height + pad;
  f.valid = f.p1.y() > f.p0.y() + 10;
  return f;
}

double barCenter(const Plot& plot, const PlotFrame& frame, size_t i, size_t k) {
  // The series share 80 % of a category's width.
  double n = static_cast<double>(std::max<size_t>(1, plot.series.size()));
  double w = 0.8 / n;
  return frame.sx(static_cast<double>(i) - 0.4 + w * (static_cast<double>(k) + 0.5));
}

namespace {

// The runs of consecutive finite points of a series, in screen coordinates.
std::vector<std::vector<Vec2>> finiteRuns(const Series& s, const PlotFrame& f) {
  std::vector<std::vector<Vec2>> runs(1);
  for (size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
    if (!std::isfinite(s.y[i])) {
      if (!runs.back().empty()) runs.emplace_back();
      continue;
    }
    runs.back().emplace_back(f.sx(s.x[i]), f.sy(s.y[i]));
  }
  if (runs.back().empty()) runs.pop_back();
  return runs;
}

// The band [lo, hi] of a series as simple polygons: split where it has no width (the seeds
// agree) or a value is missing, so that no polygon touches itself or repeats a vertex.
std::vector<std::vector<Vec2>> bandPolygons(const Series& s, const PlotFrame& f) {
  std::vector<std::vector<Vec2>> out;
  size_t n = s.x.size();
  auto finite = [&](size_t i) { return std::isfinite(s.lo[i]) && std::isfinite(s.hi[i]); };
  auto open = [&](size_t i) { return finite(i) && f.sy(s.lo[i]) - f.sy(s.hi[i]) > 1e-6; };
  size_t i = 0;
  while (i + 1 < n) {
    // A run: from a finite point through open (wide) points to the next closed or last one.
    if (!finite(i) || (!open(i) && !open(i + 1))) {
      ++i;
      continue;
    }
    size_t j = i + 1;
    while (j + 1 < n && open(j) && finite(j + 1)) ++j;
    if (!finite(j)) {
      i = j;
      continue;
    }
    std::vector<Vec2> poly;
    for (size_t k = i; k <= j; ++k) poly.emplace_back(f.sx(s.x[k]), f.sy(s.hi[k]));
    for (size_t k = j + 1; k-- > i;)
      if (!((k == i && !open(i)) || (k == j && !open(j))))
        poly.emplace_back(f.sx(s.x[k]), f.sy(s.lo[k]));
    if (poly.size() >= 3) out.push_back(std::move(poly));
    i = j;
  }
  return out;
}

// A vertical interval bar from lo to hi at screen x with caps of half-width `cap`.
void intervalBar(DrawList& list, double x, double ylo, double yhi, double cap, const Color& c,
                 float width) {
  list.line(Vec2(x, ylo), Vec2(x, yhi), c, width);
  list.line(Vec2(x - cap, ylo), Vec2(x + cap, ylo), c, width);
  list.line(Vec2(x - cap, yhi), Vec2(x + cap, yhi), c, width);
}

bool hasInterval(const Series& s, size_t i) {
  return i < s.lo.size() && i < s.hi.size() && std::isfinite(s.lo[i]) && std::isfinite(s.hi[i]);
}

// Bars (with whiskers) of a bar plot.
void drawBars(const Plot& plot, const PlotFrame& f, const ViewStyle& style, DrawList& list) {
  double w = 0.8 / static_cast<double>(std::max<size_t>(1, plot.series.size()));
  double half = 0.5 * w * (f.p1.x() - f.p0.x()) / (f.axes.xMax - f.axes.xMin);
  double base = f.sy(std::max(f.axes.yMin, 0.0));
  for (size_t k = 0; k < plot.series.size(); ++k) {
    const Series& s = plot.series[k];
    Color c = seriesColor(static_cast<int>(k));
    for (size_t i = 0; i < s.y.size() && i < plot.categories.size(); ++i) {
      if (!std::isfinite(s.y[i])) continue;
      double x = barCenter(plot, f, i, k);
      double y = f.sy(s.y[i]);
      list.rect(Vec2(x - 0.9 * half, std::min(y, base)), Vec2(x + 0.9 * half, std::max(y, base)),
                c.withAlpha(0.75f));
      if (hasInterval(s, i))
        intervalBar(list, x, f.sy(s.lo[i]), f.sy(s.hi[i]), 0.35 * half, style.ink, style.px(2.0f));
    }
  }
}

}  // namespace

void drawPlot(const Plot& plot, const Vec2& min, const Vec2& max, const ViewStyle& style,
              DrawList& list) {
  list.setSpace(Space::kScreen);
  PlotFrame f = plotFrame(plot, min, max, style);
  const PlotAxes& ax = f.axes;
  float t = style.px(style.legendPx);
  float title = style.px(style.titlePx);
  double m = style.px(style.marginPx);
  list.rect(min, max, style.background);
  if (!f.valid) return;
  const Vec2 p0 = f.p0, p1 = f.p1;
  auto sx = [&](double x) { return f.sx(x); };
  auto sy = [&](double y) { return f.sy(y); };
  double yStep = ax.yTicks.size() > 1 ? ax.yTicks[1] - ax.yTicks[0] : 1.0;
  double xStep = ax.xTicks.size() > 1 ? ax.xTicks[1] - ax.xTicks[0] : 1.0;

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
  for (size_t i = 0; i < f.categoryLines.size(); ++i) {
    const std::vector<std::string>& lines = f.categoryLines[i];
    const double x = sx(static_cast<double>(i));
    if (f.categoriesUpright) {  // read bottom to top, ending at the axis
      list.text(Vec2(x, p1.y() + 0.5 * t), lines[0], style.ink, f.categorySize, Align::kRight,
                FontStyle::kRegular, static_cast<float>(engine::kPi / 2.0));
      continue;
    }
    for (size_t k = 0; k < lines.size(); ++k)
      list.text(Vec2(x, p1.y() + 0.5 * t + kLabelLine * f.categorySize * static_cast<double>(k)),
                lines[k], style.ink, f.categorySize, Align::kTop);
  }
  list.text(Vec2(0.5 * (p0.x() + p1.x()), max.y() - m), plot.xLabel, style.ink, t, Align::kBottom);
  list.text(Vec2(min.x() + m, 0.5 * (p0.y() + p1.y())), plot.yLabel, style.ink, t, Align::kTop,
            FontStyle::kRegular, static_cast<float>(engine::kPi / 2.0));

  // Bands under all lines, then the lines, clipped to the plot area.
  list.pushClip(p0, p1);
  if (!plot.categories.empty()) drawBars(plot, f, style, list);
  std::vector<Vec2> pts;
  for (size_t k = 0; k < plot.series.size() && plot.categories.empty(); ++k) {
    const Series& s = plot.series[k];
    if (s.style != SeriesStyle::kLine) continue;
    if (s.lo.size() != s.x.size() || s.hi.size() != s.x.size() || s.x.size() < 2) continue;
    for (const std::vector<Vec2>& band : bandPolygons(s, f))
      list.polygon(band, seriesColor(static_cast<int>(k)).withAlpha(0.2f));
  }
  for (size_t k = 0; k < plot.series.size() && plot.categories.empty(); ++k) {
    const Series& s = plot.series[k];
    Color c = seriesColor(static_cast<int>(k));
    bool points = s.style == SeriesStyle::kPoints;
    if (points)
      for (size_t i = 0; i < s.x.size(); ++i)
        if (hasInterval(s, i))
          intervalBar(list, sx(s.x[i]), sy(s.lo[i]), sy(s.hi[i]), style.px(5.0f), c,
                      style.px(2.0f));
    for (const std::vector<Vec2>& run : finiteRuns(s, f)) {
      if (run.size() == 1 || points)
        for (const Vec2& q : run) list.disc(q, style.px(points ? 5.0f : 4.0f), c);
      list.polyline(run, c, style.px(points ? 1.5f : 3.0f));
    }
  }
  list.popClip();
  list.rectOutline(p0, p1, style.ink, thin);

  // The legend where plotFrame put it: a panel in a corner, or rows above the data area.
  const std::vector<LegendEntry> entries = legendEntries(plot);
  if (entries.empty()) return;
  if (!f.legendAbove) {
    Legend legend;
    for (const LegendEntry& e : entries) legend.add(e);
    legend.draw(list, f.legendAt, style);
    return;
  }
  double height = 0.0;
  const std::vector<Vec2> at = legendRows(entries, p0.x(), p1.x(), f.legendAt.y(), t, height);
  for (size_t k = 0; k < entries.size(); ++k) {
    const Vec2 mid(at[k].x(), at[k].y() + 0.7 * t);
    drawSwatch(list, entries[k], Vec2(mid.x(), mid.y() - 0.5 * t),
               Vec2(mid.x() + 2.0 * t, mid.y() + 0.5 * t), style);
    list.text(Vec2(mid.x() + 2.5 * t, mid.y()), entries[k].label, style.ink, t, Align::kLeft);
  }
}

}  // namespace lab::views
