#include "engine/render/tessellator.h"

#include <algorithm>
#include <cmath>

namespace engine {
namespace {

constexpr float kTwoPi = 6.28318530717958647692f;
// Edge distance of vertices without analytic edges: coverage 1 (their feather is in alpha).
constexpr float kFar = 1e4f;

uint32_t scaleAlpha(uint32_t rgba, float s) {
  float a = static_cast<float>(rgba >> 24) * std::clamp(s, 0.0f, 1.0f);
  return (rgba & 0x00FFFFFFu) | (static_cast<uint32_t>(std::lround(a)) << 24);
}

constexpr uint32_t clearAlpha(uint32_t rgba) { return rgba & 0x00FFFFFFu; }

}  // namespace

Tessellator::Tessellator(const GlyphAtlas& atlas, const TessellatorConfig& config)
    : atlas_(atlas), config_(config) {}

Tessellator::P Tessellator::toScreen(Space space, const Vec2& p) const {
  if (space == Space::kScreen) return {static_cast<float>(p.x()), static_cast<float>(p.y())};
  Vec2 s = camera_->worldToScreen(p);
  return {static_cast<float>(s.x()), static_cast<float>(s.y())};
}

float Tessellator::toPixels(Space space, double length) const {
  return static_cast<float>(space == Space::kScreen ? length : camera_->toPixels(length));
}

bool Tessellator::culled(float x0, float y0, float x1, float y1) const {
  const Clip& c = clips_.back();
  return x1 < c.x0 || y1 < c.y0 || x0 > c.x1 || y0 > c.y1;
}

// Continues the last draw call if it has the same clip rectangle and shading, else opens a
// new one (reusing the last if it stayed empty).
void Tessellator::batch(Shading shading, int image) {
  const Clip& clip = clips_.back();
  DrawCall call;
  call.shading = shading;
  call.image = image;
  call.clipX = static_cast<int>(std::floor(std::max(clip.x0, 0.0f)));
  call.clipY = static_cast<int>(std::floor(std::max(clip.y0, 0.0f)));
  call.clipW = std::max(0, static_cast<int>(std::ceil(clip.x1)) - call.clipX);
  call.clipH = std::max(0, static_cast<int>(std::ceil(clip.y1)) - call.clipY);
  call.firstIndex = static_cast<uint32_t>(out_->indices.size());
  if (!out_->calls.empty()) {
    DrawCall& last = out_->calls.back();
    last.indexCount = call.firstIndex - last.firstIndex;
    bool same = last.clipX == call.clipX && last.clipY == call.clipY && last.clipW == call.clipW &&
                last.clipH == call.clipH && last.shading == call.shading &&
                last.image == call.image;
    if (same) return;
    if (last.indexCount == 0) {
      last = call;
      return;
    }
  }
  out_->calls.push_back(call);
}

uint32_t Tessellator::vertex(P p, uint32_t rgba) {
  out_->vertices.push_back({p.x, p.y, kFar, kFar, rgba, kFar, kFar});
  return static_cast<uint32_t>(out_->vertices.size() - 1);
}

void Tessellator::quad(uint32_t a, uint32_t b, uint32_t c, uint32_t d) {
  out_->indices.insert(out_->indices.end(), {a, b, c, a, c, d});
}

void Tessellator::run(const DrawList& list, const Camera& camera, int width, int height,
                      Mesh& out) {
  out.clear();
  out_ = &out;
  camera_ = &camera;
  lastTileEnd_ = lastTileCalls_ = 0;
  clips_.clear();
  clips_.push_back({0.0f, 0.0f, static_cast<float>(width), static_cast<float>(height)});
  std::span<const Vec2> pts = list.points();
  for (const DrawList::Command& c : list.commands()) {
    switch (c.kind) {
      case DrawList::Kind::kPushClip:
      case DrawList::Kind::kPopClip:
        break;
      case DrawList::Kind::kText:
        batch(Shading::kText);
        break;
      case DrawList::Kind::kImage:
        break;  // its own call, opened by image() once it is known to be visible
      default:
        batch(Shading::kShape);
    }
    const uint32_t rgba = c.color.packed();
    const bool invisible = (rgba >> 24) == 0;
    auto at = [&](uint32_t k) { return toScreen(c.space, pts[c.first + k]); };
    auto loadPath = [&]() {
      path_.clear();
      for (uint32_t k = 0; k < c.count; ++k) path_.push_back(at(k));
    };
    switch (c.kind) {
      case DrawList::Kind::kLine:
        if (!invisible) strokeLine(at(0), at(1), c.widthPx, rgba, c.cap);
        break;
      case DrawList::Kind::kPolyline:
        if (invisible) break;
        loadPath();
        strokePath(c.closed, c.widthPx, rgba);
        break;
      case DrawList::Kind::kPolygon:
        if (invisible) break;
        loadPath();
        fillPath(rgba, false);
        break;
      case DrawList::Kind::kDisc:
      case DrawList::Kind::kCircle: {
        if (invisible) break;
        P ctr = at(0);
        float r = toPixels(c.space, c.radius);
        float m = r + c.widthPx + config_.featherPx;
        if (r <= 0.0f || culled(ctr.x - m, ctr.y - m, ctr.x + m, ctr.y + m)) break;
        if (c.kind == DrawList::Kind::kDisc) {
          capsule(ctr, ctr, r, rgba);
        } else {
          circlePath(ctr, r);
          strokePath(true, c.widthPx, rgba);
        }
        break;
      }
      case DrawList::Kind::kArrow:
        if (!invisible) arrow(at(0), at(1), c.widthPx, c.sizePx, rgba);
        break;
      case DrawList::Kind::kRect:
      case DrawList::Kind::kRectOutline: {
        if (invisible) break;
        P a = at(0), b = at(1);
        float x0 = std::min(a.x, b.x), x1 = std::max(a.x, b.x);
        float y0 = std::min(a.y, b.y), y1 = std::max(a.y, b.y);
        path_.assign({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}});
        if (c.kind == DrawList::Kind::kRect)
          fillPath(rgba, true);
        else
          strokePath(true, c.widthPx, rgba);
        break;
      }
      case DrawList::Kind::kTile:
        if (!invisible) tile(at(0), at(1), rgba);
        break;
      case DrawList::Kind::kImage:
        if (!invisible) image(c, at(0), at(1), list.texels().data() + c.textFirst);
        break;
      case DrawList::Kind::kText:
        if (!invisible) text(c, at(0), list.strings().substr(c.textFirst, c.textCount));
        break;
      case DrawList::Kind::kPushClip: {
        P a = at(0), b = at(1);
        const Clip& cur = clips_.back();
        Clip n{std::max(cur.x0, std::min(a.x, b.x)), std::max(cur.y0, std::min(a.y, b.y)),
               std::min(cur.x1, std::max(a.x, b.x)), std::min(cur.y1, std::max(a.y, b.y))};
        n.x1 = std::max(n.x1, n.x0);
        n.y1 = std::max(n.y1, n.y0);
        clips_.push_back(n);
        break;
      }
      case DrawList::Kind::kPopClip:
        if (clips_.size() > 1) clips_.pop_back();
        break;
    }
  }
  if (out.calls.empty()) return;
  DrawCall& last = out.calls.back();
  last.indexCount = static_cast<uint32_t>(out.indices.size()) - last.firstIndex;
  if (last.indexCount == 0) out.calls.pop_back();
}

