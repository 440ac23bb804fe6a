// Video export of short greedy episodes, checked with ffprobe: H.264, the frame count (title
// frames + frames per action x actions + outcome frames per episode) and the duration.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <sstream>

#include "app/lab/compare_video.h"
#include "app/lab/grid_video.h"
#include "app/lab/training.h"
#include "app/lab/video_export.h"
#include "app/lab/views/view_common.h"
#include "rlpr_paths.h"
#include "tests/app/views/view_test_util.h"

namespace fs = std::filesystem;

namespace lab {
namespace {

// The path of FILE in a folder of this test's own, made fresh: ctest runs the tests of this binary
// in parallel, and the golden-image tests write (through temporary files) into test-output/views,
// so a check of what is left in a shared folder would see another test's half-written file.
fs::path ownOutput(const std::string& file) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  fs::path dir = fs::path(RLPR_BINARY_DIR) / "test-output" / "video" /
                 (std::string(info->test_suite_name()) + "." + info->name());
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir / file;
}

// `ffprobe` key=value lines of the first video stream and the format.
std::map<std::string, std::string> probe(const std::string& path) {
  std::string cmd =
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=codec_name,nb_read_frames,width,height,r_frame_rate:format=duration "
      "-of default=noprint_wrappers=1 '" +
      path + "' 2>&1";
  std::map<std::string, std::string> out;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return out;
  char line[512];
  while (std::fgets(line, sizeof line, p)) {
    std::string s(line);
    while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
    size_t eq = s.find('=');
    if (eq != std::string::npos) out[s.substr(0, eq)] = s.substr(eq + 1);
  }
  pclose(p);
  return out;
}

// The actions of the greedy episodes from the first test starts, replayed step by step.
std::vector<int> replayActions(const TrainConfig& config, int episodes) {
  auto session = views::test::makeSession(config);
  views::test::fillAgentByHand(*session);
  std::vector<int> actions;
  for (int e = 0; e < episodes; ++e) {
    session->beginEpisode(false, &session->testStarts()[static_cast<size_t>(e)]);
    int n = 0;
    do {
      session->stepEpisode();
      ++n;
    } while (session->inEpisode());
    actions.push_back(n);
  }
  return actions;
}

TEST(VideoExport, FramesFollowSimulationTime) {
  TrainConfig config = views::test::testConfig();
  config.episode.maxSteps = 30;  // keeps the episodes short whatever the policy does
  auto session = views::test::makeSession(config);
  views::test::fillAgentByHand(*session);

  VideoExportConfig vc;
  vc.episodes = 2;
  vc.fps = 10;
  vc.framesPerAction = 3;
  vc.titleSeconds = 0.4;
  vc.resultSeconds = 0.2;
  vc.width = 320;
  vc.height = 192;
  vc.style.scale = 0.5f;
  vc.views.q = true;  // exercises the cached Q field in every frame
  fs::path out = ownOutput("episodes.mp4");
  VideoExportResult result;
  std::string error;
  ASSERT_TRUE(exportVideo(*session, vc, out.string(), result, error)) << error;
  ASSERT_EQ(result.episodes.size(), 2u);
  EXPECT_EQ(result.titleFrames, 4);
  EXPECT_EQ(result.resultFrames, 2);

  // The exporter ran exactly the greedy episodes a step-wise replay runs.
  std::vector<int> actions = replayActions(config, 2);
  int expected = 0;
  for (size_t e = 0; e < 2; ++e) {
    EXPECT_EQ(result.episodes[e].actions, actions[e]);
    EXPECT_EQ(result.episodes[e].start, static_cast<int>(e));
    expected += result.titleFrames + vc.framesPerAction * actions[e] + result.resultFrames;
  }
  EXPECT_EQ(result.frames, expected);

  auto info = probe(out.string());
  EXPECT_EQ(info["codec_name"], "h264");
  EXPECT_EQ(info["width"], "320");
  EXPECT_EQ(info["height"], "192");
  EXPECT_EQ(info["r_frame_rate"], "10/1");
  EXPECT_EQ(info["nb_read_frames"], std::to_string(expected));
  ASSERT_FALSE(info["duration"].empty());
  EXPECT_NEAR(std::stod(info["duration"]), expected / 10.0, 0.1 + 1e-9);
  // Nothing but the finished file is left in the folder.
  for (const auto& e : fs::directory_iterator(out.parent_path()))
    EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos) << e.path();
}

