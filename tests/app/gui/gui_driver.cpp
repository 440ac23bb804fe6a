#include "gui_driver.h"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "rlpr_paths.h"

namespace gui::test {

namespace fs = std::filesystem;

std::string tempDir(const std::string& name) {
  // Inside the build tree, so that two checkouts running their tests at once do not share it.
  fs::path d = fs::path(RLPR_BINARY_DIR) / "test-output" / "gui" / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d.string();
}

std::string writeFile(const std::string& dir, const std::string& name, const std::string& json) {
  std::string path = (fs::path(dir) / name).string();
  std::ofstream(path) << json;
  return path;
}

EditorConfig testConfig(const std::string& dir) {
  EditorConfig c;
  c.configDir = (fs::path(dir) / "config").string();
  c.captureDir = (fs::path(dir) / "captures").string();
  return c;
}

GuiDriver::GuiDriver(const EditorConfig& config, int width, int height) {
  if (!host_.init(width, height, config, error_)) return;
  in_.mouse(-1e9f, -1e9f);
  frames(2);  // the first frames lay out the windows and fit the map
}

void GuiDriver::frames(int n) {
  for (int i = 0; i < n; ++i) {
    host_.frame(in_);
    in_.chars.clear();
    in_.wheel = 0.0f;
  }
}

void GuiDriver::moveTo(const Vec2& w) {
  in_.mouse(static_cast<float>(w.x()), static_cast<float>(w.y()));
  frames(1);
}

void GuiDriver::moveToWorld(const Vec2& world) { moveTo(app().worldToWindow(world)); }

void GuiDriver::press() {
  in_.mouseDown[0] = true;
  frames(1);
}

void GuiDriver::release() {
  in_.mouseDown[0] = false;
  frames(1);
}

void GuiDriver::click(const Vec2& w) {
  moveTo(w);
  press();
  release();
}

void GuiDriver::clickWorld(const Vec2& world) {
  click(app().worldToWindow(world));
  // Keep consecutive clicks from counting as a double-click (ImGui: 0.30 s).
  in_.deltaTime = 0.35f;
  frames(1);
  in_.deltaTime = 1.0f / 60.0f;
}

void GuiDriver::doubleClickWorld(const Vec2& world) {
  moveToWorld(world);
  press();
  release();
  press();
  release();
}

void GuiDriver::dragWorld(const Vec2& from, const Vec2& to, int steps) {
  moveToWorld(from);
  press();
  for (int i = 1; i <= steps; ++i) moveToWorld(from + (to - from) * (static_cast<double>(i) / steps));
  release();
}

void GuiDriver::key(int k, bool ctrl, bool shift) {
  in_.ctrl = ctrl;
  in_.shift = shift;
  in_.keysDown[static_cast<size_t>(k)] = true;
  frames(1);
  in_.keysDown[static_cast<size_t>(k)] = false;
  frames(1);
  in_.ctrl = in_.shift = false;
}

void GuiDriver::type(const std::string& text) {
  for (char c : text) in_.chars.push_back(static_cast<unsigned char>(c));
  frames(1);
}

bool GuiDriver::clickItem(const std::string& name) {
  Vec2 a, b;
  if (!app().itemRect(name, a, b)) return false;
  click(0.5 * (a + b));
  return true;
}

bool GuiDriver::waitFor(const std::function<bool()>& cond, double seconds) {
  auto start = std::chrono::steady_clock::now();
  while (!cond()) {
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > seconds)
      return false;
    frames(1);
    // A window waits for vsync between frames: leave the CPU to the worker threads too.
    std::this_thread::sleep_for(std::chrono::milliseconds(8));
  }
  return true;
}

}  // namespace gui::test
