// Rendering on the headless EGL context: exact clears, orientation, coverage of anti-aliased
// primitives (integrated intensity equals the ideal area), blending, clipping and resizing.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/render/egl_context.h"
#include "tests/engine/render/gl_test_util.h"

namespace engine {
namespace {

class RendererTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string error;
    renderer_ = test::sharedRenderer(error);
    ASSERT_NE(renderer_, nullptr) << error;
  }
  std::vector<uint8_t> draw(const DrawList& dl, int w = 128, int h = 96,
                            Color clear = colors::kBlack) {
    return test::renderImage(dl, Camera(Vec2(0, 0), 10.0, w, h), clear, w, h);
  }
  Renderer* renderer_ = nullptr;
};

const uint8_t* pixel(const std::vector<uint8_t>& img, int w, int x, int y) {
  return &img[static_cast<size_t>((y * w + x) * 4)];
}

TEST_F(RendererTest, ClearFillsEveryPixelExactly) {
  DrawList empty;
  std::vector<uint8_t> img = draw(empty, 64, 48, Color::rgb8(12, 34, 56, 255));
  ASSERT_EQ(img.size(), 64u * 48u * 4u);
  for (size_t i = 0; i < img.size(); i += 4) {
    ASSERT_EQ(img[i], 12);
    ASSERT_EQ(img[i + 1], 34);
    ASSERT_EQ(img[i + 2], 56);
    ASSERT_EQ(img[i + 3], 255);
  }
  EXPECT_EQ(renderer_->width(), 64);
  EXPECT_EQ(renderer_->height(), 48);
  EXPECT_EQ(renderer_->stats().drawCalls, 0u);
}

TEST_F(RendererTest, ScreenTopIsTheFirstRowAndWorldUpIsUp) {
  DrawList dl;
  dl.setSpace(Space::kScreen);
  dl.tile(Vec2(0, 0), Vec2(16, 8), Color::rgb8(255, 0, 0));  // top-left, screen space
  dl.setSpace(Space::kWorld);
  dl.tile(Vec2(2, 2), Vec2(4, 4), Color::rgb8(0, 255, 0));  // world up-right of the centre
  std::vector<uint8_t> img = draw(dl);
  EXPECT_EQ(pixel(img, 128, 3, 3)[0], 255);
  EXPECT_EQ(pixel(img, 128, 3, 92)[0], 0);
  // World (3, 3) at zoom 10 around (0, 0) in 128 x 96: screen (94, 18).
  EXPECT_EQ(pixel(img, 128, 94, 18)[1], 255);
  EXPECT_EQ(pixel(img, 128, 94, 78)[1], 0);
}

TEST_F(RendererTest, LineCoverageEqualsItsWidth) {
  for (float w : {0.5f, 1.0f, 2.0f, 3.5f, 8.0f}) {
    DrawList dl;
    dl.setSpace(Space::kScreen);
    dl.line(Vec2(10, 40.3), Vec2(118, 40.3), colors::kWhite, w);
    std::vector<uint8_t> img = draw(dl);
    // Integrate one column away from the ends: the ideal coverage is the width.
    double column = test::channelSum(img, 128, 0, 64, 0, 65, 96);
    EXPECT_NEAR(column, w, 0.04 * w + 0.03) << "width " << w;
  }
}

TEST_F(RendererTest, DiscAndPolygonCoverageEqualsTheirArea) {
  DrawList dl;
  dl.setSpace(Space::kScreen);
  dl.disc(Vec2(40.25, 47.5), 30.0, colors::kWhite);
  std::vector<Vec2> ell = {{80, 10}, {120, 10}, {120, 30}, {100, 30}, {100, 80}, {80, 80}};
  dl.polygon(ell, Color::rgb8(0, 255, 0));
  std::vector<uint8_t> img = draw(dl);
  EXPECT_NEAR(test::channelSum(img, 128, 0, 0, 0, 75, 96), kPi * 900.0, 0.005 * kPi * 900.0);
  EXPECT_NEAR(test::channelSum(img, 128, 1, 75, 0, 128, 96), 40 * 20 + 20 * 50, 4.0);
}

