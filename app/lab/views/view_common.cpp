#include "app/lab/views/view_common.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

namespace lab::views {

using engine::Align;
using engine::DrawList;
using engine::FontStyle;
using engine::Space;

Color paletteColor(const std::vector<engine::Rgb>& palette, int color, const Color& fallback) {
  if (color < 1 || color > static_cast<int>(palette.size())) return fallback;
  const engine::Rgb& c = palette[static_cast<size_t>(color - 1)];
  return Color::rgb8(c[0], c[1], c[2]);
}

Color viridis(double t) {
  // Viridis (van der Walt & Smith, matplotlib) sampled at nine equally spaced stops.
  static constexpr std::array<uint32_t, 9> kStops = {0x440154, 0x472C7A, 0x3B518B,
                                                     0x2C718E, 0x21908D, 0x27AD81,
                                                     0x5CC863, 0xAADC32, 0xFDE725};
  double x = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0) * (kStops.size() - 1);
  size_t i = std::min(static_cast<size_t>(x), kStops.size() - 2);
  float f = static_cast<float>(x - static_cast<double>(i));
  return Color::lerp(Color::hex(kStops[i]), Color::hex(kStops[i + 1]), f);
}

Color seriesColor(int i) {
  // Okabe & Ito's qualitative palette, yellow last (weak on white).
  static constexpr std::array<uint32_t, kSeriesColors> kColors = {
      0x0072B2, 0xD55E00, 0x009E73, 0xCC79A7, 0xE69F00, 0x56B4E9, 0x000000, 0xF0E442};
  int n = static_cast<int>(kColors.size());
  return Color::hex(kColors[static_cast<size_t>(((i % n) + n) % n)]);
}

double niceNumber(double x, bool round) {
  if (!(x > 0.0) || !std::isfinite(x)) return 1.0;
  double e = std::floor(std::log10(x));
  double p = std::pow(10.0, e);
  double f = x / p;
  double nf;
  if (round)
    nf = f < 1.5 ? 1.0 : f < 3.0 ? 2.0 : f < 7.0 ? 5.0 : 10.0;
  else
    nf = f <= 1.0 ? 1.0 : f <= 2.0 ? 2.0 : f <= 5.0 ? 5.0 : 10.0;
  return nf * p;
}

std::vector<double> niceTicks(double lo, double hi, int count) {
  std::vector<double> ticks;
  if (!(hi > lo) || count < 2) {
    ticks.push_back(lo);
    return ticks;
  }
  double step = niceNumber((hi - lo) / (count - 1), true);
  double first = std::ceil(lo / step - 1e-9);
  for (double k = first; k * step <= hi + step * 1e-9; k += 1.0) {
    double v = k * step;
    // Snap tiny floating-point residues (e.g. 3e-17) to zero.
    ticks.push_back(std::abs(v) < step * 1e-9 ? 0.0 : v);
  }
  return ticks;
}

std::string formatNumber(double v, double step) {
  char buf[64];
  int decimals = 0;
  if (step > 0.0 && step < 1.0)
    decimals = std::min(6, static_cast<int>(std::ceil(-std::log10(step) - 1e-9)));
  if (std::abs(v) >= 1e6)
    std::snprintf(buf, sizeof buf, "%.3g", v);
  else
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  std::string s = buf;
  if (s == "-0" || s.rfind("-0.", 0) == 0) {
    // Keep a true negative like -0.5, drop the sign of a rounded zero.
    bool allZero = s.find_first_not_of("-0.") == std::string::npos;
    if (allZero) s.erase(0, 1);
  }
  return s;
}

// ---------------------------------------------------------------------------------------------
// Legend

void Legend::section(const std::string& title) {
  Item it;
  it.kind = Kind::kTitle;
  it.entry.label = title;
  items_.push_back(it);
}

void Legend::add(const LegendEntry& entry) {
  Item it;
  it.kind = Kind::kEntry;
  it.entry = entry;
  items_.push_back(it);
}

void Legend::add(Swatch swatch, const Color& color, const std::string& label) {
  add(LegendEntry{swatch, color, label});
}

void Legend::colorBar(const ColorBar& bar) {
  Item it;
  it.kind = Kind::kBar;
  it.bar = bar;
  items_.push_back(it);
}

void Legend::text(const std::string& line, const Color& color, bool bold) {
  Item it;
  it.kind = bold ? Kind::kBoldText : Kind::kText;
  it.entry.label = line;
  it.entry.color = color;
  items_.push_back(it);
}

void Legend::boxes(const std::vector<Color>& fills, const std::vector<std::string>& labels) {
  Item it;
  it.kind = Kind::kBoxes;
  it.entry.strip = fills;
  it.labels = labels;
  it.labels.resize(fills.size());
  items_.push_back(it);
}

