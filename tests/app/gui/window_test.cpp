// The real window under Xvfb: `rlpr-lab gui MAP --screenshot out.png --frames 30` must show
// the editor with the map (several distinct colours, the office's wall colours), and the
// benchmark flag must print frames/s and actions/s. Skipped only if xvfb-run is missing.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <set>
#include <string>

#include "engine/map/map_io.h"
#include "engine/render/image.h"
#include "rlpr_paths.h"

namespace {

namespace fs = std::filesystem;

bool haveXvfb() { return std::system("command -v xvfb-run > /dev/null 2>&1") == 0; }

// Runs a shell command, returns its exit code and its stdout.
int run(const std::string& cmd, std::string& out) {
  out.clear();
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return -1;
  char buf[512];
  while (fgets(buf, sizeof buf, p)) out += buf;
  int status = pclose(p);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// rlpr-lab under Xvfb; the sanitizer build preloads what RLPR_X_TEST_PRELOAD names for
// rlpr-lab alone, not for Xvfb (cmake/rlpr.cmake says why).
std::string xvfb(const std::string& args) {
  const std::string preload = RLPR_X_TEST_PRELOAD;
  return "cd " + std::string(RLPR_SOURCE_DIR) + " && xvfb-run -a -s \"-screen 0 1280x800x24\" " +
         (preload.empty() ? "" : "env LD_PRELOAD='" + preload + "' ") + RLPR_CLI + " " + args +
         " 2>&1";
}

TEST(GuiWindow, ScreenshotUnderXvfbShowsTheMap) {
  if (!haveXvfb()) GTEST_SKIP() << "xvfb-run is not installed (apt-get install xvfb xauth)";
  fs::path dir = fs::temp_directory_path() / "rlpr_gui_window";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::string shot = (dir / "out.png").string(), out;
  int code = run(xvfb("gui maps/office.json --screenshot " + shot + " --frames 30 --captures " +
                      (dir / "captures").string()),
                 out);
  ASSERT_EQ(code, 0) << out;
  int w = 0, h = 0;
  std::vector<uint8_t> rgba;
  std::string error;
  ASSERT_TRUE(engine::readPng(shot, w, h, rgba, error)) << error;
  EXPECT_EQ(w, 1280);
  EXPECT_EQ(h, 800);
  // Not blank: many distinct colours (UI greys, text anti-aliasing, the map).
  std::set<uint32_t> colours;
  std::map<uint32_t, int> count;
  for (size_t i = 0; i < rgba.size(); i += 4) {
    uint32_t c = rgba[i] | (rgba[i + 1] << 8) | (rgba[i + 2] << 16);
    colours.insert(c);
    ++count[c];
  }
  EXPECT_GT(colours.size(), 50u);
  // Every landmark colour of the office's walls is on screen (at least a few pixels each).
  auto map = engine::loadMap(std::string(RLPR_SOURCE_DIR) + "/maps/office.json", error);
  ASSERT_TRUE(map.has_value()) << error;
  std::set<int> used;
  for (const auto& wall : map->walls)
    if (wall.color > 0) used.insert(wall.color);
  ASSERT_FALSE(used.empty());
  for (int c : used) {
    const engine::Rgb& p = map->palette[static_cast<size_t>(c - 1)];
    int near = 0;
    for (const auto& [col, n] : count) {
      int dr = static_cast<int>(col & 0xFF) - p[0], dg = static_cast<int>((col >> 8) & 0xFF) - p[1],
          db = static_cast<int>((col >> 16) & 0xFF) - p[2];
      // Exact palette colour inside a 4 px wall line; a small tolerance for MSAA resolve.
      if (dr * dr + dg * dg + db * db <= 12) near += n;
    }
    EXPECT_GT(near, 40) << "palette colour " << c << " (" << int(p[0]) << "," << int(p[1]) << ","
                        << int(p[2]) << ") is missing from the screenshot";
  }
}

TEST(GuiWindow, BenchmarkPrintsFramesAndActionsPerSecond) {
  if (!haveXvfb()) GTEST_SKIP() << "xvfb-run is not installed (apt-get install xvfb xauth)";
  std::string out;
  int code = run(xvfb("gui tests/app/data/small_room.json --benchmark-seconds 2"), out);
  ASSERT_EQ(code, 0) << out;
  double fps = 0.0, aps = 0.0;
  size_t at = out.find("benchmark:");
  ASSERT_NE(at, std::string::npos) << out;
  ASSERT_NE(out.find("frames/s"), std::string::npos) << out;
  ASSERT_EQ(std::sscanf(out.c_str() + out.find(": ", out.find("frames:", at)) + 2, "%lf", &fps), 1)
      << out;
  ASSERT_EQ(std::sscanf(out.c_str() + out.find("actions: ", at) + 9, "%lf", &aps), 1) << out;
  EXPECT_GT(fps, 1.0) << out;
  EXPECT_GT(aps, 100.0) << out;
}

TEST(GuiWindow, NoDisplayIsReported) {
  std::string out;
  int code = run("env -u DISPLAY -u WAYLAND_DISPLAY " + std::string(RLPR_CLI) + " gui 2>&1", out);
  EXPECT_NE(code, 0);
  EXPECT_NE(out.find("GLFW"), std::string::npos) << out;
}

}  // namespace