// A single segment as one quad: the feather is computed per fragment from the distances to
// its four edges (see Vertex), so the coverage integrated across the line equals its width
// and llvmpipe shades each pixel block once instead of once per feather strip.
void Tessellator::strokeLine(P a, P b, float width, uint32_t rgba, LineCap cap) {
  const float f = config_.featherPx, half = 0.5f * width;
  const float m = half + f;
  if (width <= 0.0f || culled(std::min(a.x, b.x) - m, std::min(a.y, b.y) - m,
                              std::max(a.x, b.x) + m, std::max(a.y, b.y) + m))
    return;
  float dx = b.x - a.x, dy = b.y - a.y, len = std::sqrt(dx * dx + dy * dy);
  // Round caps on thin lines are indistinguishable from square ones, and far cheaper.
  if (cap == LineCap::kRound && width <= config_.roundCapMinWidthPx) cap = LineCap::kSquare;
  if (cap == LineCap::kRound) {
    // A capsule is one primitive, so translucent round-capped lines do not double-blend.
    capsule(a, b, half, rgba);
    return;
  }
  if (len < 1e-6f) return;
  float ux = dx / len, uy = dy / len, nx = -uy, ny = ux;
  if (cap == LineCap::kSquare) {
    a = {a.x - ux * half, a.y - uy * half};
    b = {b.x + ux * half, b.y + uy * half};
    len += width;
  }
  // Footprint: the line grown by half a feather on every side (a tent of 2 feathers across
  // for lines thinner than one feather, whose alpha then carries the width).
  const float across = width < f ? f : half + 0.5f * f;
  const float along = 0.5f * f;
  const uint32_t col = width < f ? scaleAlpha(rgba, width / f) : rgba;
  const float wa = 2.0f * across / f, wl = (len + 2.0f * along) / f;  // in feathers
  P a0{a.x - ux * along, a.y - uy * along}, b0{b.x + ux * along, b.y + uy * along};
  const uint32_t v = static_cast<uint32_t>(out_->vertices.size());
  out_->vertices.push_back({a0.x + nx * across, a0.y + ny * across, 0.0f, wa, col, 0.0f, wl});
  out_->vertices.push_back({b0.x + nx * across, b0.y + ny * across, 0.0f, wa, col, wl, 0.0f});
  out_->vertices.push_back({b0.x - nx * across, b0.y - ny * across, wa, 0.0f, col, wl, 0.0f});
  out_->vertices.push_back({a0.x - nx * across, a0.y - ny * across, wa, 0.0f, col, 0.0f, wl});
  quad(v, v + 1, v + 2, v + 3);
}

