// Encodes a known sequence (a square moving right) and checks the file with the FFmpeg tools:
// codec, frame count, duration, size, pixel format, and the content of a decoded frame.
#include "engine/video/video_encoder.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <map>

#include "engine/io/atomic_file.h"
#include "engine/render/image.h"
#include "rlpr_paths.h"

namespace engine {
namespace {

namespace fs = std::filesystem;

constexpr int kW = 160, kH = 120, kFps = 30, kFrames = 45;
constexpr uint8_t kSquare[3] = {230, 25, 75};
constexpr uint8_t kBack[3] = {20, 30, 60};

std::string outPath(const std::string& name) {
  fs::path dir = fs::path(RLPR_BINARY_DIR) / "test-output" / "video";
  fs::create_directories(dir);
  fs::path p = dir / name;
  fs::remove(p);
  return p.string();
}

// Frame i: a 16 x 16 square at x = 10 + 3 i, y = 40 on a dark background.
void drawFrame(int i, std::vector<uint8_t>& rgba) {
  rgba.resize(static_cast<size_t>(kW * kH * 4));
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const bool in = x >= 10 + 3 * i && x < 26 + 3 * i && y >= 40 && y < 56;
      uint8_t* p = &rgba[static_cast<size_t>((y * kW + x) * 4)];
      for (int c = 0; c < 3; ++c) p[c] = in ? kSquare[c] : kBack[c];
      p[3] = 255;
    }
}

std::string run(const std::string& cmd) {
  std::string out;
  FILE* f = popen(cmd.c_str(), "r");
  if (f == nullptr) return out;
  char buf[512];
  while (std::fgets(buf, sizeof buf, f) != nullptr) out += buf;
  pclose(f);
  return out;
}

std::map<std::string, std::string> probe(const std::string& path) {
  std::string out = run(std::string(RLPR_FFPROBE) +
                        " -v error -count_frames -select_streams v:0 -show_entries "
                        "stream=codec_name,width,height,pix_fmt,nb_read_frames,avg_frame_rate:"
                        "format=duration -of default=noprint_wrappers=1 '" +
                        path + "'");
  std::map<std::string, std::string> kv;
  size_t start = 0;
  while (start < out.size()) {
    size_t end = out.find('\n', start);
    if (end == std::string::npos) end = out.size();
    std::string line = out.substr(start, end - start);
    size_t eq = line.find('=');
    if (eq != std::string::npos) kv[line.substr(0, eq)] = line.substr(eq + 1);
    start = end + 1;
  }
  return kv;
}

bool encode(const std::string& path, std::string& error) {
  VideoEncoder enc;
  if (!enc.open(path, kW, kH, kFps, error)) return false;
  std::vector<uint8_t> frame;
  for (int i = 0; i < kFrames; ++i) {
    drawFrame(i, frame);
    if (!enc.addFrame(frame.data(), error)) return false;
  }
  EXPECT_EQ(enc.frameCount(), kFrames);
  return enc.close(error);
}

TEST(VideoEncoder, WritesH264Mp4WithExactFramesAndDuration) {
  ASSERT_NE(std::string(RLPR_FFPROBE), "RLPR_FFPROBE-NOTFOUND") << "install ffmpeg (ffprobe)";
  const std::string path = outPath("square.mp4");
  std::string error;
  ASSERT_TRUE(encode(path, error)) << error;
  ASSERT_TRUE(fs::exists(path));
  EXPECT_FALSE(fs::exists(temporaryPath(path)));
  auto kv = probe(path);
  EXPECT_EQ(kv["codec_name"], "h264");
  EXPECT_EQ(kv["width"], "160");
  EXPECT_EQ(kv["height"], "120");
  EXPECT_EQ(kv["pix_fmt"], "yuv420p");
  EXPECT_EQ(kv["nb_read_frames"], "45");
  EXPECT_EQ(kv["avg_frame_rate"], "30/1");
  ASSERT_FALSE(kv["duration"].empty());
  EXPECT_NEAR(std::stod(kv["duration"]), 1.5, 1e-3);
}

TEST(VideoEncoder, DecodedFramesShowWhatWasEncoded) {
  ASSERT_NE(std::string(RLPR_FFMPEG), "RLPR_FFMPEG-NOTFOUND") << "install ffmpeg";
  const std::string path = outPath("content.mp4");
  std::string error;
  ASSERT_TRUE(encode(path, error)) << error;
  const std::string png = outPath("frame20.png");
  run(std::string(RLPR_FFMPEG) + " -v error -y -i '" + path +
      "' -vf 'select=eq(n\\,20)' -frames:v 1 '" + png + "'");
  int w = 0, h = 0;
  std::vector<uint8_t> rgba;
  ASSERT_TRUE(readPng(png, w, h, rgba, error)) << error;
  ASSERT_EQ(w, kW);
  ASSERT_EQ(h, kH);
  auto at = [&](int x, int y) { return &rgba[static_cast<size_t>((y * w + x) * 4)]; };
  // Frame 20's square spans x 70..85: its centre is the square's colour, x 18 (frame 0's
  // square) is background again. Lossy 4:2:0 coding keeps flat colours within a few levels.
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(at(78, 48)[c], kSquare[c], 12) << "channel " << c;
    EXPECT_NEAR(at(18, 48)[c], kBack[c], 12) << "channel " << c;
    EXPECT_NEAR(at(78, 100)[c], kBack[c], 12) << "channel " << c;
  }
}

