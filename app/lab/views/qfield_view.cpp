#include "app/lab/views/qfield_view.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace lab::views {

using engine::DrawList;
using engine::Space;

namespace {

// Grey tile with diagonal hatching. Each cell draws the same stripes at the same phase, so the
// stripes run on seamlessly across neighbouring unknown cells.
void hatchCell(DrawList& list, const Vec2& a, double s, double cellPx, const ViewStyle& style) {
  Vec2 b = a + Vec2(s, s);
  list.tile(a, b, style.unknown);
  float w = std::max(1.0f, style.px(1.2f));
  list.line(a, b, style.hatch, w);
  if (cellPx >= 24.0) {
    list.line(Vec2(a.x(), a.y() + 0.5 * s), Vec2(a.x() + 0.5 * s, b.y()), style.hatch, w);
    list.line(Vec2(a.x() + 0.5 * s, a.y()), Vec2(b.x(), a.y() + 0.5 * s), style.hatch, w);
  }
}

// Visible cell range of the field for the camera (cells outside are skipped).
void visibleCells(const QField& f, const engine::Camera& camera, int& i0, int& i1, int& j0,
                  int& j1) {
  Vec2 lo, hi;
  camera.visibleWorld(lo, hi);
  double s = f.config.cell;
  i0 = std::max(0, static_cast<int>(std::floor((lo.x() - f.origin.x()) / s)));
  j0 = std::max(0, static_cast<int>(std::floor((lo.y() - f.origin.y()) / s)));
  i1 = std::min(f.cols, static_cast<int>(std::ceil((hi.x() - f.origin.x()) / s)));
  j1 = std::min(f.rows, static_cast<int>(std::ceil((hi.y() - f.origin.y()) / s)));
}

std::string fixed(double v, int decimals) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

}  // namespace

void drawQField(const QField& f, const engine::Camera& camera, const ViewStyle& style,
                const QFieldViewConfig& config, DrawList& list) {
  list.setSpace(Space::kWorld);
  double s = f.config.cell;
  double cellPx = camera.toPixels(s);
  double span = f.colorHigh - f.colorLow;
  int i0, i1, j0, j1;
  visibleCells(f, camera, i0, i1, j0, j1);
  for (int j = j0; j < j1; ++j)
    for (int i = i0; i < i1; ++i) {
      const QCell& c = f.at(i, j);
      Vec2 a = f.origin + s * Vec2(i, j);
      if (c.kind == CellKind::kKnown) {
        double t = span > 0.0 ? (c.maxQ - f.colorLow) / span : 1.0;
        list.tile(a, a + Vec2(s, s), viridis(t).withAlpha(config.alpha));
      } else if (c.kind == CellKind::kUnknown) {
        hatchCell(list, a, s, cellPx, style);
      }
    }
  if (!config.arrows || cellPx < config.arrowMinPx * style.scale) return;
  float w = std::max(1.0f, style.px(style.arrowPx));
  float head = static_cast<float>(std::min(0.45 * cellPx, 12.0 * style.scale));
  for (int j = j0; j < j1; ++j)
    for (int i = i0; i < i1; ++i) {
      const QCell& c = f.at(i, j);
      if (c.kind != CellKind::kKnown) continue;
      Vec2 m = f.center(i, j);
      double t = span > 0.0 ? (c.maxQ - f.colorLow) / span : 1.0;
      // White arrows on the dark end of viridis, black ones on the bright end.
      Color ink = t < 0.55 ? Color::hex(0xFFFFFF, 0.9f) : Color::hex(0x000000, 0.8f);
      if (c.tie) {
        list.disc(m, 0.12 * s, ink);
        continue;
      }
      double d = actionDirection(f, c);
      Vec2 dir(std::cos(d), std::sin(d));
      list.arrow(m - 0.36 * s * dir, m + 0.4 * s * dir, ink, w, head);
    }
}

void qFieldLegend(const QField& f, const ViewStyle& style, Legend& legend) {
  legend.section(f.config.bestHeading
                     ? "Q field (best of " + std::to_string(f.config.headings) + " headings)"
                     : "Q field (heading " + fixed(f.config.headingDeg, 0) + "°)");
  ColorBar bar{"max Q(ω, a)", f.colorLow, f.colorHigh};
  bar.clippedLow = f.colorLow > f.qMin;
  bar.clippedHigh = f.colorHigh < f.qMax;
  legend.colorBar(bar);
  legend.add(Swatch::kArrow, style.ink, "greedy action (dot: tie)");
  legend.add(Swatch::kHatch, style.unknown, "observation never visited");
  legend.add(LegendEntry{Swatch::kFill, engine::colors::kWhite, "blank: collision / outside",
                         style.panelEdge});
}

void drawDecision(const QField& f, const engine::Camera& camera, const ViewStyle& style,
                  bool overQ, DrawList& list) {
  list.setSpace(Space::kWorld);
  double s = f.config.cell;
  double cellPx = camera.toPixels(s);
  double theta = f.config.sitsa.certThreshold;
  float w = std::max(1.5f, style.px(2.0f));
  // Outlines sit inside their cell so neighbouring decision cells stay apart.
  double inset = std::min(0.25 * s, 0.5 * w / camera.zoom() + 0.04 * s);
  int i0, i1, j0, j1;
  visibleCells(f, camera, i0, i1, j0, j1);
  for (int j = j0; j < j1; ++j)
    for (int i = i0; i < i1; ++i) {
      const QCell& c = f.at(i, j);
      if (c.kind != CellKind::kKnown && c.kind != CellKind::kUnknown) continue;
      Vec2 a = f.origin + s * Vec2(i, j);
      bool decision = c.structureKnown && c.cert < theta;
      if (overQ) {
        if (decision)
          list.rectOutline(a + Vec2(inset, inset), a + Vec2(s - inset, s - inset),
                           style.decision.withAlpha(1.0f), w);
      } else if (!c.structureKnown) {
        hatchCell(list, a, s, cellPx, style);
      } else {
        list.tile(a, a + Vec2(s, s), decision ? style.decision : style.nonDecision);
      }
    }
}

void decisionLegend(const QField& f, const ViewStyle& style, bool overQ, Legend& legend) {
  std::string theta = fixed(f.config.sitsa.certThreshold, 2);
  legend.section("Decision states (APSST)");
  if (overQ) {
    legend.add(Swatch::kOutline, style.decision.withAlpha(1.0f),
               "decision state (conf < " + theta + ")");
    legend.text("unmarked: non-decision (conf ≥ " + theta + ")", style.ink);
  } else {
    legend.add(Swatch::kFill, style.decision, "decision state (conf < " + theta + ")");
    legend.add(Swatch::kFill, style.nonDecision, "non-decision (conf ≥ " + theta + ")");
    legend.add(Swatch::kHatch, style.unknown, "structure never visited");
  }
  legend.text("conf of structures with ≥ " + std::to_string(f.config.sitsa.minSamples) +
                  " samples",
              style.ink);
}

}  // namespace lab::views