void Tessellator::dedupePath(bool closed) {
  size_t w = 0;
  for (size_t r = 0; r < path_.size(); ++r) {
    if (w > 0 && std::abs(path_[r].x - path_[w - 1].x) < 1e-4f &&
        std::abs(path_[r].y - path_[w - 1].y) < 1e-4f)
      continue;
    path_[w++] = path_[r];
  }
  path_.resize(w);
  if (closed && w > 1 && std::abs(path_[0].x - path_[w - 1].x) < 1e-4f &&
      std::abs(path_[0].y - path_[w - 1].y) < 1e-4f)
    path_.pop_back();
}

// A path stroked with mitred joins, one quad per segment between the mitre lines of its ends.
// The feather is per fragment from the distances to the segment's two offset edges (affine, so
// the vertices carry them exactly); the mitre lines get no feather, so segments meet without a
// seam, and open ends stay butt.
void Tessellator::strokePath(bool closed, float width, uint32_t rgba) {
  dedupePath(closed);
  const size_t n = path_.size();
  if (n < 2 || width <= 0.0f) return;
  if (n < 3) closed = false;
  float x0 = path_[0].x, y0 = path_[0].y, x1 = x0, y1 = y0;
  for (const P& p : path_) {
    x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
  }
  const float f = config_.featherPx, margin = width + f;
  if (culled(x0 - margin, y0 - margin, x1 + margin, y1 + margin)) return;
  const size_t segs = closed ? n : n - 1;
  normals_.resize(segs);
  for (size_t i = 0; i < segs; ++i) {
    const P& a = path_[i];
    const P& b = path_[(i + 1) % n];
    float dx = b.x - a.x, dy = b.y - a.y, len = std::sqrt(dx * dx + dy * dy);
    normals_[i] = {-dy / len, dx / len};
  }
  // The footprint reaches half a feather beyond the stroke (a tent of 2 feathers across for
  // strokes thinner than one feather, whose alpha then carries the width).
  const float outer = std::max(0.5f * width - 0.5f * f, 0.0f) + f;
  const uint32_t col = width < f ? scaleAlpha(rgba, width / f) : rgba;
  const float limit = config_.miterLimit;
  // The mitre vector at point i: its projection on both neighbouring normals is 1 (limited).
  auto mitre = [&](size_t i) -> P {
    if (!closed && (i == 0 || i == n - 1)) return normals_[i == 0 ? 0 : segs - 1];
    const P& n0 = normals_[(i + segs - 1) % segs];
    const P& n1 = normals_[i % segs];
    P avg{0.5f * (n0.x + n1.x), 0.5f * (n0.y + n1.y)};
    float d2 = avg.x * avg.x + avg.y * avg.y;
    if (d2 < 1e-6f) return n0;
    P m{avg.x / d2, avg.y / d2};
    float ml = std::sqrt(m.x * m.x + m.y * m.y);
    if (ml > limit) m = {m.x * limit / ml, m.y * limit / ml};
    return m;
  };
  P m0 = mitre(0);
  for (size_t i = 0; i < segs; ++i) {
    const size_t j = (i + 1) % n;
    const P m1 = mitre(j);
    const P& a = path_[i];
    const P& b = path_[j];
    const P nn = normals_[i];
    const P corners[4] = {{a.x + m0.x * outer, a.y + m0.y * outer},
                          {b.x + m1.x * outer, b.y + m1.y * outer},
                          {b.x - m1.x * outer, b.y - m1.y * outer},
                          {a.x - m0.x * outer, a.y - m0.y * outer}};
    const uint32_t v = static_cast<uint32_t>(out_->vertices.size());
    for (const P& q : corners) {
      // Signed offset of q from the segment's centre line along its normal, px.
      float o = (q.x - a.x) * nn.x + (q.y - a.y) * nn.y;
      out_->vertices.push_back({q.x, q.y, (outer - o) / f, (outer + o) / f, col, kFar, kFar});
    }
    quad(v, v + 1, v + 2, v + 3);
    m0 = m1;
  }
}

