// Golden images of every primitive on 256 x 256 frames, rendered headless on llvmpipe.
// Regenerate after an intended change with RLPR_UPDATE_GOLDEN=1 and look at the PNGs.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "tests/engine/render/gl_test_util.h"

namespace engine {
namespace {

constexpr int kSize = 256;
// Tolerance: the same Mesa build reproduces these images bit for bit; another llvmpipe version
// may round blending and interpolation differently (1-2 levels everywhere) and flip single MSAA
// samples on exact edges (up to 1/4 coverage = 64 levels in isolated pixels). A mean of 0.5
// levels still catches a missing, moved or recoloured primitive (a 1 px line across the frame
// alone moves the mean by about 1.5).
constexpr int kMaxTolerance = 72;
constexpr double kMeanTolerance = 0.5;

const Color kBackground = Color::rgb8(250, 250, 246);
const Color kInk = Color::rgb8(30, 30, 40);

Camera screenCamera() { return Camera(Vec2(kSize / 2.0, kSize / 2.0), 1.0, kSize, kSize); }

void expectGolden(const std::string& name, const DrawList& list, const Camera& camera) {
  std::string error;
  ASSERT_NE(test::sharedRenderer(error), nullptr) << error;
  std::vector<uint8_t> rgba = test::renderImage(list, camera, kBackground, kSize, kSize);
  std::string failure = test::checkGolden(name, rgba, kSize, kSize, kMaxTolerance, kMeanTolerance);
  EXPECT_TRUE(failure.empty()) << failure;
}

TEST(Golden, LinesOfSeveralWidthsAnglesAndCaps) {
  DrawList dl;
  dl.setSpace(Space::kScreen);
  const float widths[] = {0.5f, 1.0f, 2.0f, 3.5f, 6.0f};
  for (int i = 0; i < 5; ++i) {
    float y = 14.0f + 20.0f * static_cast<float>(i);
    dl.line(Vec2(10, y), Vec2(120, y + 6.0 * i), kInk, widths[i]);
  }
  // A fan of 1.5 px lines at 10 degree steps shows the anti-aliasing at every angle.
  for (int k = 0; k < 10; ++k) {
    double a = degToRad(10.0 * k);
    dl.line(Vec2(135, 110), Vec2(135 + 110 * std::cos(a), 110 - 110 * std::sin(a)),
            Color::rgb8(0, 90, 200), 1.5f);
  }
  const LineCap caps[] = {LineCap::kButt, LineCap::kSquare, LineCap::kRound};
  for (int i = 0; i < 3; ++i) {
    double x = 30 + 80 * i;
    dl.line(Vec2(x - 20, 140), Vec2(x + 20, 180), Color::rgb8(200, 40, 40), 10.0f, caps[i]);
    dl.line(Vec2(x - 20, 140), Vec2(x + 20, 180), colors::kWhite, 1.0f);
  }
  const std::vector<Vec2> zigzag = {{15, 240},  {55, 200},  {95, 240}, {135, 200},
                                    {175, 240}, {215, 205}, {240, 235}};
  dl.polyline(zigzag, Color::rgb8(20, 150, 60), 4.0f);
  expectGolden("lines", dl, screenCamera());
}

TEST(Golden, ConcavePolygonsAndTranslucentOverlap) {
  DrawList dl;
  dl.setSpace(Space::kScreen);
  std::vector<Vec2> star;
  for (int k = 0; k < 10; ++k) {
    double a = kPi / 2 + k * kPi / 5, r = k % 2 == 0 ? 60.0 : 24.0;
    star.emplace_back(70 + r * std::cos(a), 75 - r * std::sin(a));
  }
  dl.polygon(star, Color::rgb8(240, 180, 20));
  const std::vector<Vec2> ell = {{140, 20}, {240, 20},  {240, 50},
                                 {175, 50}, {175, 130}, {140, 130}};
  dl.polygon(ell, Color::rgb8(60, 120, 200));
  // Three translucent discs: every overlap shows the blend order.
  dl.disc(Vec2(90, 180), 45, Color::rgb8(230, 25, 75, 128));
  dl.disc(Vec2(140, 180), 45, Color::rgb8(60, 180, 75, 128));
  dl.disc(Vec2(115, 215), 45, Color::rgb8(0, 130, 200, 128));
  // Adjacent translucent squares (RLPR sectors) must not show a dark seam.
  dl.rect(Vec2(190, 150), Vec2(220, 240), Color::rgb8(145, 30, 180, 100));
  dl.rect(Vec2(220, 150), Vec2(250, 240), Color::rgb8(145, 30, 180, 100));
  expectGolden("polygons", dl, screenCamera());
}

TEST(Golden, DiscsCirclesArrowsAndRects) {
  DrawList dl;
  dl.setSpace(Space::kScreen);
  const double radii[] = {1.5, 3, 6, 12, 24};
  double x = 10;
  for (double r : radii) {
    dl.disc(Vec2(x + r, 40), r, kInk);
    dl.circle(Vec2(x + r, 100), r, Color::rgb8(200, 40, 40), 1.5f);
    x += 2 * r + 12;
  }
  for (int k = 0; k < 8; ++k) {
    double a = k * kPi / 4;
    Vec2 c(70, 190);
    dl.arrow(c + 12 * Vec2(std::cos(a), -std::sin(a)), c + 55 * Vec2(std::cos(a), -std::sin(a)),
             Color::rgb8(0, 110, 60), 2.0f, 10.0f);
  }
  dl.rect(Vec2(150, 140), Vec2(240, 180), Color::rgb8(70, 240, 240));
  dl.rectOutline(Vec2(150, 140), Vec2(240, 180), kInk, 2.0f);
  dl.rectOutline(Vec2(150.5, 195.5), Vec2(240.5, 240.5), kInk, 1.0f);
  expectGolden("shapes", dl, screenCamera());
}

TEST(Golden, TextAtThreeSizesStylesAndAlignments) {
  DrawList dl;
  dl.setSpace(Space::kScreen);
  dl.text(Vec2(8, 6), "Q(λ) ε=0.15 γ→1", kInk, 12.0f);
  dl.text(Vec2(8, 22), "ψ ζ σ ρ α μ θ ± ≥ ≤ ∞ ⊥ äöü ß", kInk, 16.0f);
  dl.text(Vec2(8, 44), "Office 42", kInk, 40.0f, Align::kTopLeft, FontStyle::kBold);
  dl.line(Vec2(128, 100), Vec2(128, 180), Color::rgb8(200, 40, 40), 1.0f);
  dl.text(Vec2(128, 110), "left", kInk, 16.0f, Align::kTopLeft);
  dl.text(Vec2(128, 135), "centre", kInk, 16.0f, Align::kTop);
  dl.text(Vec2(128, 160), "right", kInk, 16.0f, Align::kTopRight);
  dl.text(Vec2(30, 200), "y axis", Color::rgb8(0, 90, 200), 14.0f, Align::kCenter,
          FontStyle::kRegular, static_cast<float>(kPi / 2));
  dl.text(Vec2(150, 215), "two\nlines", Color::rgb8(0, 110, 60), 20.0f, Align::kCenter);
  expectGolden("text", dl, screenCamera());
}

// A small world scene: walls, a robot, a goal; drawn through two different cameras.
DrawList worldScene() {
  DrawList dl;
  const std::vector<Vec2> room = {{0, 0}, {6, 0}, {6, 4}, {0, 4}};
  dl.tile(Vec2(4.5, 2.5), Vec2(5.5, 3.5), Color::rgb8(60, 180, 75, 90));
  dl.polyline(room, kInk, 3.0f, true);
  dl.line(Vec2(3, 0), Vec2(3, 2.6), Color::rgb8(0, 130, 200), 3.0f, LineCap::kRound);
  dl.disc(Vec2(1.5, 1.0), 0.2, Color::rgb8(230, 25, 75));
  dl.arrow(Vec2(1.5, 1.0), Vec2(1.5 + 0.6, 1.0 + 0.35), kInk, 1.5f, 8.0f);
  dl.circle(Vec2(5.0, 3.0), 0.5, Color::rgb8(60, 180, 75), 2.0f);
  dl.text(Vec2(5.0, 3.0), "goal", kInk, 12.0f, Align::kCenter);
  return dl;
}

TEST(Golden, CameraFitZoomAndPan) {
  DrawList dl = worldScene();
  Camera cam;
  cam.fit(Vec2(0, 0), Vec2(6, 4), kSize, kSize, 10.0);
  expectGolden("camera_fit", dl, cam);
  cam.zoomAt(cam.worldToScreen(Vec2(1.5, 1.0)), 2.5);
  cam.pan(Vec2(40, -20));
  expectGolden("camera_zoomed", dl, cam);
}

TEST(Golden, WorldAndScreenSpacesClipAndHeatMap) {
  DrawList dl;
  // World: a heat map of seamless tiles and a 1 m grid.
  for (int i = 0; i < 16; ++i)
    for (int j = 0; j < 16; ++j) {
      float t = static_cast<float>(i + j) / 30.0f;
      dl.tile(Vec2(i * 0.5, j * 0.5), Vec2(i * 0.5 + 0.5, j * 0.5 + 0.5),
              Color::lerp(Color::rgb8(40, 40, 160), Color::rgb8(250, 200, 40), t));
    }
  for (int k = 0; k <= 8; ++k) {
    dl.line(Vec2(k, 0), Vec2(k, 8), colors::kWhite.withAlpha(0.5f), 1.0f);
    dl.line(Vec2(0, k), Vec2(8, k), colors::kWhite.withAlpha(0.5f), 1.0f);
  }
  // Screen: a legend box in the corner, and a clipped label.
  dl.setSpace(Space::kScreen);
  dl.rect(Vec2(150, 8), Vec2(248, 48), colors::kWhite.withAlpha(0.85f));
  dl.rectOutline(Vec2(150, 8), Vec2(248, 48), kInk, 1.0f);
  dl.tile(Vec2(158, 16), Vec2(170, 28), Color::rgb8(40, 40, 160));
  dl.text(Vec2(176, 22), "Q low", kInk, 12.0f, Align::kLeft);
  dl.tile(Vec2(158, 30), Vec2(170, 42), Color::rgb8(250, 200, 40));
  dl.text(Vec2(176, 36), "Q high", kInk, 12.0f, Align::kLeft);
  dl.pushClip(Vec2(10, 200), Vec2(90, 240));
  dl.rect(Vec2(0, 190), Vec2(256, 256), Color::rgb8(200, 40, 40, 160));
  dl.text(Vec2(12, 220), "clipped text runs out", colors::kWhite, 16.0f, Align::kLeft);
  dl.popClip();
  Camera cam(Vec2(4, 4), 28.0, kSize, kSize);
  expectGolden("spaces", dl, cam);
}

}  // namespace
}  // namespace engine
