// What every view shares: the style (pixel sizes times one UI scale factor, so a lecture hall
// can read the picture from the back), the legend panel, the perceptually ordered colour map and
// "nice" tick steps. Views only fill engine::DrawList; they never touch GL.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "engine/map/map.h"
#include "engine/render/draw_list.h"

namespace lab::views {

using engine::Color;
using engine::Vec2;

/// Sizes (pixels before scaling) and colours of all views (our choices).
struct ViewStyle {
  float scale = 1.0f;          ///< global UI scale: multiplies every pixel size below
  float wallPx = 4.0f;         ///< wall line width
  float gridPx = 1.0f;         ///< 1 m grid line width
  float outlinePx = 2.5f;      ///< robot, region and swatch outlines
  float trailPx = 3.0f;        ///< robot trail width
  float rayPx = 2.5f;          ///< colour-view ray width
  float laserPx = 1.0f;        ///< laser beam width
  float highlightPx = 10.0f;   ///< halo width of perceived segments
  float arrowPx = 1.5f;        ///< Q-field arrow width
  float textPx = 16.0f;        ///< labels in the scene
  float legendPx = 17.0f;      ///< legend text
  float captionPx = 19.0f;     ///< captions (RLPR bits, colour sequence)
  float titlePx = 26.0f;       ///< titles (plots, title cards)
  float marginPx = 12.0f;      ///< padding of panels and boxes
  float colorBarPx = 220.0f;   ///< length of a legend colour bar
  Color background = Color::hex(0xFFFFFF);
  Color ink = Color::hex(0x1A1A1A);             ///< text and axes
  Color plainWall = Color::hex(0x4A4A4A);       ///< walls without a landmark colour
  Color grid = Color::hex(0x000000, 0.09f);
  Color start = Color::hex(0x2CA02C, 0.16f);
  Color startEdge = Color::hex(0x2CA02C, 0.55f);
  Color goal = Color::hex(0xFFB000, 0.30f);
  Color goalEdge = Color::hex(0xC07800, 0.85f);
  Color robot = Color::hex(0x1F4E9A);
  Color robotFill = Color::hex(0x9DB9E8);
  Color trail = Color::hex(0x1F4E9A);
  Color laser = Color::hex(0xD62728, 0.22f);
  Color extracted = Color::hex(0xD62728);
  Color highlight = Color::hex(0x000000, 0.22f);   ///< halo of perceived segments
  Color occupied = Color::hex(0x4B5E8C, 0.38f);    ///< occupied RLPR regions (no palette hue)
  Color regionEdge = Color::hex(0x2B3650, 0.8f);
  Color unknown = Color::hex(0xB4B4B4, 0.85f);  ///< never-visited observations (hatched)
  Color hatch = Color::hex(0x6E6E6E, 0.9f);
  Color decision = Color::hex(0xE4572E, 0.75f);     ///< decision states (cert < θ)
  Color nonDecision = Color::hex(0x3C8DBC, 0.55f);  ///< non-decision states (cert ≥ θ)
  Color panel = Color::hex(0xFFFFFF, 0.92f);        ///< legend panel background
  Color panelEdge = Color::hex(0x000000, 0.25f);

