#include "engine/render/font.h"

#include <stb_rect_pack.h>
#include <stb_truetype.h>

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>

#include "engine/render/embedded.h"

namespace engine {
namespace {

// The baked set, sorted: printable ASCII, Latin-1, Greek, and the symbols the views print.
std::vector<char32_t> makeCodepoints() {
  std::vector<char32_t> cps;
  for (char32_t c = 0x20; c <= 0x7E; ++c) cps.push_back(c);
  for (char32_t c = 0xA0; c <= 0xFF; ++c) cps.push_back(c);
  for (char32_t c = 0x391; c <= 0x3A9; ++c)
    if (c != 0x3A2) cps.push_back(c);  // U+03A2 is unassigned
  for (char32_t c = 0x3B1; c <= 0x3C9; ++c) cps.push_back(c);
  const char32_t symbols[] = {0x2013, 0x2014, 0x2022, 0x2026, 0x2080, 0x2081, 0x2082, 0x2083,
                              0x2084, 0x2085, 0x2086, 0x2087, 0x2088, 0x2089, 0x2190, 0x2191,
                              0x2192, 0x2193, 0x2194, 0x2205, 0x2208, 0x2211, 0x2212, 0x221A,
                              0x221E, 0x2248, 0x2260, 0x2264, 0x2265, 0x22A5, 0xFFFD};
  for (char32_t c : symbols) cps.push_back(c);
  return cps;
}

const std::vector<char32_t>& codepoints() {
  static const std::vector<char32_t> cps = makeCodepoints();
  return cps;
}

constexpr int kAsciiFirst = 0x20;
constexpr int kAsciiCount = 0x7F - 0x20;  // kerning is tabulated for printable ASCII pairs

const embedded::File& faceFile(FontStyle style) {
  const char* name = style == FontStyle::kBold ? "assets/fonts/DejaVuSans-Bold.ttf"
                                               : "assets/fonts/DejaVuSans.ttf";
  const embedded::File* f = embedded::find(embedded::fonts(), name);
  assert(f != nullptr && "fonts are embedded at build time");
  return *f;
}

}  // namespace

std::span<const char32_t> textCodepoints() { return codepoints(); }

std::span<const unsigned char> fontData(FontStyle style) {
  const embedded::File& f = faceFile(style);
  return {f.data, f.size};
}

char32_t decodeUtf8(std::string_view s, size_t& i) {
  constexpr char32_t kBad = 0xFFFD;
  auto byte = [&](size_t k) { return static_cast<unsigned char>(s[k]); };
  unsigned char c = byte(i++);
  if (c < 0x80) return c;
  int extra = c >= 0xF0 ? 3 : c >= 0xE0 ? 2 : c >= 0xC0 ? 1 : -1;
  if (extra < 0 || c >= 0xF8) return kBad;
  char32_t cp = c & (0x3F >> extra);
  for (int k = 0; k < extra; ++k) {
    if (i >= s.size() || (byte(i) & 0xC0) != 0x80) return kBad;
    cp = (cp << 6) | (byte(i++) & 0x3F);
  }
  return cp;
}

// One parsed face with its advances and ASCII kerning, scaled to a 1 px font.
struct FontMetrics::Face {
  stbtt_fontinfo info{};
  float ascent = 0.8f;
  float lineHeight = 1.0f;
  std::vector<float> advance;
  std::vector<float> kern;  ///< kAsciiCount x kAsciiCount
};

FontMetrics::FontMetrics() {
  const std::vector<char32_t>& cps = codepoints();
  for (FontStyle style : {FontStyle::kRegular, FontStyle::kBold}) {
    auto face = std::make_unique<Face>();
    const embedded::File& file = faceFile(style);
    int ok = stbtt_InitFont(&face->info, file.data, stbtt_GetFontOffsetForIndex(file.data, 0));
    assert(ok && "the embedded font parses");
    if (ok) {
      float scale = stbtt_ScaleForPixelHeight(&face->info, 1.0f);
      int asc = 0, desc = 0, gap = 0;
      stbtt_GetFontVMetrics(&face->info, &asc, &desc, &gap);
      face->ascent = static_cast<float>(asc) * scale;
      face->lineHeight = static_cast<float>(asc - desc + gap) * scale;
      std::vector<int> glyphs(cps.size());
      face->advance.resize(cps.size());
      for (size_t i = 0; i < cps.size(); ++i) {
        glyphs[i] = stbtt_FindGlyphIndex(&face->info, static_cast<int>(cps[i]));
        int adv = 0, lsb = 0;
        stbtt_GetGlyphHMetrics(&face->info, glyphs[i], &adv, &lsb);
        face->advance[i] = static_cast<float>(adv) * scale;
      }
      // ASCII occupies the first kAsciiCount entries of the sorted set.
      face->kern.resize(kAsciiCount * kAsciiCount);
      for (int l = 0; l < kAsciiCount; ++l)
        for (int r = 0; r < kAsciiCount; ++r)
          face->kern[static_cast<size_t>(l * kAsciiCount + r)] =
              static_cast<float>(stbtt_GetGlyphKernAdvance(
                  &face->info, glyphs[static_cast<size_t>(l)], glyphs[static_cast<size_t>(r)])) *
              scale;
    }
    faces_[static_cast<int>(style)] = std::move(face);
  }
}

FontMetrics::~FontMetrics() = default;

const FontMetrics& FontMetrics::get() {
  static const FontMetrics instance;
  return instance;
}

bool FontMetrics::hasGlyph(FontStyle style, char32_t cp) const {
  return stbtt_FindGlyphIndex(&faces_[static_cast<int>(style)]->info, static_cast<int>(cp)) != 0;
}

int FontMetrics::glyphIndex(char32_t cp) const {
  if (cp >= static_cast<char32_t>(kAsciiFirst) && cp < static_cast<char32_t>(0x7F))
    return static_cast<int>(cp) - kAsciiFirst;
  const std::vector<char32_t>& cps = codepoints();
  auto it = std::lower_bound(cps.begin(), cps.end(), cp);
  if (it != cps.end() && *it == cp) return static_cast<int>(it - cps.begin());
  return '?' - kAsciiFirst;
}

float FontMetrics::advance(FontStyle style, int glyph) const {
  return faces_[static_cast<int>(style)]->advance[static_cast<size_t>(glyph)];
}

float FontMetrics::kerning(FontStyle style, int left, int right) const {
  if (left < 0 || right < 0 || left >= kAsciiCount || right >= kAsciiCount) return 0.0f;
  return faces_[static_cast<int>(style)]->kern[static_cast<size_t>(left * kAsciiCount + right)];
}

float FontMetrics::ascent(FontStyle style) const { return faces_[static_cast<int>(style)]->ascent; }

float FontMetrics::lineHeight(FontStyle style) const {
  return faces_[static_cast<int>(style)]->lineHeight;
}

float FontMetrics::lineWidth(std::string_view utf8, size_t i, float sizePx, FontStyle style) const {
  float w = 0.0f;
  int prev = -1;
  while (i < utf8.size() && utf8[i] != '\n') {
    int g = glyphIndex(decodeUtf8(utf8, i));
    w += kerning(style, prev, g) + advance(style, g);
    prev = g;
  }
  return w * sizePx;
}

Vec2 FontMetrics::measure(std::string_view utf8, float sizePx, FontStyle style) const {
  float width = 0.0f;
  int lines = 1;
  for (size_t i = 0;; ++i) {
    width = std::max(width, lineWidth(utf8, i, sizePx, style));
    i = utf8.find('\n', i);
    if (i == std::string_view::npos) break;
    ++lines;
  }
  float height = (static_cast<float>(lines - 1) * lineHeight(style) + 1.0f) * sizePx;
  return Vec2(width, height);
}

// ---------------------------------------------------------------------------------------------

bool GlyphAtlas::build(const GlyphAtlasConfig& config, std::string& error) {
  if (config.sizesPx.empty() || config.width < 64) {
    error = "glyph atlas: need at least one size and a width of at least 64 texels";
    return false;
  }
  sizes_ = config.sizesPx;
  std::sort(sizes_.begin(), sizes_.end());
  const std::vector<char32_t>& cps = codepoints();
  std::vector<int> cpInts(cps.begin(), cps.end());
  const size_t nGlyphs = cps.size();
  const size_t nRanges = 2 * sizes_.size();

  // One pack range per (face, size); rectangles are gathered, packed into a growing height,
  // then rasterised.
  std::vector<stbtt_packedchar> packed(nRanges * nGlyphs);
  std::vector<stbtt_pack_range> ranges(nRanges);
  std::vector<stbrp_rect> rects(nRanges * nGlyphs);
  stbtt_fontinfo infos[2];
  for (int s = 0; s < 2; ++s) {
    std::span<const unsigned char> data = fontData(static_cast<FontStyle>(s));
    if (!stbtt_InitFont(&infos[s], data.data(), 0)) {
      error = "glyph atlas: the embedded font does not parse";
      return false;
    }
  }
  int height = 256;
  for (;;) {
    pixels_.assign(static_cast<size_t>(config.width) * static_cast<size_t>(height), 0);
    stbtt_pack_context spc;
    if (!stbtt_PackBegin(&spc, pixels_.data(), config.width, height, 0, 1, nullptr)) {
      error = "glyph atlas: stbtt_PackBegin failed";
      return false;
    }
    int count = 0;
    for (size_t r = 0; r < nRanges; ++r) {
      float size = sizes_[r % sizes_.size()];
      unsigned int over = size <= config.oversampleUpToPx ? 2 : 1;
      stbtt_PackSetOversampling(&spc, over, 1);
      ranges[r] = stbtt_pack_range{};
      ranges[r].font_size = size;
      ranges[r].array_of_unicode_codepoints = cpInts.data();
      ranges[r].num_chars = static_cast<int>(nGlyphs);
      ranges[r].chardata_for_range = &packed[r * nGlyphs];
      count += stbtt_PackFontRangesGatherRects(&spc, &infos[r / sizes_.size()], &ranges[r], 1,
                                               &rects[static_cast<size_t>(count)]);
    }
    stbtt_PackFontRangesPackRects(&spc, rects.data(), count);
    bool all = std::all_of(rects.begin(), rects.begin() + count,
                           [](const stbrp_rect& rc) { return rc.was_packed != 0; });
    if (all) {
      int at = 0;
      for (size_t r = 0; r < nRanges; ++r) {
        stbtt_PackFontRangesRenderIntoRects(&spc, &infos[r / sizes_.size()], &ranges[r], 1,
                                            &rects[static_cast<size_t>(at)]);
        at += ranges[r].num_chars;
      }
      stbtt_PackEnd(&spc);
      break;
    }
    stbtt_PackEnd(&spc);
    if (height * 2 > config.maxHeight) {
      error = "glyph atlas: the glyphs do not fit into " + std::to_string(config.width) + "x" +
              std::to_string(config.maxHeight) + " texels; bake fewer or smaller sizes";
      return false;
    }
    height *= 2;
  }
  width_ = config.width;
  height_ = height;
  glyphs_.resize(packed.size());
  const float iw = 1.0f / static_cast<float>(width_), ih = 1.0f / static_cast<float>(height_);
  for (size_t k = 0; k < packed.size(); ++k) {
    const stbtt_packedchar& p = packed[k];
    glyphs_[k] = BakedGlyph{p.xoff,
                            p.yoff,
                            p.xoff2,
                            p.yoff2,
                            static_cast<float>(p.x0) * iw,
                            static_cast<float>(p.y0) * ih,
                            static_cast<float>(p.x1) * iw,
                            static_cast<float>(p.y1) * ih};
    // Blank glyphs (spaces) get an empty box, so text emits no quads for them.
    const stbtt_fontinfo& info = infos[k / (nGlyphs * sizes_.size())];
    if (stbtt_IsGlyphEmpty(&info, stbtt_FindGlyphIndex(&info, cpInts[k % nGlyphs])))
      glyphs_[k].x1 = glyphs_[k].x0;
  }
  return true;
}

int GlyphAtlas::sizeIndexFor(float sizePx) const {
  for (size_t i = 0; i < sizes_.size(); ++i)
    if (sizes_[i] >= sizePx * 0.999f) return static_cast<int>(i);
  return static_cast<int>(sizes_.size()) - 1;
}

const BakedGlyph& GlyphAtlas::glyph(FontStyle style, int sizeIndex, int glyphIndex) const {
  size_t n = codepoints().size();
  size_t range = static_cast<size_t>(style) * sizes_.size() + static_cast<size_t>(sizeIndex);
  return glyphs_[range * n + static_cast<size_t>(glyphIndex)];
}

}  // namespace engine
