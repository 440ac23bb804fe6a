#include "engine/render/image.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "engine/io/atomic_file.h"
#include "rlpr_paths.h"

namespace engine {
namespace {

std::string tempPath(const std::string& name) {
  std::filesystem::path dir = std::filesystem::path(RLPR_BINARY_DIR) / "test-output" / "image";
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

std::vector<uint8_t> pattern(int w, int h) {
  std::vector<uint8_t> px(static_cast<size_t>(w * h * 4));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      uint8_t* p = &px[static_cast<size_t>((y * w + x) * 4)];
      p[0] = static_cast<uint8_t>(x * 7);
      p[1] = static_cast<uint8_t>(y * 13);
      p[2] = static_cast<uint8_t>(x ^ y);
      p[3] = static_cast<uint8_t>(255 - x);
    }
  return px;
}

TEST(Png, RoundTripKeepsEveryByteAndTheRowOrder) {
  const int w = 37, h = 21;
  const std::vector<uint8_t> px = pattern(w, h);
  const std::string path = tempPath("roundtrip.png");
  std::string error;
  ASSERT_TRUE(writePng(path, w, h, px, error)) << error;
  EXPECT_FALSE(std::filesystem::exists(temporaryPath(path)));
  int rw = 0, rh = 0;
  std::vector<uint8_t> back;
  ASSERT_TRUE(readPng(path, rw, rh, back, error)) << error;
  EXPECT_EQ(rw, w);
  EXPECT_EQ(rh, h);
  EXPECT_EQ(back, px);
}

TEST(Png, ErrorsNameTheFile) {
  std::string error;
  int w = 0, h = 0;
  std::vector<uint8_t> px;
  EXPECT_FALSE(readPng("/nonexistent/x.png", w, h, px, error));
  EXPECT_EQ(error.rfind("/nonexistent/x.png: cannot read PNG", 0), 0u) << error;
  EXPECT_FALSE(writePng("/nonexistent/dir/y.png", 2, 2, std::vector<uint8_t>(16), error));
  EXPECT_EQ(error, "/nonexistent/dir/y.png: cannot open for writing: No such file or directory");
  EXPECT_FALSE(writePng(tempPath("short.png"), 2, 2, std::vector<uint8_t>(15), error));
  EXPECT_NE(error.find("short.png: image of 2x2 needs 16 bytes, got 15"), std::string::npos)
      << error;
}

TEST(ImageDiff, MaxMeanAndCountOfDifferences) {
  const int w = 4, h = 2;
  std::vector<uint8_t> a(static_cast<size_t>(w * h * 4), 100), b = a;
  EXPECT_EQ(compareImages(a, b, w, h).maxDiff, 0);
  b[0] = 110;         // pixel 0, red
  b[4 * 5 + 3] = 40;  // pixel 5, alpha
  std::vector<uint8_t> diff;
  ImageDiff d = compareImages(a, b, w, h, &diff);
  EXPECT_TRUE(d.sameSize);
  EXPECT_EQ(d.maxDiff, 60);
  EXPECT_DOUBLE_EQ(d.meanDiff, 70.0 / 32.0);
  EXPECT_EQ(d.differingPixels, 2);
  ASSERT_EQ(diff.size(), a.size());
  EXPECT_EQ(diff[0], 64 + 4 * 10);   // differing pixels are red
  EXPECT_EQ(diff[4 * 1], 300 / 12);  // others are the dimmed expected image
  EXPECT_FALSE(compareImages(a, std::vector<uint8_t>(8), w, h).sameSize);
}

}  // namespace
}  // namespace engine