  /// A pixel size scaled by the UI scale factor.
  float px(float v) const { return v * scale; }
};

/// The colour of palette index `color` (1..C) of a map palette, or `fallback` for 0 and indices
/// outside the palette.
Color paletteColor(const std::vector<engine::Rgb>& palette, int color,
                   const Color& fallback);

/// Viridis (perceptually ordered, colour-blind safe): t in [0, 1] (clamped), dark blue to yellow.
Color viridis(double t);

/// The colours of plot series and compared runs (Okabe-Ito, colour-blind safe); i wraps around.
Color seriesColor(int i);
/// How many distinct colours seriesColor gives before it repeats.
inline constexpr size_t kSeriesColors = 8;

/// The "nice" number (1, 2 or 5 times a power of ten) nearest to x > 0 (round) or not below it.
double niceNumber(double x, bool round);

/// Tick positions covering [lo, hi] with about `count` ticks at a nice step.
std::vector<double> niceTicks(double lo, double hi, int count);

/// A number as short text for ticks and captions ("0.25", "1500", "-3").
std::string formatNumber(double v, double step);

/// How a legend entry's swatch looks.
enum class Swatch {
  kFill,     ///< a filled square
  kLine,     ///< a thick horizontal line
  kFaint,    ///< a thin line
  kDisc,     ///< a filled disc with an outline
  kArrow,    ///< an arrow
  kHatch,    ///< a grey square with diagonal hatching
  kOutline,  ///< an outlined square
  kStrip,    ///< side-by-side bars of the entry's strip colours (a palette)
};

/// One row of a legend.
struct LegendEntry {
  LegendEntry() = default;
  /// A row with a swatch, its colour, the label and an optional outline colour.
  LegendEntry(Swatch s, const Color& c, std::string text,
              const Color& outline = engine::colors::kTransparent)
      : swatch(s), color(c), label(std::move(text)), edge(outline) {}

  Swatch swatch = Swatch::kFill;
  Color color;
  std::string label;
  Color edge = engine::colors::kTransparent;  ///< outline of kFill / kDisc swatches
  std::vector<Color> strip;                   ///< colours of a kStrip swatch
};

/// A colour bar in the legend: the colour map from lo (bottom) to hi (top).
struct ColorBar {
  std::string label;
  double lo = 0.0;
  double hi = 1.0;
  bool clippedLow = false;   ///< values below lo exist (shown with lo's colour): "≤ lo"
  bool clippedHigh = false;  ///< values above hi exist (shown with hi's colour): "≥ hi"
};

/// Draws `entry`'s swatch into the screen box [min, max] (pixels).
void drawSwatch(engine::DrawList& list, const LegendEntry& entry, const Vec2& min, const Vec2& max,
                const ViewStyle& style);

/// The legend panel: titled sections of swatch rows and optional colour bars, stacked.
class Legend {
 public:
  /// Starts a new section with a bold title.
  void section(const std::string& title);
  /// Adds a row to the current section.
  void add(const LegendEntry& entry);
  /// Adds a row with a swatch of one colour.
  void add(Swatch swatch, const Color& color, const std::string& label);
  /// Adds a colour bar to the current section.
  void colorBar(const ColorBar& bar);
  /// Adds free text lines (captions) to the current section.
  void text(const std::string& line, const Color& color, bool bold = false);
  /// Adds a row of boxes filled with `fills`, each showing its label (e.g. a colour sequence).
  void boxes(const std::vector<Color>& fills, const std::vector<std::string>& labels);
  /// True if nothing was added.
  bool empty() const { return items_.empty(); }
  /// Width and height in pixels of the panel draw() fills.
  Vec2 size(const ViewStyle& style) const;
  /// Draws the panel in screen space with its top-left corner at topLeft (restores the space);
  /// the box is at least minWidth pixels wide. With `texts` the labels go there instead, for
  /// the caller to append on top (one draw call for the text of many panels).
  void draw(engine::DrawList& list, const Vec2& topLeft, const ViewStyle& style,
            double minWidth = 0.0, engine::DrawList* texts = nullptr) const;

 private:
  enum class Kind { kTitle, kEntry, kBar, kText, kBoldText, kBoxes };
  struct Item {
    Kind kind = Kind::kEntry;
    LegendEntry entry;
    ColorBar bar;
    std::vector<std::string> labels;  ///< kBoxes: one per entry.strip colour
  };
  float itemHeight(const Item& item, const ViewStyle& style) const;
  std::vector<Item> items_;
};

/// Draws a swatch into the box [min, max] (screen pixels).
void drawSwatch(engine::DrawList& list, const LegendEntry& entry, const Vec2& min,
                const Vec2& max, const ViewStyle& style);

/// A text with a translucent background box (screen space), e.g. a caption over the scene.
void labelBox(engine::DrawList& list, const Vec2& pos, const std::string& text, float sizePx,
              const Color& color, const Color& box, engine::Align align,
              engine::FontStyle font = engine::FontStyle::kRegular);

}  // namespace lab::views
