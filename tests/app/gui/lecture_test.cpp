// Lecture mode driven headless at 1920 x 1080: its text size and theme, the map with one
// panel, and the keyboard alone: space pauses and goes on, → takes one explained action, + / −
// walk the speed ladder down to slow motion, the digits apply the presets, Esc leaves.
#include "app/gui/lecture.h"

#include <gtest/gtest.h>

#include <cmath>

#include "app/gui/input_state.h"
#include "app/gui/presets.h"
#include "gui_driver.h"
#include "rlpr_paths.h"

namespace gui::test {
namespace {

constexpr int kProjectorWidth = 1920;
constexpr int kProjectorHeight = 1080;

class LectureTest : public ::testing::Test {
 protected:
  void open(double slowSeconds = 1.5) {
    dir_ = tempDir(::testing::UnitTest::GetInstance()->current_test_info()->name());
    EditorConfig c = testConfig(dir_);
    c.mapPath = std::string(RLPR_SOURCE_DIR) + "/tests/app/data/small_room.json";
    c.lecture = true;
    c.live.slowMotionSeconds = slowSeconds;
    gui_ = std::make_unique<GuiDriver>(c, kProjectorWidth, kProjectorHeight);
    ASSERT_EQ(gui_->error(), "");
  }
  // Starts the live view and waits for its session.
  void startLive() {
    GuiDriver& g = *gui_;
    g.key(keys::kSpace);  // starts and trains
    ASSERT_TRUE(g.waitFor([&] { return g.app().live().ready && g.app().live().running; }, 30.0))
        << g.app().live().error;
  }
  std::string dir_;
  std::unique_ptr<GuiDriver> gui_;
};

TEST_F(LectureTest, TextIsLargeAndTheMapHasOnePanelBesideIt) {
  open();
  GuiDriver& g = *gui_;
  EXPECT_TRUE(g.app().lecture());
  EXPECT_EQ(g.app().theme(), UiTheme::kLecture);
  EXPECT_GE(g.app().bodyTextPixels(), 28.0f);  // readable at 10 m from a 1080p projector
  // No tools panel: the map starts at the left edge and takes about two thirds of the width.
  Vec2 lo, hi;
  ASSERT_TRUE(g.app().itemRect("viewport0", lo, hi));
  EXPECT_NEAR(lo.x(), 0.0, 1.0);
  EXPECT_GT(hi.x() - lo.x(), 0.6 * kProjectorWidth);
  EXPECT_LT(hi.x(), 0.7 * kProjectorWidth);
  // Esc gives back the editor's scale and theme.
  g.key(keys::kEscape);
  EXPECT_FALSE(g.app().lecture());
  EXPECT_EQ(g.app().theme(), UiTheme::kLight);
  g.frames(1);
  EXPECT_LT(g.app().bodyTextPixels(), 20.0f);
  ASSERT_TRUE(g.app().itemRect("viewport0", lo, hi));
  EXPECT_GT(lo.x(), 100.0);  // the tools panel is back
  // ... and the menu takes it into lecture mode again.
  g.app().setLecture(true);
  g.frames(1);
  EXPECT_GE(g.app().bodyTextPixels(), 28.0f);
}

TEST_F(LectureTest, SpacePausesAndGoesOnRightArrowTakesOneExplainedAction) {
  open();
  GuiDriver& g = *gui_;
  startLive();
  g.key(keys::kSpace);
  ASSERT_TRUE(g.waitFor([&] { return !g.app().live().running; }, 10.0));
  const long before = g.app().live().actions;
  g.key(keys::kRight);
  ASSERT_TRUE(g.waitFor([&] { return g.app().live().actions == before + 1; }, 10.0));
  const engine::Pose after1 = g.app().live().scene.pose;
  const LiveDecision first = g.app().live().decision;
  ASSERT_TRUE(first.valid);
  EXPECT_EQ(first.serial, before + 1);
  EXPECT_TRUE(showsDecision(g.app().liveRun(0)));
  // The explained action is one of the three, greedy unless its Q is below the best.
  ASSERT_GE(first.action, 0);
  ASSERT_LT(first.action, 3);
  EXPECT_EQ(first.explored, first.q[static_cast<size_t>(first.action)] <
                                first.q[static_cast<size_t>(first.greedy)]);
  g.key(keys::kRight);
  ASSERT_TRUE(g.waitFor([&] { return g.app().live().actions == before + 2; }, 10.0));
  const LiveDecision& second = g.app().live().decision;
  EXPECT_EQ(second.serial, before + 2);
  // The second action was chosen where the first one ended (unless that ended an episode).
  if (!first.goal && !first.collision) {
    EXPECT_NEAR(second.scene.pose.x, after1.x, 1e-9);
    EXPECT_NEAR(second.scene.pose.y, after1.y, 1e-9);
    EXPECT_NEAR(second.scene.pose.theta, after1.theta, 1e-9);
  }
  g.frames(5);
  EXPECT_EQ(g.app().live().actions, before + 2);
  EXPECT_FALSE(g.app().live().running);
}

TEST_F(LectureTest, PlusAndMinusWalkTheSpeedLadderDownToSlowMotion) {
  open(0.2);
  GuiDriver& g = *gui_;
  startLive();
  const int top = static_cast<int>(lectureSpeeds().size()) - 1;
  LiveRuns& live = g.app().liveRuns();
  EXPECT_EQ(lectureSpeedIndex(live), top);  // as fast as possible
  g.key(keys::kEqual);
  EXPECT_EQ(lectureSpeedIndex(live), top);  // no faster
  g.key(keys::kMinus);
  EXPECT_EQ(live.speed(), 1000);
  g.input().chars.push_back('-');  // the typed character, whatever the layout
  g.frames(1);
  EXPECT_EQ(live.speed(), 100);
  g.key(keys::kKeypadSubtract);
  g.key(keys::kMinus);
  EXPECT_EQ(live.speed(), 1);
  EXPECT_FALSE(live.slowMotion());
  g.key(keys::kMinus);
  EXPECT_TRUE(live.slowMotion());
  EXPECT_EQ(lectureSpeedIndex(live), 0);
  // Slow motion: the trainers are paused, an explained action every 0.2 s while it goes on.
  EXPECT_TRUE(live.running());
  ASSERT_TRUE(g.waitFor([&] { return !g.app().live().running; }, 10.0));
  const long a0 = g.app().live().actions;
  ASSERT_TRUE(g.waitFor([&] { return g.app().live().actions >= a0 + 3; }, 20.0));
  EXPECT_TRUE(g.app().live().decision.valid);
  EXPECT_EQ(g.app().live().decision.serial, g.app().live().actions);
  g.key(keys::kSpace);  // pauses the slow actions
  EXPECT_FALSE(live.running());
  g.frames(3);
  const long paused = g.app().live().actions;
  g.waitFor([] { return false; }, 0.6);
  EXPECT_EQ(g.app().live().actions, paused);
  g.key(keys::kKeypadAdd);
  EXPECT_FALSE(live.slowMotion());
  EXPECT_EQ(live.speed(), 1);
}

TEST_F(LectureTest, DigitKeysApplyThePresetsInMenuOrder) {
  open();
  GuiDriver& g = *gui_;
  const std::vector<Preset>& list = presets();
  ASSERT_GE(list.size(), 4u);
  ASSERT_EQ(list[2].name, "robot-step-by-step");
  ASSERT_EQ(list[3].name, "le-rlpr-explained");
  g.key(keys::k1 + 3);  // the fourth preset
  ASSERT_TRUE(g.waitFor([&] { return g.app().live().ready; }, 30.0)) << g.app().live().error;
  EXPECT_TRUE(g.app().views().perception);
  EXPECT_NE(g.app().document().path().find(list[3].map), std::string::npos);
  EXPECT_TRUE(g.app().live().probe);  // the robot inspected at the preset's pose
  g.key(keys::kKeypad1 + 2);          // the third: the robot learning in slow motion
  ASSERT_TRUE(g.waitFor([&] { return g.app().live().ready && g.app().live().actions > 0; }, 30.0));
  EXPECT_TRUE(g.app().liveRuns().slowMotion());
  EXPECT_TRUE(g.app().liveRuns().running());
  EXPECT_FALSE(g.app().live().running);  // the trainer itself steps, it does not run
  g.key(keys::k1);                       // the first: the grid world
  EXPECT_TRUE(g.app().grid().active());
  EXPECT_NE(g.app().document().path().find("grid6x6.json"), std::string::npos);
  EXPECT_TRUE(g.app().lecture());
}

TEST_F(LectureTest, TheGridWorldStepsOneUpdateOrOneEpisodeAtATime) {
  open();
  GuiDriver& g = *gui_;
  std::string error;
  ASSERT_TRUE(g.app().applyPreset("grid-world", error)) << error;
  g.frames(2);
  GridLive& grid = g.app().grid();
  ASSERT_TRUE(grid.active());
  EXPECT_FALSE(g.app().liveRuns().active());  // no robot runs beside the grid world
  EXPECT_EQ(grid.snapshot().updates, 0);
  g.key(keys::kRight);  // one sweep of value iteration
  EXPECT_EQ(grid.snapshot().updates, 1);
  EXPECT_EQ(grid.title(), "value iteration: sweep 1 (last change 100)");
  g.key(keys::kSpace);  // plays: a sweep every 0.4 s until it converges (11 sweeps)
  EXPECT_TRUE(grid.playing());
  for (int k = 0; k < 4; ++k) g.key(keys::kEqual);  // 16 sweeps / 0.4 s
  ASSERT_TRUE(g.waitFor([&] { return !grid.playing(); }, 20.0));
  EXPECT_EQ(grid.snapshot().updates, 11);

  ASSERT_TRUE(g.app().applyPreset("grid-q-lambda", error)) << error;
  g.frames(1);
  EXPECT_EQ(grid.algo(), lab::GridAlgo::kQLambda);
  g.key(keys::kRight);  // one move
  EXPECT_EQ(grid.snapshot().updates, 1);
  EXPECT_GE(grid.snapshot().agent, 0);
  g.key(keys::kRight, false, true);  // Shift+→: the rest of the episode
  EXPECT_EQ(grid.snapshot().episodes, 1);
  EXPECT_FALSE(grid.snapshot().inEpisode);
  // Outside lecture mode the live panel steps it.
  g.key(keys::kEscape);
  g.frames(1);
  const long long before = grid.snapshot().updates;
  ASSERT_TRUE(g.clickItem("grid:Update"));
  EXPECT_EQ(grid.snapshot().updates, before + 1);
  // A robot preset ends the grid world.
  ASSERT_TRUE(g.app().applyPreset("q-field", error)) << error;
  EXPECT_FALSE(grid.active());
}

}  // namespace
}  // namespace gui::test
