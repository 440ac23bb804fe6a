#include "engine/map/svg_export.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "engine/io/atomic_file.h"
#include "engine/map/number_text.h"

namespace engine {

namespace {

// Colours and bands of the drawing (our choices).
constexpr const char* kPlainWall = "#404040";
constexpr const char* kStartFill = "#2ca02c";
constexpr const char* kGoalFill = "#ffc000";
constexpr double kRegionOpacity = 0.3;
constexpr double kTitleBand = 0.9;  ///< metres above the map for the title
constexpr double kScaleBand = 0.9;  ///< metres below the map for the scale bar

std::string hex(const Rgb& c) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", c[0], c[1], c[2]);
  return buf;
}

std::string xmlEscape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// Map metres -> SVG pixels (y flipped).
struct View {
  Vec2 lo, hi;
  double ppm = 40.0, margin = 0.6;
  double x(double mx) const { return (mx - lo.x() + margin) * ppm; }
  double y(double my) const { return (kTitleBand + hi.y() - my + margin) * ppm; }
  double len(double m) const { return m * ppm; }
  std::string pt(const Vec2& p) const {
    return strCat(formatFixed(x(p.x()), 2), ",", formatFixed(y(p.y()), 2));
  }
};

std::string f2(double v) { return formatFixed(v, 2); }

void bounds(const Map& map, Vec2& lo, Vec2& hi) {
  bool any = false;
  auto grow = [&](const Vec2& p) {
    if (!p.allFinite()) return;
    lo = any ? Vec2(lo.cwiseMin(p)) : p;
    hi = any ? Vec2(hi.cwiseMax(p)) : p;
    any = true;
  };
  for (const Wall& w : map.walls) {
    grow(w.a);
    grow(w.b);
  }
  for (const PointLandmark& l : map.landmarks) grow(l.pos);
  for (const auto* regions : {&map.starts, &map.goals}) {
    for (const Region& r : *regions) {
      for (const Vec2& p : r.polygon) grow(p);
      if (r.kind == Region::Kind::kDisc && std::isfinite(r.radius)) {
        grow(r.center - Vec2(r.radius, r.radius));
        grow(r.center + Vec2(r.radius, r.radius));
      }
    }
  }
  if (!any) lo = hi = Vec2::Zero();
  if (hi.x() - lo.x() < 1.0) hi.x() = lo.x() + 1.0;
  if (hi.y() - lo.y() < 1.0) hi.y() = lo.y() + 1.0;
}

std::string regionSvg(const Region& r, const View& v, const char* colour) {
  const std::string style =
      strCat(" fill=\"", colour, "\" fill-opacity=\"", formatShortest(kRegionOpacity),
             "\" stroke=\"", colour, "\" stroke-width=\"1\"/>\n");
  if (r.kind == Region::Kind::kDisc) {
    if (!r.center.allFinite() || !std::isfinite(r.radius)) return "";
    return strCat("  <circle cx=\"", f2(v.x(r.center.x())), "\" cy=\"", f2(v.y(r.center.y())),
                  "\" r=\"", f2(v.len(r.radius)), "\"", style);
  }
  std::string pts;
  for (const Vec2& p : r.polygon) {
    if (!p.allFinite()) continue;
    if (!pts.empty()) pts += " ";
    pts += v.pt(p);
  }
  return strCat("  <polygon points=\"", pts, "\"", style);
}

// The longest "nice" length (1, 2, 5 x 10^k metres) no longer than a quarter of the map width.
double scaleLength(double width) {
  const double target = std::max(width / 4.0, 0.1);
  double best = 0.1;
  for (double decade = 0.1; decade <= 1e6; decade *= 10.0) {
    for (double m : {1.0, 2.0, 5.0}) {
      if (m * decade <= target) best = m * decade;
    }
  }
  return best;
}

}  // namespace