TEST(VideoExport, MaxActionsCutsLongEpisodesAndSaysSo) {
  TrainConfig config = views::test::testConfig();
  config.episode.maxSteps = 30;
  std::vector<int> full = replayActions(config, 2);
  auto session = views::test::makeSession(config);
  views::test::fillAgentByHand(*session);
  VideoExportConfig vc;
  vc.episodes = 2;
  vc.fps = 10;
  vc.framesPerAction = 2;
  vc.titleSeconds = 0.2;
  vc.resultSeconds = 0.2;
  vc.width = 160;
  vc.height = 96;
  vc.style.scale = 0.25f;
  vc.maxActions = 4;
  ASSERT_GT(full[0], vc.maxActions);  // the test needs at least one episode longer than the cut
  fs::path out = ownOutput("cut.mp4");
  VideoExportResult result;
  std::string error;
  ASSERT_TRUE(exportVideo(*session, vc, out.string(), result, error)) << error;
  ASSERT_EQ(result.episodes.size(), 2u);
  int expected = 0;
  for (size_t e = 0; e < 2; ++e) {
    const VideoEpisode& ep = result.episodes[e];
    EXPECT_EQ(ep.actions, std::min(full[e], vc.maxActions));
    EXPECT_EQ(ep.cut, full[e] > vc.maxActions);
    expected += result.titleFrames + vc.framesPerAction * ep.actions + result.resultFrames;
  }
  EXPECT_EQ(result.frames, expected);
  const std::vector<std::string> card = outcomeCard(result.episodes[0], 0, vc);
  ASSERT_EQ(card.size(), 3u);
  EXPECT_EQ(card[0], "cut after 4 actions");
  EXPECT_EQ(card[1], "still running: the video shows at most 4 actions per episode");
  EXPECT_EQ(card[2], "episode 1 of 2");
}

TEST(VideoExport, MaxActionsWithinFitsTheEpisodesIntoTheDuration) {
  VideoExportConfig vc;  // 30 frames/s, 4 frames per action, 1 s title and outcome per episode
  vc.episodes = 3;
  // 60 s = 1800 frames = 3 x (30 + 4 x 135 + 30).
  EXPECT_EQ(maxActionsWithin(vc, 60.0), 135);
  EXPECT_EQ(maxActionsWithin(vc, 59.9), 134);
  EXPECT_EQ(maxActionsWithin(vc, 6.0), 0);  // the cards alone fill 6 s
  vc.episodes = 1;
  EXPECT_EQ(maxActionsWithin(vc, 10.0), 60);
}

// 30 frames/s, 4 frames per action, 1 s title and outcome per episode: 60 s leave 1800 - 3 x 60
// = 1620 frames for the motion of three episodes.
TEST(VideoExport, FitPlaybackSlowsDownThenSkipsActions) {
  VideoExportConfig vc;
  int f = 0, k = 0;
  ASSERT_TRUE(fitPlayback(vc, {100, 120, 130}, 60.0, f, k));  // 4 x 350 = 1400 fit
  EXPECT_EQ(f, 4);
  EXPECT_EQ(k, 1);
  ASSERT_TRUE(fitPlayback(vc, {329, 300, 350}, 60.0, f, k));  // 2 x 979 = 1958 do not, 979 do
  EXPECT_EQ(f, 1);
  EXPECT_EQ(k, 1);
  ASSERT_TRUE(fitPlayback(vc, {1000, 900, 800}, 60.0, f, k));  // 500 + 450 + 400 = 1350
  EXPECT_EQ(f, 1);
  EXPECT_EQ(k, 2);
  ASSERT_TRUE(fitPlayback(vc, {1000}, 2.5, f, k));  // 75 - 60 = 15 frames: ceil(1000 / 67) = 15
  EXPECT_EQ(k, 67);
  EXPECT_FALSE(fitPlayback(vc, {10, 10, 10}, 6.0, f, k));  // the cards alone fill 6 s
  EXPECT_EQ(motionFrameCount(10, 1, 3), 4);                // after actions 3, 6, 9 and 10
  EXPECT_EQ(motionFrameCount(10, 2, 1), 20);
}

