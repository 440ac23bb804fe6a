// The live view driven through its UI, headless: training on the worker thread advances the
// episode counter while frames keep coming, hand driving, inspection, restarts on edits, the
// side-by-side comparison and screenshots.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "app/gui/input_state.h"
#include "engine/render/image.h"
#include "gui_driver.h"
#include "rlpr_paths.h"

namespace gui::test {
namespace {

class LiveTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = tempDir(::testing::UnitTest::GetInstance()->current_test_info()->name());
    EditorConfig c = testConfig(dir_);
    c.mapPath = std::string(RLPR_SOURCE_DIR) + "/tests/app/data/small_room.json";
    gui_ = std::make_unique<GuiDriver>(c);
    ASSERT_EQ(gui_->error(), "");
  }
  std::string dir_;
  std::unique_ptr<GuiDriver> gui_;
};

TEST_F(LiveTest, TrainButtonAdvancesTheEpisodeCounter) {
  GuiDriver& g = *gui_;
  ASSERT_TRUE(g.clickItem("Start live view"));
  ASSERT_TRUE(g.waitFor([&] { return g.app().live().ready; }, 30.0)) << g.app().live().error;
  EXPECT_FALSE(g.app().live().running);
  ASSERT_TRUE(g.clickItem("Train"));
  ASSERT_TRUE(g.waitFor([&] { return g.app().live().episodes >= 3; }, 60.0));
  EXPECT_TRUE(g.app().live().running);
  EXPECT_GT(g.app().live().actions, 0);
  // The plots' data arrives with the snapshots, in episode order.
  ASSERT_TRUE(g.waitFor([&] { return g.app().episodes().size() >= 3; }, 10.0));
  const auto& h = g.app().episodes();
  for (size_t i = 1; i < h.size(); ++i) EXPECT_EQ(h[i].episode, h[i - 1].episode + 1);
  ASSERT_TRUE(g.clickItem("Train"));  // now labelled Pause
  ASSERT_TRUE(g.waitFor([&] { return !g.app().live().running; }, 30.0))
      << "episodes " << g.app().live().episodes << ", actions " << g.app().live().actions;
  g.frames(3);
  int paused = g.app().live().episodes;
  g.frames(10);
  EXPECT_EQ(g.app().live().episodes, paused);
}

TEST_F(LiveTest, SingleStepTakesOneAction) {
  GuiDriver& g = *gui_;
  g.app().startLive();
  ASSERT_TRUE(g.waitFor([&] { return g.app().live().ready; }, 30.0));
  long before = g.app().live().actions;
  ASSERT_TRUE(g.clickItem("Step"));
  ASSERT_TRUE(g.waitFor([&] { return g.app().live().actions == before + 1; }, 10.0));
  g.frames(5);
  EXPECT_EQ(g.app().live().actions, before + 1);
}

TEST_F(LiveTest, ArrowKeysDriveAndTheObservationFollows) {
  GuiDriver& g = *gui_;
  g.app().startLive();
  ASSERT_TRUE(g.waitFor([&] { return g.app().live().ready; }, 30.0));
  // Inspect a pose in the free left half of the room, heading +x.
  g.key(keys::kI);
  g.dragWorld(Vec2(1.0, 1.5), Vec2(2.0, 1.5));
  ASSERT_TRUE(g.waitFor([&] { return g.app().live().probe; }, 10.0));
  engine::Pose p0 = g.app().live().scene.pose;
  EXPECT_NEAR(p0.x, 1.0, 0.05);
  EXPECT_NEAR(p0.theta, 0.0, 1e-9);
  rl::Observation o0 = g.app().live().scene.observation;
  g.key(keys::kUp);
  ASSERT_TRUE(g.waitFor([&] { return g.app().live().scene.pose.x > p0.x + 0.1; }, 10.0));
  EXPECT_NEAR(g.app().live().scene.pose.x - p0.x, 0.25, 0.03);  // forward 0.25 m, ζ = 0.1
  g.key(keys::kLeft);
  ASSERT_TRUE(g.waitFor([&] { return g.app().live().scene.pose.theta > 0.3; }, 10.0));
  EXPECT_NEAR(g.app().live().scene.pose.theta, engine::degToRad(30.0), engine::degToRad(3.1));
  g.key(keys::kLeft);
  g.key(keys::kLeft);
  g.key(keys::kLeft);
  ASSERT_TRUE(g.waitFor([&] { return g.app().live().scene.pose.theta > 1.3; }, 10.0));
  // Facing up the room instead of along it: the colour views see other walls.
  EXPECT_FALSE(g.app().live().scene.observation == o0);
  EXPECT_EQ(g.app().live().lastAction, 1);
}

