// Tessellator::text: glyph quads from the baked atlas, laid out with the linear font metrics
// so that the result matches DrawList::measureText() at every size.
#include <cmath>

#include "engine/render/tessellator.h"

namespace engine {

void Tessellator::text(const DrawList::Command& cmd, P anchor, std::string_view bytes) {
  const float size = cmd.sizePx;
  if (size <= 0.0f) return;
  const FontMetrics& fm = FontMetrics::get();
  const FontStyle style = cmd.font;
  const Vec2 box = fm.measure(bytes, size, style);
  const float w = static_cast<float>(box.x()), h = static_cast<float>(box.y());
  // Cull with a circle that holds the box whatever the alignment and rotation.
  const float reach = w + h;
  if (culled(anchor.x - reach, anchor.y - reach, anchor.x + reach, anchor.y + reach)) return;

  const int align = static_cast<int>(cmd.align);
  const float hx = static_cast<float>(align % 3) * 0.5f;  // 0 left, 0.5 centre, 1 right
  const int row = align / 3;                              // top, middle, bottom, baseline
  const float ascent = fm.ascent(style) * size, lineStep = fm.lineHeight(style) * size;
  float top = row == 0 ? 0.0f : row == 1 ? -0.5f * h : row == 2 ? -h : -ascent;

  const int si = atlas_.sizeIndexFor(size);
  const float s = size / atlas_.bakedSize(si);
  const bool rotated = cmd.angle != 0.0f;
  const float ca = std::cos(cmd.angle), sa = std::sin(cmd.angle);
  // Offsets relative to the anchor, rotated counter-clockwise on screen (y down).
  auto place = [&](float dx, float dy) -> P {
    if (!rotated) return {anchor.x + dx, anchor.y + dy};
    return {anchor.x + dx * ca + dy * sa, anchor.y - dx * sa + dy * ca};
  };
  // Unrotated text starts each line on a whole pixel, so equal strings look identical anywhere.
  const float snapX = rotated ? 0.0f : std::round(anchor.x) - anchor.x;
  const float snapY =
      rotated ? 0.0f : std::round(anchor.y + top + ascent) - (anchor.y + top + ascent);

  const uint32_t rgba = cmd.color.packed();
  size_t i = 0;
  for (int line = 0; i <= bytes.size(); ++line) {
    float pen = -hx * fm.lineWidth(bytes, i, size, style);
    if (!rotated) pen = std::round(pen) + snapX;
    const float baseline = top + ascent + static_cast<float>(line) * lineStep + snapY;
    int prev = -1;
    while (i < bytes.size() && bytes[i] != '\n') {
      const int g = fm.glyphIndex(decodeUtf8(bytes, i));
      pen += fm.kerning(style, prev, g) * size;
      prev = g;
      const BakedGlyph& bg = atlas_.glyph(style, si, g);
      if (bg.x1 > bg.x0) {
        const float gx0 = pen + bg.x0 * s, gx1 = pen + bg.x1 * s;
        const float gy0 = baseline + bg.y0 * s, gy1 = baseline + bg.y1 * s;
        const P c[4] = {place(gx0, gy0), place(gx1, gy0), place(gx1, gy1), place(gx0, gy1)};
        const float u[4] = {bg.u0, bg.u1, bg.u1, bg.u0}, v[4] = {bg.v0, bg.v0, bg.v1, bg.v1};
        const uint32_t first = static_cast<uint32_t>(out_->vertices.size());
        for (int k = 0; k < 4; ++k)
          out_->vertices.push_back({c[k].x, c[k].y, u[k], v[k], rgba, 0.0f, 0.0f});
        quad(first, first + 1, first + 2, first + 3);
      }
      pen += fm.advance(style, g) * size;
    }
    ++i;  // skip the '\n' (or step past the end)
  }
}

}  // namespace engine