// With --goal-only the video shows whole episodes that end at the goal: the first test starts
// whose evaluated greedy episode does, each exactly as Session::evaluate scores it.
TEST(VideoExport, GoalOnlyShowsWholeEvaluatedEpisodesThatReachTheGoal) {
  TrainConfig config = views::test::testConfig();
  config.eval.starts = 40;
  config.episode.maxSteps = 200;
  auto session = views::test::makeSession(config);
  views::test::fillAgentByHand(*session);
  std::vector<int> steps(40, 0);
  std::vector<bool> goal(40, false);
  session->evaluate(session->testStarts(), {}, [&](const EvalStep& s) {
    steps[s.start] = s.step + s.duration;
    goal[s.start] = s.goal;
  });
  std::vector<int> successful;
  for (int i = 0; i < 40; ++i)
    if (goal[static_cast<size_t>(i)]) successful.push_back(i);
  // The test needs starts that fail before some that succeed, and two that succeed.
  ASSERT_GE(successful.size(), 2u);
  ASSERT_LT(successful.size(), 40u);

  VideoExportConfig vc;
  vc.episodes = 2;
  vc.goalOnly = true;
  vc.fitSeconds = 4.0;
  vc.fps = 10;
  vc.titleSeconds = 0.2;
  vc.resultSeconds = 0.2;
  vc.width = 160;
  vc.height = 96;
  vc.style.scale = 0.25f;
  fs::path out = ownOutput("goal-only.mp4");
  VideoExportResult result;
  std::string error;
  ASSERT_TRUE(exportVideo(*session, vc, out.string(), result, error)) << error;
  ASSERT_EQ(result.episodes.size(), 2u);
  int motion = 0;
  for (size_t e = 0; e < 2; ++e) {
    const VideoEpisode& ep = result.episodes[e];
    EXPECT_EQ(ep.start, successful[e]);
    EXPECT_TRUE(ep.success);
    EXPECT_FALSE(ep.cut);
    EXPECT_EQ(ep.actions, steps[static_cast<size_t>(ep.start)]);
    motion += motionFrameCount(ep.actions, result.framesPerAction, result.actionsPerFrame);
  }
  EXPECT_EQ(result.startsTried, successful[1] + 1);
  EXPECT_EQ(result.frames, 2 * (result.titleFrames + result.resultFrames) + motion);
  EXPECT_LE(result.frames, 40);  // 4 s at 10 frames/s
  EXPECT_EQ(probe(out.string())["nb_read_frames"], std::to_string(result.frames));
}

TEST(VideoExport, RejectsOddSizesAndEmptyRequests) {
  auto session = views::test::makeSession();
  VideoExportConfig vc;
  vc.width = 321;
  VideoExportResult result;
  std::string error;
  EXPECT_FALSE(exportVideo(*session, vc, "unused.mp4", result, error));
  EXPECT_EQ(error, "video size 321x720: width and height must be even and at least 2");
  vc.width = 320;
  vc.episodes = 0;
  EXPECT_FALSE(exportVideo(*session, vc, "unused.mp4", result, error));
  EXPECT_EQ(error, "episodes: 0 is not at least 1");
  EXPECT_FALSE(fs::exists("unused.mp4"));
}

