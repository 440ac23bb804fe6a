#include "app/gui/map_edit.h"

#include <gtest/gtest.h>

#include "app/gui/tool_common.h"

namespace gui {
namespace {

engine::Map sample() {
  engine::Map m;
  m.walls.push_back({Vec2(0, 0), Vec2(4, 0), 0});   // 0
  m.walls.push_back({Vec2(4, 0), Vec2(4, 3), 2});   // 1
  m.walls.push_back({Vec2(10, 0), Vec2(12, 0), 0}); // 2
  m.landmarks.push_back({1, Vec2(2, 1), 3});
  m.landmarks.push_back({3, Vec2(11, 1), 1});
  engine::Region disc;
  disc.kind = engine::Region::Kind::kDisc;
  disc.center = Vec2(2, 2);
  disc.radius = 0.5;
  m.goals.push_back(disc);
  engine::Region poly;
  poly.polygon = {Vec2(5, 5), Vec2(6, 5), Vec2(6, 6)};
  m.starts.push_back(poly);
  return m;
}

TEST(MapEdit, PickPrefersLandmarksThenWallsThenRegions) {
  engine::Map m = sample();
  auto hit = pickElement(m, Vec2(2.05, 0.95), 0.2);
  ASSERT_TRUE(hit.has_value());
  EXPECT_EQ(hit->kind, ElementKind::kLandmark);
  EXPECT_EQ(hit->index, 0);
  hit = pickElement(m, Vec2(3.9, 1.5), 0.2);
  ASSERT_TRUE(hit.has_value());
  EXPECT_EQ(*hit, (ElementRef{ElementKind::kWall, 1}));
  hit = pickElement(m, Vec2(2.2, 2.1), 0.1);
  ASSERT_TRUE(hit.has_value());
  EXPECT_EQ(hit->kind, ElementKind::kGoal);
  EXPECT_FALSE(pickElement(m, Vec2(8, 8), 0.2).has_value());
}

TEST(MapEdit, BoxSelectTakesWhatLiesInside) {
  engine::Map m = sample();
  Selection s = boxSelect(m, Vec2(4.5, 3.5), Vec2(-0.5, -0.5));
  EXPECT_EQ(s.walls, (std::vector<int>{0, 1}));
  EXPECT_EQ(s.landmarks, (std::vector<int>{0}));
  EXPECT_EQ(s.goals, (std::vector<int>{0}));
  EXPECT_TRUE(s.starts.empty());
  ASSERT_TRUE(deleteSelection(m, s));
  ASSERT_EQ(m.walls.size(), 1u);
  EXPECT_DOUBLE_EQ(m.walls[0].a.x(), 10.0);
  EXPECT_EQ(m.landmarks.size(), 1u);
  EXPECT_EQ(m.landmarks[0].id, 3);
  EXPECT_TRUE(m.goals.empty());
  EXPECT_FALSE(deleteSelection(m, Selection{}));
}

TEST(MapEdit, SelectionToggleMergeClamp) {
  Selection s;
  s.add({ElementKind::kWall, 3});
  s.add({ElementKind::kWall, 1});
  s.add({ElementKind::kWall, 3});
  EXPECT_EQ(s.walls, (std::vector<int>{1, 3}));
  s.toggle({ElementKind::kWall, 1});
  EXPECT_EQ(s.walls, (std::vector<int>{3}));
  Selection t;
  t.add({ElementKind::kLandmark, 0});
  s.merge(t);
  EXPECT_EQ(s.size(), 2u);
  engine::Map m = sample();
  s.clamp(m);
  EXPECT_TRUE(s.walls.empty());  // wall 3 does not exist
}

TEST(MapEdit, MoveSelection) {
  engine::Map m = sample();
  Selection s;
  s.add({ElementKind::kWall, 1});
  s.add({ElementKind::kGoal, 0});
  s.add({ElementKind::kStart, 0});
  ASSERT_TRUE(moveSelection(m, s, Vec2(1, -1)));
  EXPECT_EQ(m.walls[1].a, Vec2(5, -1));
  EXPECT_EQ(m.walls[0].b, Vec2(4, 0));
  EXPECT_EQ(m.goals[0].center, Vec2(3, 1));
  EXPECT_EQ(m.starts[0].polygon[2], Vec2(7, 5));
}

TEST(MapEdit, DoorCutsAGapCentredOnTheClick) {
  engine::Map m = sample();
  auto plan = planDoor(m, Vec2(1.5, 0.1), 1.0, 0.2);
  ASSERT_TRUE(plan.has_value());
  EXPECT_EQ(plan->wall, 0);
  EXPECT_NEAR(plan->from.x(), 1.0, 1e-12);
  EXPECT_NEAR(plan->to.x(), 2.0, 1e-12);
  ASSERT_TRUE(cutDoor(m, *plan, 0.05));
  ASSERT_EQ(m.walls.size(), 4u);
  EXPECT_EQ(m.walls[0].b, Vec2(1, 0));
  EXPECT_EQ(m.walls[1].a, Vec2(2, 0));
  EXPECT_EQ(m.walls[1].b, Vec2(4, 0));
  // Near the end of a wall the gap shifts to stay on it; the short rest is dropped.
  m = sample();
  plan = planDoor(m, Vec2(3.98, 0.0), 1.0, 0.2);
  ASSERT_TRUE(plan.has_value());
  EXPECT_NEAR(plan->to.x(), 4.0, 1e-12);
  ASSERT_TRUE(cutDoor(m, *plan, 0.05));
  EXPECT_EQ(m.walls[0].b, Vec2(3, 0));
  EXPECT_EQ(m.walls[1].a, Vec2(4, 0));  // the next wall is untouched
  // Walls not longer than the door are refused.
  engine::Map small;
  small.walls.push_back({Vec2(0, 0), Vec2(0.8, 0), 0});
  EXPECT_FALSE(planDoor(small, Vec2(0.4, 0), 1.0, 0.2).has_value());
}

TEST(MapEdit, LandmarkIdsAndEndpoints) {
  engine::Map m = sample();
  EXPECT_EQ(nextLandmarkId(m), 2);
  m.landmarks.push_back({2, Vec2(0, 0), 1});
  EXPECT_EQ(nextLandmarkId(m), 4);
  auto e = nearestEndpoint(m, Vec2(4.05, 0.02), 0.1);
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(*e, Vec2(4, 0));
  ASSERT_TRUE(moveEndpoint(m, Vec2(4, 0), Vec2(4.5, 0)));
  EXPECT_EQ(m.walls[0].b, Vec2(4.5, 0));
  EXPECT_EQ(m.walls[1].a, Vec2(4.5, 0));
}

TEST(ToolCommon, ParseLengthAngle) {
  double len = 0, ang = 0;
  bool has = false;
  ASSERT_TRUE(parseLengthAngle("2.5", len, ang, has));
  EXPECT_DOUBLE_EQ(len, 2.5);
  EXPECT_FALSE(has);
  ASSERT_TRUE(parseLengthAngle("3,-45", len, ang, has));
  EXPECT_DOUBLE_EQ(len, 3.0);
  EXPECT_DOUBLE_EQ(ang, -45.0);
  EXPECT_TRUE(has);
  ASSERT_TRUE(parseLengthAngle("1.5 < 90", len, ang, has));
  EXPECT_DOUBLE_EQ(ang, 90.0);
  EXPECT_FALSE(parseLengthAngle("", len, ang, has));
  EXPECT_FALSE(parseLengthAngle("-1", len, ang, has));
  EXPECT_FALSE(parseLengthAngle("2,x", len, ang, has));
  EXPECT_FALSE(parseLengthAngle("2,3,4", len, ang, has));
}

}  // namespace
}  // namespace gui