TEST_F(RendererTest, RoundCapsAndThinRingsKeepTheirCoverage) {
  // A round-capped line covers its rectangle plus a disc of its width (capsule area).
  DrawList dl;
  dl.setSpace(Space::kScreen);
  dl.line(Vec2(20.3, 30.6), Vec2(90.3, 30.6), colors::kWhite, 10.0f, LineCap::kRound);
  std::vector<uint8_t> img = draw(dl);
  EXPECT_NEAR(test::channelSum(img, 128, 0, 0, 0, 128, 96), 70 * 10 + kPi * 25, 3.0);
  // A stroked square outline: four sides of width 2 around a 40 x 30 box.
  dl.clear();
  dl.setSpace(Space::kScreen);
  dl.rectOutline(Vec2(30.5, 20.5), Vec2(70.5, 50.5), colors::kWhite, 2.0f);
  img = draw(dl);
  EXPECT_NEAR(test::channelSum(img, 128, 0, 0, 0, 128, 96), 2 * 42 * 2 + 2 * 28 * 2, 4.0);
}

TEST_F(RendererTest, ImagesShowOneTexelPerCellLikeTiles) {
  // Two texels side by side over 40 x 20 pixels (a world-space heat map would look the same):
  // each half takes its texel's colour exactly, with straight alpha blended over the clear.
  DrawList dl;
  dl.setSpace(Space::kScreen);
  std::span<uint32_t> tex = dl.image(Vec2(10, 10), Vec2(50, 30), 2, 1);
  tex[0] = Color::rgb8(255, 0, 0).packed();
  tex[1] = Color::rgb8(0, 0, 255, 128).packed();
  std::vector<uint8_t> img = draw(dl, 128, 96, colors::kWhite);
  const uint8_t* left = pixel(img, 128, 10, 10);
  EXPECT_EQ(left[0], 255);
  EXPECT_EQ(left[1], 0);
  EXPECT_EQ(left[2], 0);
  const uint8_t* right = pixel(img, 128, 49, 29);
  EXPECT_NEAR(right[0], 127, 1);
  EXPECT_NEAR(right[2], 255, 1);
  EXPECT_EQ(pixel(img, 128, 29, 20)[1], 0);     // the red texel reaches x = 30
  EXPECT_NEAR(pixel(img, 128, 30, 20)[1], 127, 1);  // the blue one starts there
  EXPECT_EQ(pixel(img, 128, 50, 20)[1], 255);   // nothing beyond the rectangle
  EXPECT_EQ(pixel(img, 128, 20, 30)[1], 255);
}

TEST_F(RendererTest, TranslucentColoursBlendInCallOrder) {
  DrawList dl;
  dl.setSpace(Space::kScreen);
  dl.tile(Vec2(0, 0), Vec2(64, 96), Color::rgb8(0, 0, 255));
  dl.tile(Vec2(32, 0), Vec2(128, 96), Color::rgb8(255, 0, 0, 128));
  std::vector<uint8_t> img = draw(dl, 128, 96, colors::kWhite);
  const uint8_t* over = pixel(img, 128, 48, 50);  // red 50 % over blue
  EXPECT_NEAR(over[0], 128, 1);
  EXPECT_EQ(over[1], 0);
  EXPECT_NEAR(over[2], 127, 1);
  EXPECT_EQ(over[3], 255);
  const uint8_t* onWhite = pixel(img, 128, 100, 50);
  EXPECT_EQ(onWhite[0], 255);
  EXPECT_NEAR(onWhite[1], 127, 1);
}

