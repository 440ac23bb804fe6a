// Turns a DrawList into one indexed triangle mesh in screen pixels (CPU only, no GL).
// Fills are anti-aliased geometrically, as in Dear ImGui: every edge gets a feather strip whose
// outer vertices have alpha 0, so coverage ramps linearly across featherPx centred on the true
// edge. Lines, stroked paths (one quad per segment) and arrow heads (one triangle) are
// anti-aliased per fragment from their edge distances instead, and discs and round-capped lines
// are one quad each with a per-fragment capsule coverage: llvmpipe sets up a fraction of the
// triangles and shades each pixel block once rather than once per feather strip. Adjacent
// tiles of one colour merge into one quad. All shapes share one shader, so consecutive commands
// share a draw call; a new one starts only where the clip rectangle changes, at text (the glyph
// atlas) and at each image. On llvmpipe a draw call costs about as much as a thousand small
// triangles. Layering follows call order.
#pragma once

#include <cstdint>
#include <vector>

#include "engine/render/draw_list.h"
#include "engine/render/font.h"

namespace engine {

/// One vertex: screen position (px), RGBA8 colour (r in the lowest byte) and, for text, the
/// atlas UV in (u, v). For shapes (u, v, s, t) are distances, in feathers, to the four edges of
/// a quad: the fragment's coverage is clamp(min(u, v, s, t), 0, 1), which anti-aliases a line
/// in one quad. Shapes feathered through alpha instead use large distances (coverage 1).
/// Round shapes (discs, round-capped lines) carry (along, across, half core length,
/// -radius - 1) instead, in feathers; see shaders/shape.frag.glsl.
struct Vertex {
  float x = 0, y = 0;
  float u = 0, v = 0;
  uint32_t rgba = 0;
  float s = 0, t = 0;
};

/// Which fragment shader a draw call needs.
enum class Shading : uint8_t {
  kShape,  ///< vertex colour times the coverage from the edge distances or capsule (see Vertex)
  kText,   ///< vertex colour times the glyph atlas' coverage
  kImage,  ///< vertex colour times the call's image texel (nearest)
};

/// The texels of one DrawList::image, pointing into the draw list (valid while it is).
struct MeshImage {
  const uint32_t* texels = nullptr;  ///< width * height RGBA8, row 0 first
  uint32_t width = 0;
  uint32_t height = 0;
};

/// A range of the index buffer drawn with one shader and scissor rectangle (px, top-left).
struct DrawCall {
  uint32_t firstIndex = 0;
  uint32_t indexCount = 0;
  int clipX = 0, clipY = 0, clipW = 0, clipH = 0;
  Shading shading = Shading::kShape;
  int image = -1;  ///< kImage: index into Mesh::images
};

/// The tessellated frame. Reuse one Mesh per frame: clear() keeps capacity.
struct Mesh {
  std::vector<Vertex> vertices;
  std::vector<uint32_t> indices;
  std::vector<DrawCall> calls;
  std::vector<MeshImage> images;

  /// Empties the mesh, keeping capacity.
  void clear() {
    vertices.clear();
    indices.clear();
    calls.clear();
    images.clear();
  }
};

/// Quality knobs of the tessellation.
struct TessellatorConfig {
  float featherPx = 1.0f;       ///< width of the anti-aliasing ramp across edges, px
  float circleErrorPx = 0.2f;   ///< largest gap between a circle and its polygon, px
  int minCircleSegments = 12;   ///< fewest segments of a full circle
  int maxCircleSegments = 256;  ///< most segments of a full circle
  float miterLimit = 4.0f;      ///< longest mitre of a join, in half widths
  /// Round-capped lines up to this width get square caps (the difference is sub-pixel).
  float roundCapMinWidthPx = 4.0f;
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
  void batch(Shading shading, int image = -1);
  uint32_t vertex(P p, uint32_t rgba);

  void strokeLine(P a, P b, float width, uint32_t rgba, LineCap cap);
  void strokePath(bool closed, float width, uint32_t rgba);
  void fillPath(uint32_t rgba, bool convex);
  void dedupePath(bool closed);
  void circlePath(P c, float r);
  void arrow(P a, P b, float width, float head, uint32_t rgba);
  void edgeTriangle(P a, P b, P c, uint32_t rgba);
  void capsule(P a, P b, float radius, uint32_t rgba);
  void tile(P a, P b, uint32_t rgba);
  void image(const DrawList::Command& cmd, P a, P b, const uint32_t* texels);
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
  size_t lastTileEnd_ = 0;     ///< vertex count right after the last tile (0: none yet)
  size_t lastTileCalls_ = 0;   ///< draw-call count at that time
};

}  // namespace engine