// A grid world run learning: the start held, a picture per sweep (value iteration) or episode,
// each framesPerStep frames, the last one held as well.
TEST(GridVideoExport, APicturePerStep) {
  engine::Map map;
  std::string error;
  ASSERT_TRUE(loadConfigMap("maps/grid6x6.json", map, error)) << error;
  GridWorld world;
  ASSERT_TRUE(buildGridWorld(map, "maps/grid6x6.json", {}, world, error)) << error;
  fs::path dir = fs::path(RLPR_BINARY_DIR) / "test-output" / "grid-video";
  fs::create_directories(dir);
  GridVideoConfig vc;
  vc.width = 160;
  vc.height = 100;
  vc.fps = 10;
  vc.framesPerStep = 3;
  vc.holdSeconds = 0.5;
  vc.views.gridValues = vc.views.gridPolicy = true;
  GridRun vi(world, GridRunConfig{});
  GridVideoResult result;
  const std::string viPath = (dir / "vi.mp4").string();
  ASSERT_TRUE(exportGridVideo(vi, map, vc, viPath, result, error)) << error;
  // 5 frames of the start, 11 sweeps of 3 frames, 5 more of the last.
  EXPECT_EQ(result.pictures, 12);
  EXPECT_EQ(result.frames, 5 + 11 * 3 + 5);
  auto info = probe(viPath);
  EXPECT_EQ(info["codec_name"], "h264");
  EXPECT_EQ(info["width"], "160");
  EXPECT_EQ(info["nb_read_frames"], std::to_string(result.frames));

  GridRunConfig q;
  q.algo = GridAlgo::kQ;
  q.episodes = 3;
  GridRun learner(world, q);
  vc.step = GridVideoConfig::Step::kEpisode;
  vc.framesPerStep = 2;
  vc.holdSeconds = 0.2;
  vc.views.gridTraces = true;
  int seen = 0;
  const std::string qPath = (dir / "q.mp4").string();
  ASSERT_TRUE(exportGridVideo(learner, map, vc, qPath, result, error, [&](const GridSnapshot& s) {
    EXPECT_EQ(s.episodes, seen++);
  })) << error;
  EXPECT_EQ(result.pictures, 4);
  EXPECT_EQ(result.frames, 2 + 3 * 2 + 2);
  EXPECT_EQ(probe(qPath)["nb_read_frames"], std::to_string(result.frames));
}

// The last frame of a video as RGB bytes (ffmpeg), empty on failure.
std::vector<uint8_t> lastFrame(const std::string& path, int width, int height) {
  std::string cmd = "ffmpeg -v error -sseof -0.2 -i '" + path +
                    "' -frames:v 1 -f rawvideo -pix_fmt rgb24 - 2>/dev/null";
  std::vector<uint8_t> rgb(static_cast<size_t>(width) * static_cast<size_t>(height) * 3);
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return {};
  size_t n = std::fread(rgb.data(), 1, rgb.size(), p);
  pclose(p);
  if (n != rgb.size()) return {};
  return rgb;
}

// Pixels of [x0, x1) x [y0, y1) within `tolerance` (per channel) of colour c.
int countNear(const std::vector<uint8_t>& rgb, int width, int x0, int x1, int y0, int y1,
              const engine::Color& c, int tolerance) {
  const int want[3] = {static_cast<int>(std::lround(c.r * 255.0f)),
                       static_cast<int>(std::lround(c.g * 255.0f)),
                       static_cast<int>(std::lround(c.b * 255.0f))};
  int count = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      const uint8_t* px =
          rgb.data() +
          (static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x)) * 3;
      bool near = true;
      for (int k = 0; k < 3; ++k) near = near && std::abs(px[k] - want[k]) <= tolerance;
      count += near ? 1 : 0;
    }
  return count;
}

