#include "app/gui/snapping.h"

#include <gtest/gtest.h>

#include <cmath>

namespace gui {
namespace {

TEST(Snapping, GridWithoutAnchor) {
  engine::Map m;
  SnapConfig c;
  Snapped s = snapPoint(Vec2(1.13, 2.38), nullptr, m, 50.0, c, false);
  EXPECT_EQ(s.kind, SnapKind::kGrid);
  EXPECT_DOUBLE_EQ(s.point.x(), 1.25);
  EXPECT_DOUBLE_EQ(s.point.y(), 2.5);
}

TEST(Snapping, FifteenDegreeStepsFromAnchor) {
  engine::Map m;
  SnapConfig c;
  Vec2 a(1.0, 1.0);
  // 17° and 3.1 m from the anchor: 15° and a length on the 0.25 m grid.
  double ang = engine::degToRad(17.0);
  Snapped s = snapPoint(a + 3.1 * Vec2(std::cos(ang), std::sin(ang)), &a, m, 50.0, c, false);
  EXPECT_EQ(s.kind, SnapKind::kAngle);
  Vec2 d = s.point - a;
  EXPECT_NEAR(engine::radToDeg(std::atan2(d.y(), d.x())), 15.0, 1e-9);
  EXPECT_NEAR(d.norm(), 3.0, 1e-9);
  // 83° snaps to 90°.
  ang = engine::degToRad(83.0);
  s = snapPoint(a + 2.0 * Vec2(std::cos(ang), std::sin(ang)), &a, m, 50.0, c, false);
  EXPECT_NEAR(s.point.x(), 1.0, 1e-9);
  EXPECT_NEAR(s.point.y(), 3.0, 1e-9);
}

TEST(Snapping, EndpointsWinAndAltTurnsItOff) {
  engine::Map m;
  m.walls.push_back({Vec2(2.0, 2.0), Vec2(4.07, 2.0), 0});
  SnapConfig c;
  // 10 px at 50 px/m = 0.2 m capture radius.
  Snapped s = snapPoint(Vec2(4.0, 2.1), nullptr, m, 50.0, c, false);
  EXPECT_EQ(s.kind, SnapKind::kEndpoint);
  EXPECT_DOUBLE_EQ(s.point.x(), 4.07);
  s = snapPoint(Vec2(4.0, 2.4), nullptr, m, 50.0, c, false);
  EXPECT_EQ(s.kind, SnapKind::kGrid);
  s = snapPoint(Vec2(4.01, 2.11), nullptr, m, 50.0, c, true);
  EXPECT_EQ(s.kind, SnapKind::kNone);
  EXPECT_DOUBLE_EQ(s.point.x(), 4.01);
  EXPECT_DOUBLE_EQ(s.point.y(), 2.11);
  // The anchor itself is not a snap target for the next point.
  Vec2 anchor(2.0, 2.0);
  s = snapPoint(Vec2(2.05, 2.05), &anchor, m, 50.0, c, false);
  EXPECT_NE(s.kind, SnapKind::kEndpoint);
}

TEST(Snapping, RoundTo) {
  EXPECT_DOUBLE_EQ(roundTo(0.37, 0.25), 0.25);
  EXPECT_DOUBLE_EQ(roundTo(-0.38, 0.25), -0.5);
  EXPECT_DOUBLE_EQ(roundTo(1.0, 0.0), 1.0);
}

}  // namespace
}  // namespace gui
