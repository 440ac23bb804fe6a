// Two-layer map pictures for the window. The base layer (map, Q field, decision states, problem
// markers) is rendered only when it changes; the overlay (RLPR regions, perception, trail,
// robot, tool previews, legends) is rendered over a transparent clear whenever the run moves,
// and the picture the window shows is the base with the overlay blended on top — copied and
// blended only inside the rectangles the overlay covers now or covered last time. On llvmpipe
// a Q field costs tens of milliseconds to draw; the trail on top of it costs almost nothing.
#pragma once

#include <string>
#include <vector>

#include "engine/render/draw_list.h"

namespace gui {

/// A rectangle of framebuffer pixels, rows counted from the top; [x0, x1) x [y0, y1).
struct PixelRect {
  int x0 = 0;
  int y0 = 0;
  int x1 = 0;
  int y1 = 0;
  /// True if it holds no pixel.
  bool empty() const { return x1 <= x0 || y1 <= y0; }
  /// Number of pixels.
  long area() const { return empty() ? 0L : static_cast<long>(x1 - x0) * (y1 - y0); }
};

/// The smallest rectangle holding both.
PixelRect unite(const PixelRect& a, const PixelRect& b);
/// True if the rectangles share a pixel.
bool overlaps(const PixelRect& a, const PixelRect& b);

/// Rectangles of a width x height viewport covering everything `list` draws through `camera`
/// (lines widened by their width, discs by their radius, text by its measured box, each by
/// padPx more for the feathered edges), merged until none overlap and at most maxRects remain.
std::vector<PixelRect> coverage(const engine::DrawList& list, const engine::Camera& camera,
                                int width, int height, int maxRects, double padPx);

/// Rectangles merged until none overlap (so that blending each once blends every pixel once)
/// and at most maxRects remain (merging the pair whose union grows least first).
std::vector<PixelRect> mergeRects(std::vector<PixelRect> rects, int maxRects);

/// The composed picture: a framebuffer the size of the layers and the GL program that blends
/// the overlay into it. Needs the GL context that was current at init().
class LayerCompositor {
 public:
  LayerCompositor() = default;
  ~LayerCompositor();
  LayerCompositor(const LayerCompositor&) = delete;
  LayerCompositor& operator=(const LayerCompositor&) = delete;

  /// Compiles the blend program; false with a message on failure.
  bool init(std::string& error);
  /// Composes base framebuffer `baseFbo` and premultiplied overlay texture `overlayTexture`
  /// (both width x height, top row first) into the picture. `fresh`: the base changed (or the
  /// size did), so the whole picture is copied; else only where the overlay was or is now.
  /// `rects` (from coverage()) must not overlap.
  void compose(unsigned baseFbo, unsigned overlayTexture, int width, int height, bool fresh,
               const std::vector<PixelRect>& rects);
  /// GL framebuffer of the picture (0 before the first compose()).
  unsigned framebuffer() const { return fbo_; }
  /// GL texture of the picture, top row first.
  unsigned texture() const { return texture_; }
  /// Pixels copied and blended by the last compose() (what it cost, for tests and benchmarks).
  long lastCopied() const { return copied_; }
  long lastBlended() const { return blended_; }

 private:
  void resize(int width, int height);

  unsigned program_ = 0;
  unsigned vao_ = 0;
  int overlayUniform_ = -1;
  unsigned fbo_ = 0;
  unsigned texture_ = 0;
  int width_ = 0;
  int height_ = 0;
  std::vector<PixelRect> previous_;  // the overlay's rectangles in the picture now
  long copied_ = 0;
  long blended_ = 0;
};

}  // namespace gui