TEST_F(LiveTest, EditingTheMapRestartsTrainingWithANotice) {
  GuiDriver& g = *gui_;
  g.app().startLive();
  g.app().trainer()->setRunning(true);
  ASSERT_TRUE(g.waitFor([&] { return g.app().live().episodes >= 2; }, 60.0));
  uint64_t gen = g.app().live().generation;
  g.key(keys::kL);
  g.clickWorld(Vec2(1.0, 1.0));  // a landmark: an edit
  ASSERT_TRUE(g.waitFor([&] { return g.app().live().generation > gen; }, 20.0));
  EXPECT_NE(g.app().notice().find("restarted"), std::string::npos) << g.app().notice();
  // A new run: the plots start again from episode 1, on the edited map.
  ASSERT_TRUE(g.waitFor([&] { return !g.app().episodes().empty(); }, 30.0));
  EXPECT_EQ(g.app().episodes().front().episode, 1);
  EXPECT_EQ(g.app().trainer()->config().repr, rl::ObserverKind::kLeRlpr);
}

TEST_F(LiveTest, CompareRunsTwoRepresentationsSideBySide) {
  GuiDriver& g = *gui_;
  g.app().startLive();
  g.app().setCompare(true);
  ASSERT_NE(g.app().trainer(1), nullptr);
  ASSERT_TRUE(g.waitFor([&] { return g.app().live(0).ready && g.app().live(1).ready; }, 30.0));
  EXPECT_EQ(g.app().live(0).repr, "le-rlpr");
  EXPECT_EQ(g.app().live(1).repr, "metric");
  for (int i = 0; i < 2; ++i) g.app().trainer(i)->setRunning(true);
  ASSERT_TRUE(g.waitFor([&] { return g.app().live(0).episodes > 0 && g.app().live(1).episodes > 0; },
                        60.0));
  // Two viewports, left and right, showing the same world point.
  Vec2 a, b, c, d;
  ASSERT_TRUE(g.app().itemRect("viewport0", a, b));
  ASSERT_TRUE(g.app().itemRect("viewport1", c, d));
  EXPECT_LT(b.x(), c.x() + 1.0);
  Vec2 w0 = g.app().worldToWindow(Vec2(1, 1), 0), w1 = g.app().worldToWindow(Vec2(1, 1), 1);
  EXPECT_NEAR(w1.x() - w0.x(), c.x() - a.x(), 1.0);
  EXPECT_NEAR(w1.y(), w0.y(), 0.5);
}

TEST_F(LiveTest, F12WritesAScreenshotOfTheWindow) {
  GuiDriver& g = *gui_;
  g.key(keys::kF12);
  g.frames(1);
  const std::string shot = g.app().lastScreenshot();
  ASSERT_FALSE(shot.empty()) << g.app().notice();
  EXPECT_EQ(std::filesystem::path(shot).parent_path().string(), dir_ + "/captures");
  int w = 0, h = 0;
  std::vector<uint8_t> rgba;
  std::string error;
  ASSERT_TRUE(engine::readPng(shot, w, h, rgba, error)) << error;
  EXPECT_EQ(w, kWidth);
  EXPECT_EQ(h, kHeight);
  // Compare with the framebuffer itself: the screenshot is the window after ImGui.
  std::vector<uint8_t> fb;
  g.host().readPixels(fb);
  ASSERT_EQ(fb.size(), rgba.size());
  size_t same = 0;
  for (size_t i = 0; i < fb.size(); i += 4) same += fb[i] == rgba[i] && fb[i + 1] == rgba[i + 1];
  EXPECT_GT(static_cast<double>(same) / static_cast<double>(fb.size() / 4), 0.95);
}