std::string mapToSvg(const Map& map, const SvgOptions& options) {
  View v;
  bounds(map, v.lo, v.hi);
  v.ppm = options.pixelsPerMetre > 0.0 ? options.pixelsPerMetre : SvgOptions{}.pixelsPerMetre;
  v.margin = std::max(0.0, options.margin);
  const double width = v.len(v.hi.x() - v.lo.x() + 2 * v.margin);
  const double height = v.len(v.hi.y() - v.lo.y() + 2 * v.margin + kTitleBand + kScaleBand);
  const std::string font = "\" font-family=\"DejaVu Sans, sans-serif\" font-size=\"";
  std::string s = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  s += strCat("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"", f2(width), "\" height=\"",
              f2(height), "\" viewBox=\"0 0 ", f2(width), " ", f2(height), "\">\n");
  s += "  <rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  const std::string title = options.title.empty() ? map.name : options.title;
  if (title != " " && !title.empty()) {
    s += strCat("  <text x=\"", f2(v.len(v.margin)), "\" y=\"", f2(v.len(kTitleBand * 0.75)), font,
                f2(v.len(0.5)), "\" font-weight=\"bold\">", xmlEscape(title), "</text>\n");
  }
  if (options.showRegions) {
    for (const Region& r : map.starts) s += regionSvg(r, v, kStartFill);
    for (const Region& r : map.goals) s += regionSvg(r, v, kGoalFill);
  }
  // Plain walls first so coloured ones are drawn on top where they meet.
  for (int pass = 0; pass < 2; ++pass) {
    for (const Wall& w : map.walls) {
      const bool coloured = w.color >= 1 && w.color <= static_cast<int>(map.palette.size());
      if (coloured != (pass == 1) || !w.a.allFinite() || !w.b.allFinite()) continue;
      const std::string colour = coloured ? hex(map.palette[w.color - 1]) : kPlainWall;
      const double stroke = coloured ? options.colourWallWidth : options.plainWallWidth;
      s +=
          strCat("  <line class=\"wall\" x1=\"", f2(v.x(w.a.x())), "\" y1=\"", f2(v.y(w.a.y())),
                 "\" x2=\"", f2(v.x(w.b.x())), "\" y2=\"", f2(v.y(w.b.y())), "\" stroke=\"", colour,
                 "\" stroke-width=\"", f2(v.len(stroke)), "\" stroke-linecap=\"round\"/>\n");
    }
  }
  if (options.showLandmarks) {
    for (const PointLandmark& l : map.landmarks) {
      if (!l.pos.allFinite()) continue;
      const bool known = l.color >= 1 && l.color <= static_cast<int>(map.palette.size());
      const std::string colour = known ? hex(map.palette[l.color - 1]) : kPlainWall;
      const double label = 1.5 * options.landmarkRadius;
      s += strCat("  <circle class=\"landmark\" cx=\"", f2(v.x(l.pos.x())), "\" cy=\"",
                  f2(v.y(l.pos.y())), "\" r=\"", f2(v.len(options.landmarkRadius)), "\" fill=\"",
                  colour, "\" stroke=\"black\" stroke-width=\"1\"/>\n");
      s += strCat("  <text x=\"", f2(v.x(l.pos.x() + label)), "\" y=\"", f2(v.y(l.pos.y() + label)),
                  font, f2(v.len(0.25)), "\">", std::to_string(l.id), "</text>\n");
    }
  }
  if (options.showScaleBar) {
    const double len = scaleLength(v.hi.x() - v.lo.x());
    const double x0 = v.len(v.margin), x1 = x0 + v.len(len);
    const double y = height - v.len(kScaleBand * 0.45), tick = v.len(0.12);
    auto line = [](double ax, double ay, double bx, double by) {
      return strCat("  <line x1=\"", f2(ax), "\" y1=\"", f2(ay), "\" x2=\"", f2(bx), "\" y2=\"",
                    f2(by), "\" stroke=\"black\" stroke-width=\"2\"/>\n");
    };
    s += line(x0, y, x1, y);
    s += line(x0, y - tick, x0, y + tick);
    s += line(x1, y - tick, x1, y + tick);
    s += strCat("  <text x=\"", f2(x1 + v.len(0.2)), "\" y=\"", f2(y + v.len(0.12)), font,
                f2(v.len(0.35)), "\">", formatShortest(len), " m</text>\n");
  }
  return s + "</svg>\n";
}

bool saveSvg(const Map& map, const std::string& path, const SvgOptions& options,
             std::string& error) {
  return writeFileAtomic(path, mapToSvg(map, options), error);
}

}  // namespace engine
