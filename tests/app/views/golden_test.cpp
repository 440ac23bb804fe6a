// Golden images of every view on the small test office, rendered headless on llvmpipe at
// 640 x 400 with UI scale 0.75 (the panel must fit beside the map). Each view is drawn with its
// legend. Regenerate after an intended change with RLPR_UPDATE_GOLDEN=1 and look at the PNGs.
#include <gtest/gtest.h>

#include <cmath>

#include "app/lab/views/frame.h"
#include "app/lab/views/plot_view.h"
#include "tests/app/views/view_test_util.h"

namespace lab::views {
namespace {

constexpr int kWidth = 640;
constexpr int kHeight = 400;
// Tolerance: the same Mesa build reproduces these images bit for bit. Another llvmpipe build
// may round blending differently (1-2 levels everywhere) and flip single MSAA samples on exact
// edges and glyph outlines (up to about 1/4 coverage, 64 levels, in isolated pixels; 80 allows
// for two flipped samples on a dark-on-light edge). A mean of 0.6 levels still catches a
// missing, moved or recoloured element: one 2 px wall segment of 1 m on this scale alone moves
// the mean by more than 1.
constexpr int kMaxTolerance = 80;
constexpr double kMeanTolerance = 0.6;

// The robot in the west room, facing the doorway (north-east).
const engine::Pose kPose{2.6, 1.9, engine::degToRad(20.0)};

ViewStyle testStyle() {
  ViewStyle s;
  s.scale = 0.75f;
  return s;
}

void expectFrame(const std::string& name, const FrameContent& content, const ViewSet& views,
                 const engine::Camera* camera = nullptr) {
  std::string error;
  Offscreen* screen = test::sharedScreen(kWidth, kHeight, error);
  ASSERT_NE(screen, nullptr) << error;
  ViewStyle style = testStyle();
  engine::Camera cam = camera ? *camera : frameCamera(content, views, kWidth, kHeight, style);
  engine::DrawList list;
  composeFrame(content, views, FrameConfig{}, style, cam, list);
  screen->render(list, cam, style.background);
  std::vector<uint8_t> rgba;
  screen->read(rgba);
  std::string failure = test::checkGolden(name, rgba, kWidth, kHeight, kMaxTolerance,
                                          kMeanTolerance);
  EXPECT_TRUE(failure.empty()) << failure;
}

ViewSet only(bool ViewSet::*member, bool map = true) {
  ViewSet v;
  v.map = map;
  v.*member = true;
  return v;
}

TEST(ViewGolden, Map) {
  engine::Map map = test::smallOffice();
  FrameContent c;
  c.map = &map;
  expectFrame("map", c, ViewSet{});
}

TEST(ViewGolden, RobotWithFadingTrails) {
  auto session = test::makeSession();
  Scene scene;
  captureScene(session->perception(), kPose, scene);
  Trail trail;
  // Three earlier episodes and the current one, as lines of poses.
  for (int e = 0; e < 4; ++e) {
    trail.beginEpisode(Vec2(1.0, 0.8 + 0.3 * e));
    for (int k = 1; k <= 8; ++k)
      trail.add(Vec2(1.0 + 0.2 * k, 0.8 + 0.3 * e + 0.1 * std::sin(k * 0.9)));
  }
  FrameContent c;
  c.map = &session->map();
  c.scene = &scene;
  c.trail = &trail;
  expectFrame("robot", c, only(&ViewSet::robot));
}

TEST(ViewGolden, PerceptionGroundTruth) {
  auto session = test::makeSession();
  Scene scene;
  captureScene(session->perception(), kPose, scene);
  ASSERT_EQ(scene.rays.size(), 7u);
  FrameContent c;
  c.map = &session->map();
  c.scene = &scene;
  ViewSet v = only(&ViewSet::perception);
  v.robot = true;
  expectFrame("perception", c, v);
}

TEST(ViewGolden, PerceptionLaser) {
  TrainConfig config = test::testConfig();
  config.sensors.source = engine::SensorSource::kLaser;
  auto session = test::makeSession(config);
  Scene scene;
  captureScene(session->perception(), kPose, scene);
  ASSERT_TRUE(scene.laser);
  ASSERT_FALSE(scene.percept.laserPoints.empty());
  FrameContent c;
  c.map = &session->map();
  c.scene = &scene;
  ViewSet v = only(&ViewSet::perception);
  v.robot = true;
  expectFrame("perception_laser", c, v);
}

TEST(ViewGolden, RlprOverlayZoomedInWithLabels) {
  auto session = test::makeSession();
  Scene scene;
  captureScene(session->perception(), kPose, scene);
  ASSERT_EQ(scene.geometry.regions.size(), 13u);
  FrameContent c;
  c.map = &session->map();
  c.scene = &scene;
  ViewSet v = only(&ViewSet::rlpr);
  v.robot = true;
  // 90 px per metre around the robot: the near regions are 36-45 px, large enough for labels.
  engine::Camera cam(Vec2(kPose.x + 0.9, kPose.y), 90.0, kWidth, kHeight);
  expectFrame("rlpr", c, v, &cam);
}

TEST(ViewGolden, QFieldBestHeading) {
  auto session = test::makeSession();
  test::fillAgentByHand(*session);
  QField field;
  sampleQField(*session, QFieldConfig{}, field);
  ASSERT_GT(field.known, 0);
  ASSERT_GT(field.unknown, 0);
  FrameContent c;
  c.map = &session->map();
  c.field = &field;
  expectFrame("qfield", c, only(&ViewSet::q));
}

TEST(ViewGolden, DecisionStates) {
  auto session = test::makeSession();
  test::fillAgentByHand(*session);
  QFieldConfig config;
  config.bestHeading = false;
  config.headingDeg = 0.0;
  // Few samples per structure in the small office: a lower bar than SITSA's defaults, so the
  // picture shows both kinds of state.
  config.sitsa = rl::SitsaConfig{};
  config.sitsa->certThreshold = 0.75;
  config.sitsa->minSamples = 3;
  QField field;
  sampleQField(*session, config, field);
  FrameContent c;
  c.map = &session->map();
  c.field = &field;
  expectFrame("decision", c, only(&ViewSet::decision));
}

TEST(ViewGolden, AllViewsTogether) {
  auto session = test::makeSession();
  test::fillAgentByHand(*session);
  QField field;
  sampleQField(*session, QFieldConfig{}, field);
  Scene scene;
  captureScene(session->perception(), kPose, scene);
  Trail trail;
  trail.beginEpisode(Vec2(1.0, 1.0));
  trail.add(Vec2(1.8, 1.4));
  FrameContent c;
  c.map = &session->map();
  c.scene = &scene;
  c.trail = &trail;
  c.field = &field;
  ViewSet all{true, true, true, true, true, true, true};
  expectFrame("all_views", c, all);
}

TEST(ViewGolden, LearningCurvesWithBands) {
  Plot plot;
  plot.title = "Greedy success rate";
  plot.yLabel = "greedy success rate";
  plot.unitRange = true;
  Series a{"le-rlpr, tstc (3 runs)", {}, {}, {}, {}, 3};
  Series b{"metric, tiles", {}, {}, {}, {}, 1};
  for (int i = 0; i <= 10; ++i) {
    double x = 2000.0 * i;
    double ya = 1.0 - std::exp(-i / 2.0), yb = 0.7 * (1.0 - std::exp(-i / 6.0));
    a.x.push_back(x);
    a.y.push_back(ya);
    a.lo.push_back(std::max(0.0, ya - 0.08));
    a.hi.push_back(std::min(1.0, ya + 0.08));
    b.x.push_back(x);
    b.y.push_back(yb);
  }
  plot.series = {a, b};
  std::string error;
  Offscreen* screen = test::sharedScreen(kWidth, kHeight, error);
  ASSERT_NE(screen, nullptr) << error;
  ViewStyle style = testStyle();
  engine::DrawList list;
  drawPlot(plot, Vec2(0, 0), Vec2(kWidth, kHeight), style, list);
  engine::Camera cam(Vec2::Zero(), 1.0, kWidth, kHeight);
  screen->render(list, cam, style.background);
  std::vector<uint8_t> rgba;
  screen->read(rgba);
  std::string failure =
      test::checkGolden("plot", rgba, kWidth, kHeight, kMaxTolerance, kMeanTolerance);
  EXPECT_TRUE(failure.empty()) << failure;
}

}  // namespace
}  // namespace lab::views