// A filled outline: an inner ring shrunk by half the feather carries the fill, an outer ring
// grown by half the feather fades to alpha 0.
void Tessellator::fillPath(uint32_t rgba, bool convex) {
  dedupePath(true);
  const size_t n = path_.size();
  if (n < 3) return;
  float area2 = 0.0f;
  float x0 = path_[0].x, y0 = path_[0].y, x1 = x0, y1 = y0;
  for (size_t i = 0, j = n - 1; i < n; j = i++) {
    area2 += path_[j].x * path_[i].y - path_[i].x * path_[j].y;
    x0 = std::min(x0, path_[i].x), y0 = std::min(y0, path_[i].y);
    x1 = std::max(x1, path_[i].x), y1 = std::max(y1, path_[i].y);
  }
  const float f = config_.featherPx;
  if (std::abs(area2) < 1e-6f || culled(x0 - f, y0 - f, x1 + f, y1 + f)) return;
  const float sign = area2 > 0.0f ? 1.0f : -1.0f;
  normals_.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const P& a = path_[i];
    const P& b = path_[(i + 1) % n];
    float dx = b.x - a.x, dy = b.y - a.y, len = std::sqrt(dx * dx + dy * dy);
    normals_[i] = {sign * dy / len, -sign * dx / len};  // outward
  }
  const uint32_t base = static_cast<uint32_t>(out_->vertices.size());
  const uint32_t col0 = clearAlpha(rgba);
  const float h = 0.5f * f, limit = config_.miterLimit;
  for (int ring = 0; ring < 2; ++ring) {
    for (size_t i = 0; i < n; ++i) {
      const P& n0 = normals_[(i + n - 1) % n];
      const P& n1 = normals_[i];
      P avg{0.5f * (n0.x + n1.x), 0.5f * (n0.y + n1.y)};
      float d2 = std::max(avg.x * avg.x + avg.y * avg.y, 1.0f / (limit * limit));
      float s = (ring == 0 ? -h : h) / d2;
      vertex({path_[i].x + avg.x * s, path_[i].y + avg.y * s}, ring == 0 ? rgba : col0);
    }
  }
  if (convex) {
    for (uint32_t k = 1; k + 1 < n; ++k)
      out_->indices.insert(out_->indices.end(), {base, base + k, base + k + 1});
  } else {
    // Ear clipping on the inner ring the triangles are made of (not the outline): slivers of
    // the outline's triangulation could fold over once shrunk, blending some pixels twice.
    xy_.clear();
    for (uint32_t i = 0; i < n; ++i) {
      const Vertex& v = out_->vertices[base + i];
      xy_.insert(xy_.end(), {v.x, v.y});
    }
    tri_.clear();
    triangulate(xy_, ear_, tri_);
    for (uint32_t t : tri_) out_->indices.push_back(base + t);
  }
  const uint32_t outer = base + static_cast<uint32_t>(n);
  for (uint32_t i = 0; i < n; ++i) {
    uint32_t j = (i + 1) % static_cast<uint32_t>(n);
    quad(base + i, base + j, outer + j, outer + i);
  }
}