// Two runs learning side by side: a frame per few learning episodes, the last one held; the
// episodes are those a session trains by itself; both maps and both curves are in the frame.
TEST(CompareVideo, TwoRunsLearnSideBySideWithTheirCurvesGrowing) {
  std::array<CompareSide, 2> sides;
  sides[0].config = views::test::testConfig();
  sides[0].config.method = rl::Method::kTstc;
  sides[1].config = views::test::testConfig();
  sides[1].config.method = rl::Method::kPlain;
  for (CompareSide& s : sides) {
    s.config.episode.maxSteps = 60;
    s.map = views::test::smallOffice();
  }
  // Each side's episodes as a session trains them alone: the replay is checked against them.
  for (CompareSide& s : sides) {
    auto alone = views::test::makeSession(s.config);
    for (int e = 0; e < 24; ++e) s.expected.push_back(alone->trainEpisode());
    s.expectedSource = "alone";
  }
  CompareVideoConfig vc;
  vc.episodes = 24;
  vc.seconds = 1.0;
  vc.fps = 10;
  vc.holdSeconds = 0.5;
  vc.width = 640;
  vc.height = 360;
  vc.window = 5;
  vc.style.scale = 0.6f;
  fs::path out = ownOutput("compare.mp4");
  CompareVideoResult result;
  std::string error;
  int frames = 0;
  ASSERT_TRUE(exportCompareVideo(sides, vc, out.string(), result, error,
                                 [&](int done, const CompareVideoResult& r) {
                                   ++frames;
                                   EXPECT_EQ(done, 24 * frames / 10);
                                   EXPECT_EQ(static_cast<int>(r.records[0].size()), done);
                                 }))
      << error;
  // 24 episodes in 10 frames (2.4 per frame: frame k ends at episode 24 k / 10), 5 held.
  EXPECT_DOUBLE_EQ(result.episodesPerFrame, 2.4);
  EXPECT_EQ(result.learningFrames, 10);
  EXPECT_EQ(frames, 10);
  EXPECT_EQ(result.frames, 10 + 5);
  EXPECT_EQ(result.labels[0], "le-rlpr · tstc");
  EXPECT_EQ(result.labels[1], "le-rlpr · plain");
  // The same learning episodes as a session trained alone (the step-wise last episode of
  // each frame included).
  for (size_t i = 0; i < 2; ++i) {
    ASSERT_EQ(result.records[i].size(), 24u);
    for (size_t e = 0; e < 24; ++e) {
      const EpisodeRecord& r = sides[i].expected[e];
      EXPECT_EQ(result.records[i][e].episode, r.episode) << i << " " << e;
      EXPECT_EQ(result.records[i][e].steps, r.steps) << i << " " << e;
      EXPECT_EQ(result.records[i][e].success, r.success) << i << " " << e;
    }
  }
  auto info = probe(out.string());
  EXPECT_EQ(info["codec_name"], "h264");
  EXPECT_EQ(info["width"], "640");
  EXPECT_EQ(info["height"], "360");
  EXPECT_EQ(info["nb_read_frames"], "15");
  ASSERT_FALSE(info["duration"].empty());
  EXPECT_NEAR(std::stod(info["duration"]), 1.5, 0.1 + 1e-9);
  // The last frame: each map half shows its run's colour swatch and the robot's trail; the
  // curve strip below shows both runs' colours.
  std::vector<uint8_t> rgb = lastFrame(out.string(), 640, 360);
  ASSERT_FALSE(rgb.empty()) << "ffmpeg could not decode " << out;
  const int mapH = 360 - static_cast<int>(std::lround(360 * vc.curveShare));
  const views::ViewStyle st;
  for (int i = 0; i < 2; ++i) {
    const int x0 = i * 320, x1 = x0 + 320;
    EXPECT_GT(countNear(rgb, 640, x0, x1, 0, mapH, views::seriesColor(i), 40), 30) << i;
    EXPECT_GT(countNear(rgb, 640, x0, x1, 0, mapH, st.plainWall, 30), 100) << i;
    // (the curves' lines and legend swatches are thin at this size)
    EXPECT_GT(countNear(rgb, 640, 0, 640, mapH, 360, views::seriesColor(i), 40), 10) << i;
  }
}

TEST(CompareVideo, RefusesBadSizesAndSidesThatCannotStart) {
  std::array<CompareSide, 2> sides;
  for (CompareSide& s : sides) {
    s.config = views::test::testConfig();
    s.map = views::test::smallOffice();
  }
  CompareVideoConfig vc;
  vc.width = 642;
  CompareVideoResult result;
  std::string error;
  EXPECT_FALSE(exportCompareVideo(sides, vc, "unused.mp4", result, error));
  EXPECT_EQ(error,
            "video size 642x1080: the width must be a multiple of 4 and the height even, "
            "both at least 64");
  vc.width = 640;
  sides[1].config.method = rl::Method::kGrid;  // not on le-rlpr
  sides[1].label = "right";
  EXPECT_FALSE(exportCompareVideo(sides, vc, "unused.mp4", result, error));
  EXPECT_EQ(error.rfind("right: ", 0), 0u) << error;
  EXPECT_FALSE(fs::exists("unused.mp4"));
  // A run whose own episodes the replay does not repeat (it began from a learned agent).
  sides[1].config.method = rl::Method::kPlain;
  vc.width = 128;
  vc.height = 64;
  vc.episodes = 2;
  EpisodeRecord other;
  other.episode = 1;
  other.steps = 99999;
  sides[0].expected = {other};
  sides[0].expectedSource = "runs/x/episodes.csv";
  const fs::path out = ownOutput("refused.mp4");
  EXPECT_FALSE(exportCompareVideo(sides, vc, out.string(), result, error));
  EXPECT_EQ(error.rfind("runs/x/episodes.csv: episode 1 took 99999 steps (no goal) but replays "
                        "with ",
                        0),
            0u)
      << error;
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace lab
