// Turns a DrawList into one indexed triangle mesh in screen pixels (CPU only, no GL).
// Anti-aliasing is geometric, as in Dear ImGui: every edge gets a feather strip whose outer
// vertices have alpha 0, so coverage ramps linearly across featherPx centred on the true edge.
// Consecutive commands share a draw call; a new one starts where the clip rectangle changes or
// where text (sampling the glyph atlas) follows shapes (which sample nothing: on llvmpipe a
// texture fetch per fragment would double the fill cost), so layering follows call order.
#pragma once

#include <cstdint>
#include <vector>

#include "engine/render/draw_list.h"
#include "engine/render/font.h"

namespace engine {

/// One vertex: screen position (px), atlas UV, RGBA8 colour (r in the lowest byte).
struct Vertex {
  float x = 0, y = 0;
  float u = 0, v = 0;
  uint32_t rgba = 0;
};

/// A range of the index buffer drawn with one scissor rectangle (px, top-left origin).
struct DrawCall {
  uint32_t firstIndex = 0;
  uint32_t indexCount = 0;
  int clipX = 0, clipY = 0, clipW = 0, clipH = 0;
  bool textured = false;  ///< glyph quads: the fragment colour's alpha is times atlas coverage
};

/// The tessellated frame. Reuse one Mesh per frame: clear() keeps capacity.
struct Mesh {
  std::vector<Vertex> vertices;
  std::vector<uint32_t> indices;
  std::vector<DrawCall> calls;

  /// Empties the mesh, keeping capacity.
  void clear() {
    vertices.clear();
    indices.clear();
    calls.clear();
  }
};

/// Quality knobs of the tessellation.
struct TessellatorConfig {
  float featherPx = 1.0f;          ///< width of the anti-aliasing ramp across edges, px
  float circleErrorPx = 0.2f;      ///< largest gap between a circle and its polygon, px
  int minCircleSegments = 12;      ///< fewest segments of a full circle
  int maxCircleSegments = 256;     ///< most segments of a full circle
  float miterLimit = 4.0f;         ///< longest mitre of a join, in half widths
  /// Butt and square lines narrower than this skip the feather across their ends (invisible
  /// at that width), which halves their triangles: llvmpipe pays per triangle.
  float endFeatherMinWidthPx = 2.5f;
  float arrowHeadWidth = 0.8f;     ///< arrow head width / head length
  float arrowMaxHeadShare = 0.6f;  ///< the head takes at most this share of a short arrow
};

/// Tessellates draw lists; holds scratch buffers so that a warm tessellator does not allocate.
class Tessellator {
 public:
  /// atlas must outlive the tessellator.
  explicit Tessellator(const GlyphAtlas& atlas, const TessellatorConfig& config = {});

  /// Replaces out by the tessellation of list, seen through camera, in a viewport of
  /// width x height pixels.
  void run(const DrawList& list, const Camera& camera, int width, int height, Mesh& out);

  /// Triangulates a simple polygon (xy = x0, y0, x1, y1, ...; either winding) by ear
  /// clipping, appending index triples into the points to tris. Public for tests.
  static void triangulate(const std::vector<float>& xy, std::vector<uint32_t>& scratch,
                          std::vector<uint32_t>& tris);

 private:
  struct P {
    float x, y;
  };
  struct Clip {
    float x0, y0, x1, y1;
  };

  P toScreen(Space space, const Vec2& p) const;
  float toPixels(Space space, double length) const;
  bool culled(float x0, float y0, float x1, float y1) const;
  void batch(bool textured);
  uint32_t vertex(P p, uint32_t rgba);

  void strokeLine(P a, P b, float width, uint32_t rgba, LineCap cap);
  void strokePath(bool closed, float width, uint32_t rgba);
  void fillPath(uint32_t rgba, bool convex);
  void dedupePath(bool closed);
  void circlePath(P c, float r);
  void arrow(P a, P b, float width, float head, uint32_t rgba);
  void tile(P a, P b, uint32_t rgba);
  void text(const DrawList::Command& cmd, P anchor, std::string_view bytes);
  void quad(uint32_t a, uint32_t b, uint32_t c, uint32_t d);

  const GlyphAtlas& atlas_;
  TessellatorConfig config_;
  const Camera* camera_ = nullptr;
  Mesh* out_ = nullptr;
  std::vector<Clip> clips_;
  std::vector<P> path_;        ///< the path being stroked or filled
  std::vector<P> normals_;     ///< scratch: per-point mitre vectors
  std::vector<float> xy_;      ///< scratch for triangulate
  std::vector<uint32_t> ear_;  ///< scratch for triangulate
  std::vector<uint32_t> tri_;  ///< scratch for triangulate
};

}  // namespace engine
