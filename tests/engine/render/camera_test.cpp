#include <gtest/gtest.h>

#include "engine/render/draw_list.h"

namespace engine {
namespace {

void expectNear(const Vec2& a, const Vec2& b, double tol = 1e-9) {
  EXPECT_NEAR(a.x(), b.x(), tol);
  EXPECT_NEAR(a.y(), b.y(), tol);
}

TEST(Camera, CentreMapsToViewportCentreAndWorldYPointsUp) {
  Camera cam(Vec2(3.0, -2.0), 40.0, 640, 480);
  expectNear(cam.worldToScreen(Vec2(3.0, -2.0)), Vec2(320.0, 240.0));
  // One metre right is 40 px right; one metre up is 40 px up (smaller screen y).
  expectNear(cam.worldToScreen(Vec2(4.0, -2.0)), Vec2(360.0, 240.0));
  expectNear(cam.worldToScreen(Vec2(3.0, -1.0)), Vec2(320.0, 200.0));
  EXPECT_DOUBLE_EQ(cam.toPixels(0.25), 10.0);
}

TEST(Camera, WorldScreenRoundTrip) {
  const Camera cams[] = {Camera(Vec2(0, 0), 1.0, 100, 100),
                         Camera(Vec2(12.5, -7.25), 73.3, 1280, 720),
                         Camera(Vec2(-1e3, 2e3), 0.01, 33, 17)};
  for (const Camera& cam : cams)
    for (double x : {-50.0, -0.3, 0.0, 7.7, 1234.5})
      for (double y : {-9.0, 0.0, 0.001, 88.0}) {
        Vec2 w(x, y);
        expectNear(cam.screenToWorld(cam.worldToScreen(w)), w, 1e-9 * (1.0 + w.norm()));
        Vec2 s(x * 3, y * 5);
        expectNear(cam.worldToScreen(cam.screenToWorld(s)), s, 1e-7 * (1.0 + s.norm()));
      }
}

TEST(Camera, ZoomAtKeepsThePointUnderTheCursorFixed) {
  Camera cam(Vec2(5.0, 3.0), 50.0, 800, 600);
  const Vec2 cursor(123.0, 456.0);
  const Vec2 under = cam.screenToWorld(cursor);
  for (double f : {1.25, 0.5, 3.0, 0.9}) {
    cam.zoomAt(cursor, f);
    expectNear(cam.screenToWorld(cursor), under, 1e-9);
  }
  EXPECT_NEAR(cam.zoom(), 50.0 * 1.25 * 0.5 * 3.0 * 0.9, 1e-9);
}

TEST(Camera, ZoomIsClamped) {
  Camera cam(Vec2(0, 0), 1.0, 100, 100);
  cam.zoomAt(Vec2(10, 10), 1e-12);
  EXPECT_DOUBLE_EQ(cam.zoom(), Camera::kMinZoom);
  cam.setZoom(1e12);
  EXPECT_DOUBLE_EQ(cam.zoom(), Camera::kMaxZoom);
}

TEST(Camera, PanMovesTheContentWithTheDrag) {
  Camera cam(Vec2(1.0, 1.0), 20.0, 400, 300);
  const Vec2 p(2.0, 4.0);
  const Vec2 before = cam.worldToScreen(p);
  cam.pan(Vec2(15.0, -8.0));
  expectNear(cam.worldToScreen(p), before + Vec2(15.0, -8.0));
}

TEST(Camera, FitCentresTheBoxWithTheMargin) {
  Camera cam;
  cam.fit(Vec2(0.0, 0.0), Vec2(20.0, 12.0), 1280, 720, 20.0);
  EXPECT_EQ(cam.width(), 1280);
  EXPECT_EQ(cam.height(), 720);
  // Height is the binding dimension: (720 - 40) / 12 px per metre.
  EXPECT_NEAR(cam.zoom(), 680.0 / 12.0, 1e-9);
  expectNear(cam.worldToScreen(Vec2(10.0, 6.0)), Vec2(640.0, 360.0));
  expectNear(cam.worldToScreen(Vec2(0.0, 12.0)), Vec2(640.0 - 10.0 * 680.0 / 12.0, 20.0));
  expectNear(cam.worldToScreen(Vec2(20.0, 0.0)), Vec2(640.0 + 10.0 * 680.0 / 12.0, 700.0));
  // Corners in any order give the same view; a wide box binds the width instead.
  Camera other;
  other.fit(Vec2(20.0, 12.0), Vec2(0.0, 0.0), 1280, 720, 20.0);
  EXPECT_DOUBLE_EQ(other.zoom(), cam.zoom());
  other.fit(Vec2(0.0, 0.0), Vec2(100.0, 1.0), 1280, 720, 40.0);
  EXPECT_NEAR(other.zoom(), 1200.0 / 100.0, 1e-9);
}

TEST(Camera, VisibleWorldIsTheViewport) {
  Camera cam(Vec2(2.0, 1.0), 10.0, 200, 100);
  Vec2 lo, hi;
  cam.visibleWorld(lo, hi);
  expectNear(lo, Vec2(-8.0, -4.0));
  expectNear(hi, Vec2(12.0, 6.0));
}

}  // namespace
}  // namespace engine
