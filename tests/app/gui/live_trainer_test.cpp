// The live trainer without a window: snapshots are whole (pose, trail and statistics from the
// same moment), counters only grow within a run, commands take effect, restarts clear.
#include "app/gui/live_trainer.h"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "app/lab/training.h"
#include "engine/map/map_io.h"
#include "rlpr_paths.h"

namespace gui {
namespace {

engine::Map smallRoom() {
  std::string error;
  auto m = engine::loadMap(std::string(RLPR_SOURCE_DIR) + "/tests/app/data/small_room.json", error);
  EXPECT_TRUE(m.has_value()) << error;
  return *m;
}

// Polls until cond(snapshot) holds or `seconds` pass.
template <typename F>
bool waitSnap(LiveTrainer& t, LiveSnapshot& s, F cond, double seconds) {
  auto start = std::chrono::steady_clock::now();
  while (true) {
    t.snapshot(s);
    if (cond(s)) return true;
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > seconds)
      return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

// setNice lowers the worker thread's priority only (Linux): before it runs and after.
TEST(LiveTrainer, NiceLowersTheWorkerOnly) {
  const int base = getpriority(PRIO_PROCESS, 0);
  LiveTrainer t(smallRoom(), lab::TrainConfig{});
  t.setNice(7);
  LiveSnapshot s;
  ASSERT_TRUE(waitSnap(t, s, [](const LiveSnapshot& x) { return x.ready; }, 30.0)) << s.error;
  ASSERT_TRUE(t.workerNice().has_value());
  EXPECT_EQ(*t.workerNice(), std::min(19, base + 7));
  EXPECT_EQ(getpriority(PRIO_PROCESS, 0), base);  // the calling thread keeps its own
  t.setNice(9);  // further down (going back up needs privileges)
  EXPECT_EQ(*t.workerNice(), std::min(19, base + 9));
}

// --from RUN: the live run starts from the run folder's configuration and learned table (on
// the map it is given), not from nothing; a folder that is not a run says so, naming it.
TEST(LiveTrainer, StartsFromARunFoldersLearnedTable) {
  const std::string dir = (std::filesystem::temp_directory_path() /
                           ("rlpr_live_from_" + std::to_string(static_cast<long>(getpid()))))
                              .string();
  std::string error;
  lab::TrainConfig c;
  c.map = std::string(RLPR_SOURCE_DIR) + "/tests/app/data/small_room.json";
  c.episodes = 200;
  c.eval.starts = 5;
  c.eval.every = 200;
  c.method = rl::Method::kPlain;
  auto session = lab::startRun(smallRoom(), c, error);
  ASSERT_TRUE(session) << error;
  const lab::TrainResult result = lab::train(*session);
  ASSERT_TRUE(lab::prepareRunFolder(dir, true, error)) << error;
  ASSERT_TRUE(lab::writeRunFolder(dir, *session, result, error)) << error;
  const size_t learned = session->agent().distinctObservations();
  ASSERT_GT(learned, 0u);

  LiveConfig live;
  live.fromRun = dir;
  LiveTrainer t(smallRoom(), lab::TrainConfig{}, live);  // default method tstc: the run's wins
  LiveSnapshot s;
  ASSERT_TRUE(waitSnap(t, s, [](const LiveSnapshot& x) { return x.ready; }, 30.0)) << s.error;
  EXPECT_EQ(s.statesSeen, learned);
  EXPECT_EQ(s.method, "plain");
  EXPECT_EQ(s.from, dir);

  live.fromRun = dir + "-missing";
  LiveTrainer bad(smallRoom(), lab::TrainConfig{}, live);
  // A snapshot of its own: snapshot() copies only a serial newer than the one it holds, and
  // both trainers count from 1.
  LiveSnapshot b;
  ASSERT_TRUE(waitSnap(bad, b, [](const LiveSnapshot& x) { return !x.error.empty(); }, 30.0));
  EXPECT_FALSE(b.ready);
  EXPECT_EQ(b.error.rfind("--from " + dir + "-missing: ", 0), 0u) << b.error;
  std::filesystem::remove_all(dir);
}

TEST(LiveTrainer, SnapshotsAreConsistentWhileTrainingAtFullSpeed) {
  LiveTrainer t(smallRoom(), lab::TrainConfig{});
  LiveSnapshot s;
  ASSERT_TRUE(waitSnap(t, s, [](const LiveSnapshot& x) { return x.ready; }, 30.0)) << s.error;
  t.setSpeed(0);
  t.setRunning(true);
  uint64_t serial = s.serial;
  int episodes = 0;
  long actions = 0;
  int checked = 0;
  auto start = std::chrono::steady_clock::now();
  std::vector<lab::EpisodeRecord> history;
  while (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() < 1.5) {
    if (!t.update(s, history)) continue;
    ASSERT_GT(s.serial, serial);
    serial = s.serial;
    ASSERT_GE(s.episodes, episodes);
    ASSERT_GE(s.actions, actions);
    episodes = s.episodes;
    actions = s.actions;
    // The scene, the trail's head and the step counters come from the same moment.
    ASSERT_FALSE(s.trail.episodes().empty());
    const engine::Vec2& head = s.trail.episodes().back().back();
    ASSERT_DOUBLE_EQ(head.x(), s.scene.pose.x);
    ASSERT_DOUBLE_EQ(head.y(), s.scene.pose.y);
    ASSERT_EQ(s.trail.episodes().back().size(), static_cast<size_t>(s.episodeSteps) + 1);
    ++checked;
  }
  EXPECT_GT(checked, 10);
  EXPECT_GT(episodes, 0);
  // Every finished episode arrived once, in order.
  ASSERT_FALSE(history.empty());
  for (size_t i = 0; i < history.size(); ++i) EXPECT_EQ(history[i].episode, static_cast<int>(i) + 1);
  t.setRunning(false);
  ASSERT_TRUE(waitSnap(t, s, [](const LiveSnapshot& x) { return !x.running; }, 10.0));
  EXPECT_EQ(s.actionsPerSecond, 0.0);
}

TEST(LiveTrainer, LimitedSpeedTakesTheGrantedActionsOnly) {
  LiveTrainer t(smallRoom(), lab::TrainConfig{});
  LiveSnapshot s;
  ASSERT_TRUE(waitSnap(t, s, [](const LiveSnapshot& x) { return x.ready; }, 30.0));
  t.setSpeed(5);
  t.setRunning(true);
  for (int f = 0; f < 3; ++f) {
    t.frameTick();
    std::this_thread::sleep_for(std::chrono::milliseconds(30));
  }
  ASSERT_TRUE(waitSnap(t, s, [](const LiveSnapshot& x) { return x.actions == 15; }, 10.0))
      << s.actions;
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  t.snapshot(s);
  EXPECT_EQ(s.actions, 15);  // no frame, no action
}

TEST(LiveTrainer, InspectDriveAndRestart) {
  LiveTrainer t(smallRoom(), lab::TrainConfig{});
  LiveSnapshot s;
  ASSERT_TRUE(waitSnap(t, s, [](const LiveSnapshot& x) { return x.ready; }, 30.0));
  t.inspect({1.0, 1.5, 0.0});
  ASSERT_TRUE(waitSnap(t, s, [](const LiveSnapshot& x) { return x.probe; }, 10.0));
  EXPECT_DOUBLE_EQ(s.scene.pose.x, 1.0);
  EXPECT_EQ(s.scene.observation.n, 20);
  t.drive(engine::kActionForward);
  ASSERT_TRUE(waitSnap(t, s, [](const LiveSnapshot& x) { return x.scene.pose.x > 1.1; }, 10.0));
  EXPECT_EQ(s.lastAction, engine::kActionForward);
  EXPECT_FALSE(s.probeCollision);
  // A map without a goal cannot train: the snapshot says why.
  engine::Map noGoal = smallRoom();
  noGoal.goals.clear();
  uint64_t gen = s.generation;
  t.setMap(noGoal);
  ASSERT_TRUE(waitSnap(t, s, [&](const LiveSnapshot& x) { return x.generation > gen; }, 10.0));
  EXPECT_FALSE(s.ready);
  EXPECT_FALSE(s.error.empty());
  EXPECT_EQ(s.notice, "the map was edited: training restarted");
  // Another representation restarts it.
  lab::TrainConfig metric;
  metric.repr = rl::ObserverKind::kMetric;
  t.setMap(smallRoom());
  t.setConfig(metric);
  ASSERT_TRUE(waitSnap(t, s, [](const LiveSnapshot& x) { return x.ready && x.repr == "metric"; },
                       10.0));
  EXPECT_EQ(s.method, "tiles");
  EXPECT_EQ(s.episodes, 0);
}

}  // namespace
}  // namespace gui
