#include "engine/render/tessellator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace engine {
namespace {

const GlyphAtlas& atlas() {
  static const GlyphAtlas a = [] {
    GlyphAtlas built;
    std::string error;
    EXPECT_TRUE(built.build(GlyphAtlasConfig{}, error)) << error;
    return built;
  }();
  return a;
}

const Camera kScreen(Vec2(100, 100), 1.0, 200, 200);  // world = screen pixels, y flipped

double triArea(const std::vector<float>& xy, uint32_t a, uint32_t b, uint32_t c) {
  return 0.5 * ((xy[2 * b] - xy[2 * a]) * (xy[2 * c + 1] - xy[2 * a + 1]) -
                (xy[2 * b + 1] - xy[2 * a + 1]) * (xy[2 * c] - xy[2 * a]));
}

void expectTriangulates(std::vector<float> xy) {
  for (int winding = 0; winding < 2; ++winding) {
    const size_t n = xy.size() / 2;
    double area = 0.0;
    for (size_t i = 0, j = n - 1; i < n; j = i++)
      area += 0.5 * (xy[2 * j] * xy[2 * i + 1] - xy[2 * i] * xy[2 * j + 1]);
    std::vector<uint32_t> scratch, tris;
    Tessellator::triangulate(xy, scratch, tris);
    ASSERT_EQ(tris.size() % 3, 0u);
    EXPECT_LE(tris.size() / 3, n - 2);
    double sum = 0.0;
    for (size_t t = 0; t < tris.size(); t += 3) {
      double a = triArea(xy, tris[t], tris[t + 1], tris[t + 2]);
      EXPECT_GE(a * area, 0.0) << "triangle " << t / 3 << " has the wrong orientation";
      sum += a;
    }
    EXPECT_NEAR(sum, area, 1e-3 * std::abs(area));
    // Reverse the winding for the second round.
    std::vector<float> rev;
    for (size_t i = n; i-- > 0;) rev.insert(rev.end(), {xy[2 * i], xy[2 * i + 1]});
    xy = rev;
  }
}

TEST(Triangulate, ConcavePolygonsInBothWindings) {
  expectTriangulates({0, 0, 4, 0, 4, 1, 1, 1, 1, 3, 0, 3});  // L
  std::vector<float> star;
  for (int k = 0; k < 14; ++k) {
    double a = k * 3.14159265358979 / 7, r = k % 2 ? 1.0 : 3.0;
    star.insert(star.end(),
                {static_cast<float>(r * std::cos(a)), static_cast<float>(r * std::sin(a))});
  }
  expectTriangulates(star);
  const std::vector<float> comb = {0, 0, 9, 0, 9, 3, 8, 3, 8, 1, 7, 1, 7, 3, 6, 3, 6, 1, 5, 1,
                                   5, 3, 4, 3, 4, 1, 3, 1, 3, 3, 2, 3, 2, 1, 1, 1, 1, 3, 0, 3};
  expectTriangulates(comb);
  // Collinear points along an edge add no triangles but keep the area.
  expectTriangulates({0, 0, 1, 0, 2, 0, 3, 0, 3, 2, 0, 2});
}

TEST(Tessellator, DrawCallsSplitOnlyAtClipChangesAndTextRuns) {
  Tessellator tess(atlas());
  DrawList dl;
  Mesh mesh;
  tess.run(dl, kScreen, 200, 200, mesh);
  EXPECT_TRUE(mesh.calls.empty());
  dl.setSpace(Space::kScreen);
  dl.disc(Vec2(50, 50), 10, colors::kBlack);
  dl.line(Vec2(0, 0), Vec2(100, 100), colors::kBlack);
  dl.text(Vec2(10, 10), "two labels", colors::kBlack);
  dl.text(Vec2(10, 30), "in one call", colors::kBlack);
  dl.rect(Vec2(0, 0), Vec2(5, 5), colors::kBlack);
  tess.run(dl, kScreen, 200, 200, mesh);
  // Disc and line share the shape program; the text run gets its own call.
  ASSERT_EQ(mesh.calls.size(), 3u);
  EXPECT_EQ(mesh.calls[0].shading, Shading::kShape);
  EXPECT_EQ(mesh.calls[0].indexCount, 6u + 6u);  // the disc and the line: one quad each
  EXPECT_EQ(mesh.calls[1].shading, Shading::kText);
  EXPECT_EQ(mesh.calls[2].shading, Shading::kShape);
  EXPECT_EQ(mesh.calls[0].clipW, 200);
  EXPECT_EQ(mesh.calls[0].clipH, 200);
  EXPECT_EQ(mesh.calls[1].indexCount, 6u * 18u);  // 21 characters, three of them spaces
  dl.clear();
  dl.setSpace(Space::kScreen);
  dl.disc(Vec2(50, 50), 10, colors::kBlack);
  dl.pushClip(Vec2(10.5, 20), Vec2(60, 300));
  dl.disc(Vec2(50, 50), 10, colors::kBlack);
  dl.popClip();
  dl.disc(Vec2(150, 150), 10, colors::kBlack);
  dl.pushClip(Vec2(0, 0), Vec2(1, 1));
  dl.disc(Vec2(150, 150), 10, colors::kBlack);  // culled: the empty call is dropped
  dl.popClip();
  tess.run(dl, kScreen, 200, 200, mesh);
  ASSERT_EQ(mesh.calls.size(), 3u);
  EXPECT_EQ(mesh.calls[1].clipX, 10);
  EXPECT_EQ(mesh.calls[1].clipY, 20);
  EXPECT_EQ(mesh.calls[1].clipW, 50);
  EXPECT_EQ(mesh.calls[1].clipH, 180);  // clamped to the viewport
  EXPECT_EQ(mesh.calls[2].clipW, 200);
  uint32_t total = 0;
  for (const DrawCall& c : mesh.calls) total += c.indexCount;
  EXPECT_EQ(total, mesh.indices.size());
}

TEST(Tessellator, CullsWhatIsOutsideAndSkipsTransparent) {
  Tessellator tess(atlas());
  DrawList dl;
  Mesh mesh;
  dl.line(Vec2(500, 500), Vec2(600, 600), colors::kBlack, 3.0f);
  dl.disc(Vec2(-300, 50), 20, colors::kBlack);
  dl.text(Vec2(900, 900), "far away", colors::kBlack);
  dl.disc(Vec2(100, 100), 20, colors::kTransparent);
  tess.run(dl, kScreen, 200, 200, mesh);
  EXPECT_TRUE(mesh.vertices.empty());
}

TEST(Tessellator, WorldPointsGoThroughTheCamera) {
  Tessellator tess(atlas());
  DrawList dl;
  Mesh mesh;
  const Camera cam(Vec2(2.0, 1.0), 50.0, 200, 200);
  dl.tile(Vec2(2.0, 1.0), Vec2(3.0, 1.5), colors::kBlack);  // tiles have exactly 4 corners
  tess.run(dl, cam, 200, 200, mesh);
  ASSERT_EQ(mesh.vertices.size(), 4u);
  ASSERT_EQ(mesh.indices.size(), 6u);
  float x0 = 1e9f, x1 = -1e9f, y0 = 1e9f, y1 = -1e9f;
  for (const Vertex& v : mesh.vertices) {
    x0 = std::min(x0, v.x), x1 = std::max(x1, v.x), y0 = std::min(y0, v.y), y1 = std::max(y1, v.y);
    EXPECT_EQ(v.rgba, 0xFF000000u);
  }
  EXPECT_FLOAT_EQ(x0, 100.0f);
  EXPECT_FLOAT_EQ(x1, 150.0f);
  EXPECT_FLOAT_EQ(y0, 75.0f);  // 0.5 m up is 25 px up
  EXPECT_FLOAT_EQ(y1, 100.0f);
}

TEST(Tessellator, EdgesAreFeatheredHalfAPixelEachWay) {
  TessellatorConfig cfg;
  cfg.featherPx = 1.0f;
  Tessellator tess(atlas(), cfg);
  DrawList dl;
  Mesh mesh;
  dl.setSpace(Space::kScreen);
  dl.rect(Vec2(10, 20), Vec2(30, 50), Color::rgb8(255, 0, 0, 200));
  tess.run(dl, kScreen, 200, 200, mesh);
  ASSERT_EQ(mesh.vertices.size(), 8u);  // inner and outer ring
  for (const Vertex& v : mesh.vertices) {
    const bool inner = (v.rgba >> 24) == 200;
    EXPECT_TRUE(inner || (v.rgba >> 24) == 0);
    EXPECT_EQ(v.rgba & 0xFFFFFFu, 0x0000FFu);
    const float d = inner ? 0.5f : -0.5f;
    EXPECT_TRUE(std::abs(v.x - (10 + d)) < 1e-4f || std::abs(v.x - (30 - d)) < 1e-4f) << v.x;
    EXPECT_TRUE(std::abs(v.y - (20 + d)) < 1e-4f || std::abs(v.y - (50 - d)) < 1e-4f) << v.y;
  }
  // A line thinner than the feather keeps its coverage by lowering alpha.
  dl.clear();
  dl.setSpace(Space::kScreen);
  dl.line(Vec2(10, 10), Vec2(50, 10), colors::kBlack, 0.5f);
  tess.run(dl, kScreen, 200, 200, mesh);
  uint32_t maxAlpha = 0;
  for (const Vertex& v : mesh.vertices) maxAlpha = std::max(maxAlpha, v.rgba >> 24);
  EXPECT_EQ(maxAlpha, 128u);
}

TEST(Tessellator, ShapesNeedFewTrianglesWithExactEdgeDistances) {
  Tessellator tess(atlas());
  DrawList dl;
  Mesh mesh;
  dl.setSpace(Space::kScreen);
  // A disc and a round-capped wall: one quad each, carrying the capsule (radius as -r - 1).
  dl.disc(Vec2(50, 50), 10, colors::kBlack);
  dl.line(Vec2(20, 100), Vec2(80, 100), colors::kBlack, 6.0f, LineCap::kRound);
  tess.run(dl, kScreen, 200, 200, mesh);
  ASSERT_EQ(mesh.vertices.size(), 8u);
  EXPECT_EQ(mesh.indices.size(), 12u);
  EXPECT_FLOAT_EQ(mesh.vertices[0].t, -11.0f);  // disc radius 10
  EXPECT_FLOAT_EQ(mesh.vertices[0].s, 0.0f);    // no core segment
  EXPECT_FLOAT_EQ(mesh.vertices[4].t, -4.0f);   // half width 3
  EXPECT_FLOAT_EQ(mesh.vertices[4].s, 30.0f);   // half the 60 px core
  for (int k = 4; k < 8; ++k) EXPECT_FLOAT_EQ(std::abs(mesh.vertices[k].u), 33.5f);  // 30 + 3 + .5
  // An arrow: the shaft's quad and the head as one triangle whose corners are 0 feathers from
  // the two edges they lie on.
  dl.clear();
  dl.setSpace(Space::kScreen);
  dl.arrow(Vec2(10, 10), Vec2(60, 10), colors::kBlack, 2.0f, 10.0f);
  tess.run(dl, kScreen, 200, 200, mesh);
  ASSERT_EQ(mesh.indices.size(), 6u + 3u);
  for (size_t k = 4; k < 7; ++k) {
    const Vertex& v = mesh.vertices[k];
    float d[3] = {v.u, v.v, v.s};
    int zeros = 0;
    for (float x : d) zeros += std::abs(x) < 1e-3f ? 1 : 0;
    EXPECT_EQ(zeros, 2) << k;
    EXPECT_GE(std::min({d[0], d[1], d[2]}), -1e-3f);
  }
  // The tip pokes out half a feather beyond x = 60 along the bisector (never less).
  float tip = std::max({mesh.vertices[4].x, mesh.vertices[5].x, mesh.vertices[6].x});
  EXPECT_GT(tip, 60.5f);
  // A stroked path: one quad per segment.
  dl.clear();
  dl.setSpace(Space::kScreen);
  dl.polyline({Vec2(10, 10), Vec2(50, 10), Vec2(50, 50), Vec2(90, 50)}, colors::kBlack, 3.0f);
  dl.rectOutline(Vec2(100, 100), Vec2(150, 140), colors::kBlack, 2.0f);
  tess.run(dl, kScreen, 200, 200, mesh);
  EXPECT_EQ(mesh.indices.size(), 6u * (3u + 4u));
  ASSERT_EQ(mesh.calls.size(), 1u);
  // Its first corner lies on the outer edge of the first segment (distance 0 to it).
  EXPECT_FLOAT_EQ(mesh.vertices[0].u, 0.0f);
  EXPECT_FLOAT_EQ(mesh.vertices[0].v, 4.0f);  // (1.5 + 0.5) * 2 feathers across
}

TEST(Tessellator, AdjacentTilesOfOneColourMergeAndImagesAreOneQuad) {
  Tessellator tess(atlas());
  DrawList dl;
  Mesh mesh;
  dl.setSpace(Space::kScreen);
  for (int i = 0; i < 5; ++i)
    dl.tile(Vec2(10 + 10 * i, 10), Vec2(20 + 10 * i, 20), i < 3 ? colors::kBlack : colors::kWhite);
  dl.tile(Vec2(10, 20), Vec2(20, 30), colors::kBlack);  // the next row starts a new quad
  tess.run(dl, kScreen, 200, 200, mesh);
  ASSERT_EQ(mesh.vertices.size(), 12u);
  EXPECT_FLOAT_EQ(mesh.vertices[1].x, 40.0f);  // three black tiles
  EXPECT_FLOAT_EQ(mesh.vertices[5].x, 60.0f);  // two white ones
  // An image: its own call, the texels handed through, UVs following min -> max.
  dl.clear();
  dl.setSpace(Space::kScreen);
  dl.tile(Vec2(0, 0), Vec2(5, 5), colors::kBlack);
  std::span<uint32_t> tex = dl.image(Vec2(10, 30), Vec2(40, 10), 3, 2);
  ASSERT_EQ(tex.size(), 6u);
  EXPECT_EQ(tex[5], 0u);  // transparent until filled
  tex[5] = 0xFF00FF00u;
  dl.tile(Vec2(0, 0), Vec2(5, 5), colors::kBlack);
  tess.run(dl, kScreen, 200, 200, mesh);
  ASSERT_EQ(mesh.calls.size(), 3u);
  EXPECT_EQ(mesh.calls[1].shading, Shading::kImage);
  EXPECT_EQ(mesh.calls[1].indexCount, 6u);
  ASSERT_EQ(mesh.images.size(), 1u);
  EXPECT_EQ(mesh.calls[1].image, 0);
  EXPECT_EQ(mesh.images[0].width, 3u);
  EXPECT_EQ(mesh.images[0].height, 2u);
  EXPECT_EQ(mesh.images[0].texels[5], 0xFF00FF00u);
  const Vertex& first = mesh.vertices[4];
  EXPECT_FLOAT_EQ(first.x, 10.0f);
  EXPECT_FLOAT_EQ(first.y, 30.0f);  // min's row: texel row 0, v = 0
  EXPECT_FLOAT_EQ(first.u, 0.0f);
  EXPECT_FLOAT_EQ(first.v, 0.0f);
  EXPECT_FLOAT_EQ(mesh.vertices[6].u, 1.0f);
  EXPECT_FLOAT_EQ(mesh.vertices[6].v, 1.0f);
}

TEST(Tessellator, TextFollowsAlignmentAndMeasureText) {
  Tessellator tess(atlas());
  DrawList dl;
  Mesh mesh;
  dl.setSpace(Space::kScreen);
  const Align aligns[] = {Align::kLeft, Align::kCenter, Align::kRight};
  const double w = DrawList::measureText("Mimimum", 20.0f).x();
  for (int k = 0; k < 3; ++k) {
    dl.clear();
    dl.setSpace(Space::kScreen);
    dl.text(Vec2(100, 100), "Mimimum", colors::kBlack, 20.0f, aligns[k]);
    tess.run(dl, kScreen, 200, 200, mesh);
    ASSERT_EQ(mesh.vertices.size(), 4u * 7u);
    float x0 = 1e9f, x1 = -1e9f, y0 = 1e9f, y1 = -1e9f;
    for (const Vertex& v : mesh.vertices) {
      x0 = std::min(x0, v.x), x1 = std::max(x1, v.x), y0 = std::min(y0, v.y),
      y1 = std::max(y1, v.y);
    }
    // The ink spans the measured width up to the side bearings (a few px at 20 px).
    const double left = 100.0 - 0.5 * k * w;
    EXPECT_NEAR(x0, left, 3.0) << k;
    EXPECT_NEAR(x1, left + w, 3.0) << k;
    // Middle alignment: capitals sit around the anchor line.
    EXPECT_LT(y0, 100.0f);
    EXPECT_GT(y1, 100.0f);
    EXPECT_GT(y0, 100.0f - 10.0f);
  }
}

TEST(Tessellator, WarmRunsReuseTheirBuffers) {
  Tessellator tess(atlas());
  DrawList dl;
  Mesh mesh;
  for (int i = 0; i < 50; ++i) {
    std::vector<Vec2> poly = {{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 3}, {0, 3}};
    dl.polygon(poly, colors::kBlack);
    dl.circle(Vec2(i * 0.1, 0), 0.5, colors::kBlack, 2.0f);
    dl.text(Vec2(0, i * 0.1), "label", colors::kBlack);
  }
  const Camera cam(Vec2(2, 2), 40.0, 200, 200);
  tess.run(dl, cam, 200, 200, mesh);
  const Vertex* vdata = mesh.vertices.data();
  const uint32_t* idata = mesh.indices.data();
  const size_t vcount = mesh.vertices.size();
  tess.run(dl, cam, 200, 200, mesh);
  EXPECT_EQ(mesh.vertices.data(), vdata);
  EXPECT_EQ(mesh.indices.data(), idata);
  EXPECT_EQ(mesh.vertices.size(), vcount);
}

TEST(GlyphAtlas, BakesEverySizeOfBothFaces) {
  const GlyphAtlas& a = atlas();
  EXPECT_EQ(a.width(), 2048);
  EXPECT_GT(a.height(), 0);
  EXPECT_EQ(a.bakedSize(a.sizeIndexFor(12.0f)), 13.0f);
  EXPECT_EQ(a.bakedSize(a.sizeIndexFor(16.0f)), 16.0f);
  EXPECT_EQ(a.bakedSize(a.sizeIndexFor(500.0f)), 64.0f);
  const FontMetrics& fm = FontMetrics::get();
  const BakedGlyph& m = a.glyph(FontStyle::kBold, a.sizeIndexFor(64.0f), fm.glyphIndex(U'M'));
  EXPECT_NEAR(m.x1 - m.x0, 64.0f * 0.62f, 10.0f);  // an M is about 0.6 of the size wide
  EXPECT_LT(m.y0, -30.0f);                         // above the baseline
  // Its texels hold ink: the stems of a 64 px M are fully covered.
  const float aw = static_cast<float>(a.width()), ah = static_cast<float>(a.height());
  int fullTexels = 0;
  for (int y = static_cast<int>(m.v0 * ah); y < static_cast<int>(m.v1 * ah); ++y)
    for (int x = static_cast<int>(m.u0 * aw); x < static_cast<int>(m.u1 * aw); ++x)
      fullTexels += a.pixels()[static_cast<size_t>(y * a.width() + x)] == 255;
  EXPECT_GT(fullTexels, 200);
  std::string error;
  GlyphAtlas tooSmall;
  GlyphAtlasConfig cfg;
  cfg.width = 128;
  cfg.maxHeight = 256;
  EXPECT_FALSE(tooSmall.build(cfg, error));
  EXPECT_EQ(error,
            "glyph atlas: the glyphs do not fit into 128x256 texels; bake fewer or smaller sizes");
}

}  // namespace
}  // namespace engine