float Legend::itemHeight(const Item& item, const ViewStyle& style) const {
  float t = style.px(style.legendPx);
  switch (item.kind) {
    case Kind::kTitle: return 1.6f * t;
    case Kind::kEntry: return 1.45f * t;
    case Kind::kBar: return 1.45f * t + 1.1f * t + 1.3f * t;
    case Kind::kBoxes: return 1.9f * t;
    case Kind::kText:
    case Kind::kBoldText: {
      float lines = static_cast<float>(std::count(item.entry.label.begin(),
                                                  item.entry.label.end(), '\n') + 1);
      return 1.35f * t * lines;
    }
  }
  return t;
}

Vec2 Legend::size(const ViewStyle& style) const {
  float t = style.px(style.legendPx);
  float m = style.px(style.marginPx);
  double w = 0.0, h = 0.0;
  for (const Item& it : items_) {
    double rowW = 0.0;
    switch (it.kind) {
      case Kind::kTitle:
        rowW = DrawList::measureText(it.entry.label, t, FontStyle::kBold).x();
        break;
      case Kind::kEntry:
        rowW = 2.0 * t + 0.5 * t + DrawList::measureText(it.entry.label, t).x();
        break;
      case Kind::kBar:
        rowW = std::max<double>(style.px(style.colorBarPx),
                                DrawList::measureText(it.bar.label, t).x());
        break;
      case Kind::kText:
        rowW = DrawList::measureText(it.entry.label, t).x();
        break;
      case Kind::kBoxes:
        rowW = 1.6 * t * static_cast<double>(it.entry.strip.size());
        break;
      case Kind::kBoldText:
        rowW = DrawList::measureText(it.entry.label, t, FontStyle::kBold).x();
        break;
    }
    w = std::max(w, rowW);
    h += itemHeight(it, style);
  }
  return Vec2(w + 2.0 * m, h + 2.0 * m);
}

void drawSwatch(DrawList& list, const LegendEntry& e, const Vec2& min, const Vec2& max,
                const ViewStyle& style) {
  Vec2 mid = 0.5 * (min + max);
  float line = style.px(style.outlinePx);
  switch (e.swatch) {
    case Swatch::kFill:
      list.rect(min, max, e.color);
      if (e.edge.a > 0.0f) list.rectOutline(min, max, e.edge, line);
      break;
    case Swatch::kLine:
      list.line(Vec2(min.x(), mid.y()), Vec2(max.x(), mid.y()), e.color, style.px(style.wallPx),
                engine::LineCap::kRound);
      break;
    case Swatch::kFaint:
      list.line(Vec2(min.x(), mid.y()), Vec2(max.x(), mid.y()), e.color,
                std::max(1.0f, style.px(style.laserPx * 1.5f)));
      break;
    case Swatch::kDisc:
      list.disc(mid, 0.4 * (max.y() - min.y()), e.color);
      list.circle(mid, 0.4 * (max.y() - min.y()), e.edge.a > 0.0f ? e.edge : style.ink,
                  0.6f * line);
      break;
    case Swatch::kArrow:
      list.arrow(Vec2(min.x(), mid.y()), Vec2(max.x(), mid.y()), e.color,
                 style.px(style.arrowPx), 0.45f * static_cast<float>(max.y() - min.y()));
      break;
    case Swatch::kHatch: {
      list.rect(min, max, e.color);
      list.pushClip(min, max);
      double s = max.y() - min.y();
      for (int k = -2; k <= 2; ++k) {
        double o = k * 0.4 * s;
        list.line(Vec2(min.x() + o, max.y()), Vec2(min.x() + o + s, min.y()), style.hatch,
                  std::max(1.0f, 0.5f * line));
      }
      list.popClip();
      break;
    }
    case Swatch::kOutline:
      list.rectOutline(min, max, e.color, line);
      break;
    case Swatch::kStrip: {
      size_t n = std::max<size_t>(1, e.strip.size());
      double w = (max.x() - min.x()) / static_cast<double>(n);
      for (size_t i = 0; i < e.strip.size(); ++i)
        list.tile(Vec2(min.x() + w * static_cast<double>(i), min.y()),
                  Vec2(min.x() + w * static_cast<double>(i + 1), max.y()), e.strip[i]);
      break;
    }
  }
}

