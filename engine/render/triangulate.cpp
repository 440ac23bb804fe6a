// Ear clipping (Meisters 1975; see Eberly, "Triangulation by Ear Clipping", 2002): repeatedly
// cut off a convex vertex whose triangle holds no other vertex. O(n^2) per ear in the worst
// case, fine for the few dozen vertices of map regions and sectors.
#include <cmath>

#include "engine/render/tessellator.h"

namespace engine {

void Tessellator::triangulate(const std::vector<float>& xy, std::vector<uint32_t>& scratch,
                              std::vector<uint32_t>& tris) {
  const size_t n = xy.size() / 2;
  if (n < 3) return;
  auto X = [&](uint32_t i) { return xy[2 * i]; };
  auto Y = [&](uint32_t i) { return xy[2 * i + 1]; };
  auto cross = [&](uint32_t a, uint32_t b, uint32_t c) {
    return (X(b) - X(a)) * (Y(c) - Y(a)) - (Y(b) - Y(a)) * (X(c) - X(a));
  };
  float area2 = 0.0f;
  for (size_t i = 0, j = n - 1; i < n; j = i++)
    area2 += X(static_cast<uint32_t>(j)) * Y(static_cast<uint32_t>(i)) -
             X(static_cast<uint32_t>(i)) * Y(static_cast<uint32_t>(j));
  const float sign = area2 >= 0.0f ? 1.0f : -1.0f;
  const float eps = 1e-7f * std::abs(area2);
  scratch.resize(n);
  for (uint32_t i = 0; i < n; ++i) scratch[i] = i;

  auto isEar = [&](size_t u, size_t v, size_t w) {
    uint32_t a = scratch[u], b = scratch[v], c = scratch[w];
    for (size_t k = 0; k < scratch.size(); ++k) {
      uint32_t p = scratch[k];
      if (k == u || k == v || k == w) continue;
      if ((X(p) == X(a) && Y(p) == Y(a)) || (X(p) == X(b) && Y(p) == Y(b)) ||
          (X(p) == X(c) && Y(p) == Y(c)))
        continue;
      if (sign * cross(a, b, p) >= 0 && sign * cross(b, c, p) >= 0 && sign * cross(c, a, p) >= 0)
        return false;
    }
    return true;
  };

  size_t guard = 2 * scratch.size(), v = 0;
  while (scratch.size() > 3) {
    const size_t m = scratch.size();
    if (guard-- == 0) break;  // no ear in a full pass: not simple; fan the rest below
    size_t u = (v + m - 1) % m, w = (v + 1) % m;
    float turn = sign * cross(scratch[u], scratch[v], scratch[w]);
    if (std::abs(turn) <= eps) {
      // Collinear or a zero-width spike: dropping the vertex does not change the area.
      scratch.erase(scratch.begin() + static_cast<std::ptrdiff_t>(v));
      guard = 2 * scratch.size();
    } else if (turn > 0 && isEar(u, v, w)) {
      tris.insert(tris.end(), {scratch[u], scratch[v], scratch[w]});
      scratch.erase(scratch.begin() + static_cast<std::ptrdiff_t>(v));
      guard = 2 * scratch.size();
    } else {
      ++v;
    }
    if (v >= scratch.size()) v = 0;
  }
  for (size_t k = 1; k + 1 < scratch.size(); ++k)
    tris.insert(tris.end(), {scratch[0], scratch[k], scratch[k + 1]});
}

}  // namespace engine
