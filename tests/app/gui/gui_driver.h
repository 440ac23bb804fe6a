// Drives the real editor headless for the GUI tests: an EGL context, a framebuffer and the
// EditorApp, with mouse and keyboard input injected frame by frame through InputState.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "app/gui/headless_host.h"

namespace gui::test {

/// The window size the tests use.
inline constexpr int kWidth = 1280;
inline constexpr int kHeight = 800;

/// A temporary folder for one test (emptied first).
std::string tempDir(const std::string& name);

/// Writes `json` to dir/name and returns the path.
std::string writeFile(const std::string& dir, const std::string& name, const std::string& json);

/// An editor config for tests: recent files and captures inside `dir`.
EditorConfig testConfig(const std::string& dir);

/// One headless editor and the input state fed to it.
class GuiDriver {
 public:
  /// The editor in a width x height framebuffer.
  explicit GuiDriver(const EditorConfig& config, int width = kWidth, int height = kHeight);
  /// "" if the host started, else why not.
  const std::string& error() const { return error_; }
  EditorApp& app() { return host_.app(); }
  InputState& input() { return in_; }
  HeadlessHost& host() { return host_; }

  /// Runs n frames with the current input (characters are sent in the first only).
  void frames(int n = 1);
  /// Moves the mouse to a window point (one frame).
  void moveTo(const Vec2& window);
  /// Moves the mouse over a world point of viewport 0 (one frame).
  void moveToWorld(const Vec2& world);
  /// Left button down / up (one frame each).
  void press();
  void release();
  /// Move, press, release at a window point.
  void click(const Vec2& window);
  /// Move, press, release at a world point of viewport 0.
  void clickWorld(const Vec2& world);
  /// Two clicks in quick succession at a world point.
  void doubleClickWorld(const Vec2& world);
  /// Press at `from`, move in `steps` frames to `to`, release (world points).
  void dragWorld(const Vec2& from, const Vec2& to, int steps = 6);
  /// Presses and releases a key with modifiers (two frames).
  void key(int k, bool ctrl = false, bool shift = false);
  /// Types characters (one frame).
  void type(const std::string& text);
  /// Clicks the centre of a named widget of the last frame; false if it was not drawn.
  bool clickItem(const std::string& name);
  /// Runs frames (about 100 per second at most, like a window with vsync) until cond() holds
  /// or `seconds` of wall time passed; true if it held.
  bool waitFor(const std::function<bool()>& cond, double seconds);
  /// Holds Alt (snapping off) for the following input.
  void setAlt(bool on) { in_.alt = on; }

 private:
  HeadlessHost host_;
  InputState in_;
  std::string error_;
};

}  // namespace gui::test
