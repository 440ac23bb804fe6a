// Text of the embedded DejaVu fonts: metrics and layout on the CPU (no GL), and a glyph atlas
// baked with stb_truetype at several pixel sizes so that 11-64 px text is crisp.
// Font sizes are pixel heights (ascent - descent), as in stb_truetype and Dear ImGui.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "engine/render/draw_list.h"

namespace engine {

/// The codepoints that are laid out and baked: Latin-1, Greek, and symbols used by the views
/// (± ≥ ≤ ∞ → ← ↑ ↓ ⊥ − × · … ≈ ≠ ∈ √ Σ). Sorted ascending. Others render as '?'.
std::span<const char32_t> textCodepoints();

/// Decodes the UTF-8 codepoint at s[i] and advances i; malformed bytes give U+FFFD.
char32_t decodeUtf8(std::string_view s, size_t& i);

/// Metrics of the two embedded faces, parsed once and immutable afterwards (thread-safe).
/// All lengths are for a font of size 1 px: multiply by the size in pixels.
class FontMetrics {
 public:
  /// The shared instance.
  static const FontMetrics& get();

  /// True if the face has a glyph of its own for cp (whether or not it is baked).
  bool hasGlyph(FontStyle style, char32_t cp) const;
  /// Index of cp in textCodepoints(), or of '?' if it is not there.
  int glyphIndex(char32_t cp) const;
  /// Horizontal advance of a glyph.
  float advance(FontStyle style, int glyph) const;
  /// Kerning adjustment between two consecutive glyphs (0 outside ASCII).
  float kerning(FontStyle style, int left, int right) const;
  /// Distance from the top of the line box to the baseline.
  float ascent(FontStyle style) const;
  /// Distance between consecutive baselines.
  float lineHeight(FontStyle style) const;
  /// Width and height of a (multi-line) text at sizePx, in pixels.
  Vec2 measure(std::string_view utf8, float sizePx, FontStyle style) const;
  /// Width of one line of text (up to '\n' or the end, starting at byte i) at sizePx.
  float lineWidth(std::string_view utf8, size_t i, float sizePx, FontStyle style) const;

  FontMetrics(const FontMetrics&) = delete;
  FontMetrics& operator=(const FontMetrics&) = delete;
  ~FontMetrics();

 private:
  FontMetrics();
  struct Face;
  std::unique_ptr<Face> faces_[2];
};

/// Sizes and layout of the baked atlas.
struct GlyphAtlasConfig {
  /// Pixel sizes baked per face; text uses the smallest baked size >= its size (or the largest).
  std::vector<float> sizesPx = {11, 13, 16, 20, 24, 30, 38, 48, 64};
  /// Sizes up to this are baked with 2x horizontal oversampling (sub-pixel positioning).
  float oversampleUpToPx = 30.0f;
  /// Atlas width in texels; the height grows as needed (up to maxHeight).
  int width = 2048;
  /// Largest atlas height in texels.
  int maxHeight = 4096;
};

/// A baked glyph: its box relative to the pen at the baked size (px, y down) and atlas UVs.
struct BakedGlyph {
  float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  float u0 = 0, v0 = 0, u1 = 0, v1 = 0;
};

/// An 8-bit coverage atlas of every textCodepoints() glyph of both faces at several sizes.
class GlyphAtlas {
 public:
  /// Rasterises the atlas (tens of milliseconds); false with a message on failure.
  bool build(const GlyphAtlasConfig& config, std::string& error);

  /// Atlas width in texels.
  int width() const { return width_; }
  /// Atlas height in texels.
  int height() const { return height_; }
  /// Coverage texels, row 0 first, width() * height() bytes.
  const std::vector<uint8_t>& pixels() const { return pixels_; }
  /// Index of the baked size used for text of sizePx.
  int sizeIndexFor(float sizePx) const;
  /// The pixel size of a baked size index.
  float bakedSize(int sizeIndex) const { return sizes_[static_cast<size_t>(sizeIndex)]; }
  /// A glyph (index into textCodepoints()) of a face at a baked size.
  const BakedGlyph& glyph(FontStyle style, int sizeIndex, int glyphIndex) const;

 private:
  int width_ = 0;
  int height_ = 0;
  std::vector<uint8_t> pixels_;
  std::vector<float> sizes_;
  std::vector<BakedGlyph> glyphs_;  ///< [style][size][glyph]
};

/// The embedded TTF bytes of a face (for Dear ImGui: AddFontFromMemoryTTF with
/// ImFontConfig::FontDataOwnedByAtlas = false, since the bytes are static).
std::span<const unsigned char> fontData(FontStyle style);

}  // namespace engine