void Tessellator::circlePath(P c, float r) {
  int n = config_.minCircleSegments;
  if (r > config_.circleErrorPx)
    n = static_cast<int>(std::ceil(0.5f * kTwoPi / std::acos(1.0f - config_.circleErrorPx / r)));
  n = std::clamp(n, config_.minCircleSegments, config_.maxCircleSegments);
  // Vertices slightly outside the circle give the polygon the circle's exact area.
  const float step = kTwoPi / static_cast<float>(n);
  const float rv = r * std::sqrt(step / std::sin(step));
  path_.clear();
  for (int k = 0; k < n; ++k) {
    float t = step * static_cast<float>(k);
    path_.push_back({c.x + rv * std::cos(t), c.y + rv * std::sin(t)});
  }
}

void Tessellator::arrow(P a, P b, float width, float head, uint32_t rgba) {
  float dx = b.x - a.x, dy = b.y - a.y, len = std::sqrt(dx * dx + dy * dy);
  if (len < 1e-6f) return;
  float ux = dx / len, uy = dy / len, nx = -uy, ny = ux;
  head = std::min(head, len * config_.arrowMaxHeadShare);
  float hw = std::max(0.5f * head * config_.arrowHeadWidth, 0.75f * width);
  P base{b.x - ux * head, b.y - uy * head};
  // The shaft reaches half a feather under the head so no seam shows between them.
  float under = std::min(0.5f * config_.featherPx, head);
  strokeLine(a, {base.x + ux * under, base.y + uy * under}, width, rgba, LineCap::kButt);
  edgeTriangle(b, {base.x + nx * hw, base.y + ny * hw}, {base.x - nx * hw, base.y - ny * hw}, rgba);
}

// A filled triangle as one triangle grown by half a feather on every side; each vertex carries
// its distances (in feathers) to the three grown edges, so the fragment coverage ramps across
// every edge exactly as a feather ring would, without the ring's six extra triangles.
void Tessellator::edgeTriangle(P a, P b, P c, uint32_t rgba) {
  const float f = config_.featherPx, h = 0.5f * f;
  const P p[3] = {a, b, c};
  float area2 = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
  if (std::abs(area2) < 1e-6f) return;
  const float sign = area2 > 0.0f ? 1.0f : -1.0f;
  // Edge k runs from p[k] to p[k + 1]; nrm[k] is its inward unit normal, off[k] its grown line
  // (points q with dot(q, nrm[k]) == off[k]).
  P nrm[3];
  float off[3];
  for (int k = 0; k < 3; ++k) {
    const P& s0 = p[k];
    const P& s1 = p[(k + 1) % 3];
    float dx = s1.x - s0.x, dy = s1.y - s0.y, len = std::sqrt(dx * dx + dy * dy);
    nrm[k] = {-sign * dy / len, sign * dx / len};
    off[k] = s0.x * nrm[k].x + s0.y * nrm[k].y - h;
  }
  float x0 = std::min({a.x, b.x, c.x}), x1 = std::max({a.x, b.x, c.x});
  float y0 = std::min({a.y, b.y, c.y}), y1 = std::max({a.y, b.y, c.y});
  if (culled(x0 - f, y0 - f, x1 + f, y1 + f)) return;
  const uint32_t v = static_cast<uint32_t>(out_->vertices.size());
  for (int k = 0; k < 3; ++k) {
    // Grown vertex k: where the grown lines of its two edges (k - 1 and k) cross.
    const P& na = nrm[(k + 2) % 3];
    const P& nb = nrm[k];
    float det = na.x * nb.y - na.y * nb.x;
    float ca = off[(k + 2) % 3], cb = off[k];
    P q = std::abs(det) < 1e-6f ? p[k]
                                : P{(ca * nb.y - na.y * cb) / det, (na.x * cb - ca * nb.x) / det};
    float d[3];
    for (int e = 0; e < 3; ++e) d[e] = (q.x * nrm[e].x + q.y * nrm[e].y - off[e]) / f;
    out_->vertices.push_back({q.x, q.y, d[0], d[1], rgba, d[2], kFar});
  }
  out_->indices.insert(out_->indices.end(), {v, v + 1, v + 2});
}