void Legend::draw(DrawList& list, const Vec2& topLeft, const ViewStyle& style,
                  double minWidth, DrawList* texts) const {
  if (items_.empty()) return;
  Space saved = list.space();
  list.setSpace(Space::kScreen);
  DrawList& words = texts ? *texts : list;
  Space savedWords = words.space();
  words.setSpace(Space::kScreen);
  float t = style.px(style.legendPx);
  float m = style.px(style.marginPx);
  Vec2 sz = size(style);
  sz.x() = std::max(sz.x(), minWidth);
  list.rect(topLeft, topLeft + sz, style.panel);
  list.rectOutline(topLeft, topLeft + sz, style.panelEdge, std::max(1.0f, style.px(1.0f)));
  double x = topLeft.x() + m;
  double y = topLeft.y() + m;
  for (const Item& it : items_) {
    float h = itemHeight(it, style);
    double mid = y + 0.5 * h;
    switch (it.kind) {
      case Kind::kTitle:
        words.text(Vec2(x, y + 0.55 * h), it.entry.label, style.ink, t, Align::kLeft,
                  FontStyle::kBold);
        break;
      case Kind::kEntry: {
        Vec2 a(x, mid - 0.5 * t), b(x + 2.0 * t, mid + 0.5 * t);
        drawSwatch(list, it.entry, a, b, style);
        words.text(Vec2(x + 2.5 * t, mid), it.entry.label, style.ink, t, Align::kLeft);
        break;
      }
      case Kind::kBar: {
        double bw = style.px(style.colorBarPx);
        words.text(Vec2(x, y + 0.7 * t), it.bar.label, style.ink, t, Align::kLeft);
        double by = y + 1.45 * t;
        constexpr int kSteps = 48;
        for (int i = 0; i < kSteps; ++i) {
          double x0 = x + bw * i / kSteps, x1 = x + bw * (i + 1) / kSteps;
          list.tile(Vec2(x0, by), Vec2(x1, by + 1.1 * t), viridis((i + 0.5) / kSteps));
        }
        list.rectOutline(Vec2(x, by), Vec2(x + bw, by + 1.1 * t), style.panelEdge,
                         std::max(1.0f, style.px(1.0f)));
        double step = std::max(std::abs(it.bar.hi - it.bar.lo), 1e-9) / 10.0;
        double ty = by + 1.1 * t + 0.15 * t;
        std::string lo = formatNumber(it.bar.lo, step), hi = formatNumber(it.bar.hi, step);
        if (it.bar.clippedLow) lo.insert(0, "≤ ");
        if (it.bar.clippedHigh) hi.insert(0, "≥ ");
        words.text(Vec2(x, ty), lo, style.ink, 0.9f * t, Align::kTopLeft);
        words.text(Vec2(x + bw, ty), hi, style.ink, 0.9f * t, Align::kTopRight);
        break;
      }
      case Kind::kBoxes:
        for (size_t i = 0; i < it.entry.strip.size(); ++i) {
          const Color& f = it.entry.strip[i];
          Vec2 a(x + 1.6 * t * static_cast<double>(i), mid - 0.7 * t);
          Vec2 b = a + Vec2(1.4 * t, 1.4 * t);
          list.rect(a, b, f);
          list.rectOutline(a, b, style.ink, std::max(1.0f, style.px(1.2f)));
          // Dark text on light fills, white on dark ones (perceived luminance).
          float lum = 0.299f * f.r + 0.587f * f.g + 0.114f * f.b;
          Color ink = f.a < 0.5f || lum > 0.55f ? style.ink : engine::colors::kWhite;
          words.text(0.5 * (a + b), it.labels[i], ink, 0.85f * t, Align::kCenter,
                    FontStyle::kBold);
        }
        break;
      case Kind::kText:
      case Kind::kBoldText:
        words.text(Vec2(x, y + 0.15 * t), it.entry.label, it.entry.color, t, Align::kTopLeft,
                  it.kind == Kind::kBoldText ? FontStyle::kBold : FontStyle::kRegular);
        break;
    }
    y += h;
  }
  words.setSpace(savedWords);
  list.setSpace(saved);
}

void labelBox(DrawList& list, const Vec2& pos, const std::string& text, float sizePx,
              const Color& color, const Color& box, Align align, FontStyle font) {
  Space saved = list.space();
  list.setSpace(Space::kScreen);
  Vec2 sz = DrawList::measureText(text, sizePx, font);
  double pad = 0.3 * sizePx;
  // The box's top-left from the alignment point (columns: left, centre, right).
  int col = static_cast<int>(align) % 3, row = std::min(2, static_cast<int>(align) / 3);
  double x0 = pos.x() - (col == 0 ? 0.0 : col == 1 ? 0.5 * sz.x() : sz.x());
  double y0 = pos.y() - (row == 0 ? 0.0 : row == 1 ? 0.5 * sz.y() : sz.y());
  list.rect(Vec2(x0 - pad, y0 - pad), Vec2(x0 + sz.x() + pad, y0 + sz.y() + pad), box);
  list.text(Vec2(x0, y0), text, color, sizePx, Align::kTopLeft, font);
  list.setSpace(saved);
}

}  // namespace lab::views
