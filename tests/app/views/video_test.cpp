// Video export of short greedy episodes, checked with ffprobe: H.264, the frame count (title
// frames + frames per action x actions + outcome frames per episode) and the duration.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>

#include "app/lab/grid_video.h"
#include "app/lab/training.h"
#include "app/lab/video_export.h"
#include "tests/app/views/view_test_util.h"
#include "rlpr_paths.h"

namespace fs = std::filesystem;

namespace lab {
namespace {

// `ffprobe` key=value lines of the first video stream and the format.
std::map<std::string, std::string> probe(const std::string& path) {
  std::string cmd = "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
                    "stream=codec_name,nb_read_frames,width,height,r_frame_rate:format=duration "
                    "-of default=noprint_wrappers=1 '" + path + "' 2>&1";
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
  fs::path out = fs::path(RLPR_BINARY_DIR) / "test-output" / "views" / "episodes.mp4";
  fs::create_directories(out.parent_path());
  fs::remove(out);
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
  fs::path out = fs::path(RLPR_BINARY_DIR) / "test-output" / "views" / "cut.mp4";
  fs::create_directories(out.parent_path());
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
  ASSERT_TRUE(exportGridVideo(learner, map, vc, qPath, result, error,
                              [&](const GridSnapshot& s) { EXPECT_EQ(s.episodes, seen++); }))
      << error;
  EXPECT_EQ(result.pictures, 4);
  EXPECT_EQ(result.frames, 2 + 3 * 2 + 2);
  EXPECT_EQ(probe(qPath)["nb_read_frames"], std::to_string(result.frames));
}

}  // namespace
}  // namespace lab