// A capsule (the points at most radius from segment a-b; a disc if a == b) as one quad grown
// by half a feather, each corner carrying its position along and across the segment relative
// to its midpoint, the half length and -radius - 1, all in feathers (see Vertex).
void Tessellator::capsule(P a, P b, float radius, uint32_t rgba) {
  const float f = config_.featherPx;
  const float dx = b.x - a.x, dy = b.y - a.y, len = std::sqrt(dx * dx + dy * dy);
  const float ux = len > 1e-6f ? dx / len : 1.0f, uy = len > 1e-6f ? dy / len : 0.0f;
  const float half = 0.5f * len, reach = radius + 0.5f * f;
  const P m{0.5f * (a.x + b.x), 0.5f * (a.y + b.y)};
  const uint32_t v = static_cast<uint32_t>(out_->vertices.size());
  const float along[4] = {-(half + reach), half + reach, half + reach, -(half + reach)};
  const float across[4] = {-reach, -reach, reach, reach};
  for (int k = 0; k < 4; ++k) {
    P q{m.x + ux * along[k] - uy * across[k], m.y + uy * along[k] + ux * across[k]};
    out_->vertices.push_back(
        {q.x, q.y, along[k] / f, across[k] / f, rgba, half / f, -radius / f - 1.0f});
  }
  quad(v, v + 1, v + 2, v + 3);
}

void Tessellator::tile(P a, P b, uint32_t rgba) {
  float x0 = std::min(a.x, b.x), x1 = std::max(a.x, b.x);
  float y0 = std::min(a.y, b.y), y1 = std::max(a.y, b.y);
  if (x1 <= x0 || y1 <= y0 || culled(x0, y0, x1, y1)) return;
  // A tile continuing the last one to the right in the same colour (a heat-map row) widens it:
  // tiles are not feathered, so the picture is the same with fewer triangles.
  const size_t nv = out_->vertices.size();
  if (nv >= 4 && nv == lastTileEnd_ && out_->calls.size() == lastTileCalls_) {
    Vertex* t = &out_->vertices[nv - 4];
    if (t[0].rgba == rgba && t[1].x == x0 && t[1].y == y0 && t[2].y == y1) {
      t[1].x = x1;
      t[2].x = x1;
      return;
    }
  }
  uint32_t v = vertex({x0, y0}, rgba);
  vertex({x1, y0}, rgba);
  vertex({x1, y1}, rgba);
  vertex({x0, y1}, rgba);
  quad(v, v + 1, v + 2, v + 3);
  lastTileEnd_ = out_->vertices.size();
  lastTileCalls_ = out_->calls.size();
}

// An image as one quad over [a, b] with the texture coordinates of its corners: texel rows
// follow a -> b whatever the space's y direction. Nearest sampling at pixel centres picks the
// texel whose cell holds the centre, the same pixels a grid of tiles would fill.
void Tessellator::image(const DrawList::Command& cmd, P a, P b, const uint32_t* texels) {
  if (cmd.imageWidth == 0 || cmd.imageHeight == 0) return;
  float x0 = std::min(a.x, b.x), x1 = std::max(a.x, b.x);
  float y0 = std::min(a.y, b.y), y1 = std::max(a.y, b.y);
  if (x1 <= x0 || y1 <= y0 || culled(x0, y0, x1, y1)) return;
  batch(Shading::kImage, static_cast<int>(out_->images.size()));
  out_->images.push_back({texels, cmd.imageWidth, cmd.imageHeight});
  const uint32_t rgba = cmd.color.packed();
  const uint32_t v = static_cast<uint32_t>(out_->vertices.size());
  out_->vertices.push_back({a.x, a.y, 0.0f, 0.0f, rgba, kFar, kFar});
  out_->vertices.push_back({b.x, a.y, 1.0f, 0.0f, rgba, kFar, kFar});
  out_->vertices.push_back({b.x, b.y, 1.0f, 1.0f, rgba, kFar, kFar});
  out_->vertices.push_back({a.x, b.y, 0.0f, 1.0f, rgba, kFar, kFar});
  quad(v, v + 1, v + 2, v + 3);
}

}  // namespace engine
