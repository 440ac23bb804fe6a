#include "engine/map/grid_ops.h"

#include <algorithm>

namespace engine {

namespace {

// Squared Euclidean distance transform of one line (Felzenszwalb & Huttenlocher 2012,
// "Distance transforms of sampled functions"): d[q] = min_p (q - p)² + f[p].
void distanceLine(const std::vector<double>& f, std::vector<double>& d, std::vector<int>& v,
                  std::vector<double>& z) {
  constexpr double kEdge = 1e30;
  const int n = static_cast<int>(f.size());
  auto meet = [&](int q, int p) {
    return ((f[q] + double(q) * q) - (f[p] + double(p) * p)) / (2.0 * (q - p));
  };
  int k = 0;
  v[0] = 0;
  z[0] = -kEdge;
  z[1] = kEdge;
  for (int q = 1; q < n; ++q) {
    double s = meet(q, v[k]);
    while (s <= z[k]) {
      --k;
      s = meet(q, v[k]);
    }
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = kEdge;
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < q) ++k;
    const double dq = q - v[k];
    d[q] = dq * dq + f[v[k]];
  }
}

}  // namespace

std::vector<double> squaredDistance(const std::vector<uint8_t>& target, int w, int h) {
  std::vector<double> out(target.size());
  for (size_t i = 0; i < target.size(); ++i) out[i] = target[i] ? 0.0 : kGridFar;
  const int n = std::max(w, h);
  std::vector<double> f(static_cast<size_t>(n)), d(static_cast<size_t>(n)),
      z(static_cast<size_t>(n) + 1);
  std::vector<int> v(static_cast<size_t>(n));
  for (int pass = 0; pass < 2; ++pass) {
    const int lines = pass == 0 ? h : w, len = pass == 0 ? w : h;
    f.resize(static_cast<size_t>(len));
    d.resize(static_cast<size_t>(len));
    for (int l = 0; l < lines; ++l) {
      auto index = [&](int q) { return pass == 0 ? q + l * w : l + q * w; };
      for (int q = 0; q < len; ++q) f[q] = out[index(q)];
      distanceLine(f, d, v, z);
      for (int q = 0; q < len; ++q) out[index(q)] = std::min(d[q], kGridFar);
    }
  }
  return out;
}

std::vector<int> components(const std::vector<uint8_t>& mask, int w, int h, bool eight,
                            std::vector<int>& sizes) {
  std::vector<int> comp(mask.size(), -1);
  sizes.clear();
  std::vector<int> queue;
  for (int start = 0; start < w * h; ++start) {
    if (!mask[start] || comp[start] >= 0) continue;
    const int id = static_cast<int>(sizes.size());
    sizes.push_back(0);
    queue.assign(1, start);
    comp[start] = id;
    for (size_t q = 0; q < queue.size(); ++q) {
      const int c = queue[q], x = c % w, y = c / w;
      ++sizes[id];
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          if ((dx == 0 && dy == 0) || (!eight && dx != 0 && dy != 0)) continue;
          const int nx = x + dx, ny = y + dy;
          if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
          const int nc = nx + ny * w;
          if (mask[nc] && comp[nc] < 0) {
            comp[nc] = id;
            queue.push_back(nc);
          }
        }
      }
    }
  }
  return comp;
}

}  // namespace engine