TEST_F(RendererTest, ClipRectanglesBoundDrawing) {
  DrawList dl;
  dl.setSpace(Space::kScreen);
  dl.pushClip(Vec2(20, 10), Vec2(60, 50));
  dl.tile(Vec2(0, 0), Vec2(128, 96), colors::kWhite);
  dl.popClip();
  dl.tile(Vec2(100, 80), Vec2(110, 90), colors::kWhite);
  std::vector<uint8_t> img = draw(dl);
  EXPECT_DOUBLE_EQ(test::channelSum(img, 128, 0, 0, 0, 128, 96), 40 * 40 + 100);
  EXPECT_EQ(pixel(img, 128, 20, 10)[0], 255);
  EXPECT_EQ(pixel(img, 128, 19, 10)[0], 0);
  EXPECT_EQ(pixel(img, 128, 60, 30)[0], 0);
  EXPECT_EQ(renderer_->stats().drawCalls, 2u);
}

TEST_F(RendererTest, TextInksInsideItsMeasuredBox) {
  DrawList dl;
  dl.setSpace(Space::kScreen);
  const Vec2 box = DrawList::measureText("Hello ψ", 20.0f);
  dl.text(Vec2(10, 20), "Hello ψ", colors::kWhite, 20.0f);
  std::vector<uint8_t> img = draw(dl);
  const int x1 = 10 + static_cast<int>(std::ceil(box.x())), y1 = 20 + static_cast<int>(box.y());
  double inside = test::channelSum(img, 128, 0, 8, 18, x1 + 2, y1 + 2);
  double all = test::channelSum(img, 128, 0, 0, 0, 128, 96);
  EXPECT_GT(inside, 60.0);  // a few glyphs' worth of ink
  EXPECT_DOUBLE_EQ(inside, all);
  EXPECT_EQ(renderer_->stats().drawCalls, 1u);
  EXPECT_EQ(renderer_->stats().vertices, 4u * 6u);  // six inked glyphs, the space has none
}

TEST_F(RendererTest, ResizeChangesTheReadback) {
  DrawList dl;
  std::vector<uint8_t> img = draw(dl, 30, 20);
  EXPECT_EQ(img.size(), 30u * 20u * 4u);
  img = draw(dl, 256, 10);
  EXPECT_EQ(img.size(), 256u * 10u * 4u);
  EXPECT_EQ(renderer_->height(), 10);
  EXPECT_NE(renderer_->framebufferTexture(), 0u);
  EXPECT_NE(renderer_->framebuffer(), 0u);
}

TEST_F(RendererTest, MultisamplingResolvesIntoTheReadableFramebuffer) {
  RendererConfig cfg;
  cfg.samples = 4;
  cfg.width = 128;
  cfg.height = 96;
  Renderer msaa(cfg);
  std::string error;
  ASSERT_TRUE(msaa.init(error)) << error;
  EXPECT_EQ(msaa.samples(), 4);
  DrawList dl;
  dl.setSpace(Space::kScreen);
  dl.disc(Vec2(64, 48), 30.0, colors::kWhite);
  msaa.render(dl, Camera(Vec2(0, 0), 1.0, 128, 96), colors::kBlack);
  std::vector<uint8_t> img;
  msaa.readPixels(img);
  ASSERT_EQ(img.size(), 128u * 96u * 4u);
  EXPECT_NEAR(test::channelSum(img, 128, 0, 0, 0, 128, 96), kPi * 900.0, 0.01 * kPi * 900.0);
  EXPECT_EQ(pixel(img, 128, 64, 48)[0], 255);
}

TEST(RendererInit, FailsClearlyWithoutACurrentContext) {
  std::string error;
  ASSERT_NE(test::sharedRenderer(error), nullptr) << error;
  EglContext other;
  ASSERT_TRUE(other.create(error)) << error;
  EXPECT_NE(other.rendererName(), "");
  other.destroy();  // nothing is current now
  Renderer r;
  EXPECT_FALSE(r.init(error));
  EXPECT_EQ(error,
            "renderer: need OpenGL 3.3 core, the current context is 0.0 (is a context current?)");
  // Later tests need the shared context current again.
  ASSERT_NE(test::sharedRenderer(error), nullptr);
}

}  // namespace
}  // namespace engine