TEST(LiveVideo, RecordsAGreedyEpisodeIntoTheCaptureFolder) {
  std::string dir = tempDir("video");
  EditorConfig c = testConfig(dir);
  c.mapPath = std::string(RLPR_SOURCE_DIR) + "/tests/app/data/small_room.json";
  // A small, short video: the test checks the plumbing, not the encoder.
  c.video.width = 320;
  c.video.height = 180;
  c.video.framesPerAction = 1;
  c.video.titleSeconds = 0.1;
  c.video.resultSeconds = 0.1;
  c.training.episode.maxSteps = 200;
  GuiDriver g(c);
  ASSERT_EQ(g.error(), "");
  g.app().startLive();
  ASSERT_TRUE(g.waitFor([&] { return g.app().live().ready; }, 30.0));
  ASSERT_TRUE(g.clickItem("Record video"));
  ASSERT_TRUE(g.waitFor([&] { return !g.app().live().videoPath.empty(); }, 120.0))
      << g.app().notice();
  const std::string path = g.app().live().videoPath;
  EXPECT_EQ(std::filesystem::path(path).parent_path().string(), dir + "/captures");
  EXPECT_EQ(std::filesystem::path(path).extension(), ".mp4");
  ASSERT_TRUE(std::filesystem::exists(path));
  EXPECT_GT(std::filesystem::file_size(path), 1000u);
  EXPECT_NE(g.app().notice().find("video written"), std::string::npos) << g.app().notice();
}

TEST_F(LiveTest, PresetLoadsMapReprAndViews) {
  GuiDriver& g = *gui_;
  std::string error;
  ASSERT_TRUE(g.app().applyPreset("le-rlpr-explained", error)) << error;
  EXPECT_EQ(g.app().document().displayName(), "office.json");
  EXPECT_TRUE(g.app().views().rlpr);
  EXPECT_TRUE(g.app().views().perception);
  ASSERT_TRUE(g.waitFor([&] { return g.app().live().probe; }, 30.0));
  EXPECT_NEAR(g.app().live().scene.pose.x, 3.0, 1e-9);
  EXPECT_EQ(g.app().live().scene.observation.n, 20);  // 7 colours + 13 RLPR bits
  EXPECT_FALSE(g.app().applyPreset("nope", error));
  EXPECT_EQ(error.rfind("unknown preset 'nope'", 0), 0u) << error;
}

TEST_F(LiveTest, TheQFieldIsDrawnOnlyWhenItChangesWhileTheRobotMoves) {
  GuiDriver& g = *gui_;
  std::string error;
  ASSERT_TRUE(g.app().applyPreset("q-field", error)) << error;
  ASSERT_TRUE(g.waitFor([&] { return g.app().live().field != nullptr && g.app().live().running; },
                        60.0));
  const MapViewport& vp = g.app().viewport(0);
  const long base = vp.baseRenders(), overlay = vp.overlayRenders();
  const uint64_t field = g.app().live().fieldSerial;
  // Frames at full training speed: the robot is redrawn many times (each time it moved, at most
  // MapPane's redraw rate), the map and the Q field only when a new field arrives (at most every
  // LiveConfig::qFieldSeconds). On a loaded machine the worker moves the robot less often: the
  // wait ends as soon as it has moved 20 times.
  g.waitFor([&] { return vp.overlayRenders() >= overlay + 20; }, 30.0);
  EXPECT_GE(vp.overlayRenders(), overlay + 20) << "episode " << g.app().live().episodes;
  EXPECT_LE(vp.baseRenders() - base, static_cast<long>(g.app().live().fieldSerial - field) + 1)
      << "overlay renders " << vp.overlayRenders() - overlay;
  // What the overlay redraw copied and blended is a part of the picture, not all of it.
  const engine::LayerCompositor& c = vp.compositor();
  EXPECT_GT(c.lastBlended(), 0);
  EXPECT_LT(c.lastBlended(), long(g.app().camera().width()) * g.app().camera().height());
}

}  // namespace
}  // namespace gui::test
