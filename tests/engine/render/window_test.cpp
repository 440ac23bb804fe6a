// The GLFW window presents exactly the pixels headless rendering reads back. Runs under
// xvfb-run (see CMakeLists.txt): a real X display with Mesa's software GL.
#include <gtest/gtest.h>

#include <cstdlib>

#define GL_GLEXT_PROTOTYPES 1
#define GLFW_INCLUDE_NONE
#include <GL/gl.h>
#include <GLFW/glfw3.h>

#include "engine/render/glfw_window.h"
#include "engine/render/image.h"
#include "engine/render/renderer.h"

namespace engine {
namespace {

TEST(GlfwWindow, FailsClearlyWithoutADisplay) {
  const char* display = std::getenv("DISPLAY");
  std::string saved = display ? display : "";
  unsetenv("DISPLAY");
  GlfwWindow window;
  std::string error;
  EXPECT_FALSE(window.open(WindowConfig{}, error));
  EXPECT_EQ(
      error.rfind("GLFW: cannot initialise (is there a display? headless commands use EGL)", 0), 0u)
      << error;
  EXPECT_NE(error.find("DISPLAY"), std::string::npos) << error;
  EXPECT_EQ(window.handle(), nullptr);
  if (!saved.empty()) setenv("DISPLAY", saved.c_str(), 1);
}

TEST(GlfwWindow, PresentShowsTheRenderedFramebufferUpright) {
  ASSERT_NE(std::getenv("DISPLAY"), nullptr) << "run under xvfb-run";
  GlfwWindow window;
  std::string error;
  WindowConfig cfg;
  cfg.width = 96;
  cfg.height = 64;
  cfg.resizable = false;
  cfg.vsync = false;
  ASSERT_TRUE(window.open(cfg, error)) << error;
  ASSERT_NE(window.handle(), nullptr);
  int fw = 0, fh = 0;
  window.framebufferSize(fw, fh);
  ASSERT_EQ(fw, 96);
  ASSERT_EQ(fh, 64);

  Renderer renderer;
  ASSERT_TRUE(renderer.init(error)) << error;
  renderer.resize(fw, fh);
  DrawList dl;
  dl.setSpace(Space::kScreen);
  dl.tile(Vec2(0, 0), Vec2(30, 10), Color::rgb8(255, 0, 0));  // top-left marker
  dl.disc(Vec2(60, 40), 15, Color::rgb8(0, 130, 200, 180));
  dl.text(Vec2(4, 50), "ψ=1", colors::kBlack, 12.0f);
  renderer.render(dl, Camera(Vec2(0, 0), 1.0, fw, fh), Color::rgb8(240, 240, 230));
  std::vector<uint8_t> headless;
  renderer.readPixels(headless);

  window.present(renderer);
  // Read the back buffer before swapping; GL's row 0 is the bottom, so flip to compare.
  std::vector<uint8_t> shown(headless.size());
  glReadBuffer(GL_BACK);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, fw, fh, GL_RGBA, GL_UNSIGNED_BYTE, shown.data());
  std::vector<uint8_t> flipped(shown.size());
  const size_t row = static_cast<size_t>(fw) * 4;
  for (int y = 0; y < fh; ++y)
    std::copy_n(&shown[static_cast<size_t>(fh - 1 - y) * row], row, &flipped[y * row]);
  // The window's alpha channel may be absent (reads as 255); compare colour channels.
  for (size_t i = 3; i < flipped.size(); i += 4) flipped[i] = headless[i];
  ImageDiff d = compareImages(headless, flipped, fw, fh);
  EXPECT_EQ(d.maxDiff, 0) << d.differingPixels << " pixels differ";
  EXPECT_EQ(flipped[0], 255);  // the marker is in the top-left corner of the window
  EXPECT_EQ(flipped[1], 0);
  window.swapBuffers();
  window.pollEvents();
  EXPECT_FALSE(window.shouldClose());
}

}  // namespace
}  // namespace engine