TEST(VideoEncoder, RejectsOddSizesAndBadUse) {
  VideoEncoder enc;
  std::string error;
  EXPECT_FALSE(enc.open(outPath("odd.mp4"), 161, 120, 30, error));
  EXPECT_NE(error.find("odd.mp4: video size 161x120 must be positive and even in both "
                       "dimensions (yuv420p)"),
            std::string::npos)
      << error;
  EXPECT_FALSE(enc.open(outPath("odd.mp4"), 160, 0, 30, error));
  EXPECT_NE(error.find("video size 160x0"), std::string::npos) << error;
  EXPECT_FALSE(enc.open(outPath("fps.mp4"), 160, 120, 0, error));
  EXPECT_NE(error.find("fps.mp4: fps 0 must be in 1..1000"), std::string::npos) << error;
  std::vector<uint8_t> frame(static_cast<size_t>(kW * kH * 4));
  EXPECT_FALSE(enc.addFrame(frame.data(), error));
  EXPECT_NE(error.find("addFrame before open"), std::string::npos) << error;
  EXPECT_FALSE(enc.close(error));
  EXPECT_FALSE(enc.open("/nonexistent/dir/v.mp4", kW, kH, kFps, error));
  EXPECT_EQ(error.rfind("/nonexistent/dir/v.mp4: cannot open " +
                            temporaryPath("/nonexistent/dir/v.mp4") + " for writing",
                        0),
            0u)
      << error;
  EXPECT_FALSE(enc.isOpen());
}

TEST(VideoEncoder, WritesATemporaryFileUntilClose) {
  const std::string path = outPath("partial.mp4");
  std::string error;
  std::vector<uint8_t> frame;
  drawFrame(0, frame);
  {
    VideoEncoder enc;
    ASSERT_TRUE(enc.open(path, kW, kH, kFps, error)) << error;
    ASSERT_TRUE(enc.addFrame(frame.data(), error)) << error;
    EXPECT_TRUE(fs::exists(temporaryPath(path)));
    EXPECT_FALSE(fs::exists(path));
    // Destroyed without close(): nothing is left behind.
  }
  EXPECT_FALSE(fs::exists(temporaryPath(path)));
  EXPECT_FALSE(fs::exists(path));
  VideoEncoder enc;
  ASSERT_TRUE(enc.open(path, kW, kH, kFps, error)) << error;
  ASSERT_TRUE(enc.addFrame(frame.data(), error)) << error;
  ASSERT_TRUE(enc.close(error)) << error;
  EXPECT_TRUE(fs::exists(path));
  EXPECT_FALSE(fs::exists(temporaryPath(path)));
  // The encoder can be reused for the next file.
  ASSERT_TRUE(enc.open(outPath("second.mp4"), kW, kH, kFps, error)) << error;
  ASSERT_TRUE(enc.addFrame(frame.data(), error)) << error;
  EXPECT_TRUE(enc.close(error)) << error;
}

}  // namespace
}  // namespace engine
