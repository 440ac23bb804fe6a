// GLFW events to an InputState: key, button and character callbacks, the wheel, mouse and
// window size. A key or button pressed and released between two frames still shows as down
// for one frame, so that quick clicks and taps are not lost (a slow frame lasts 30 ms).
#pragma once

#include <array>
#include <vector>

#include "app/gui/input_state.h"

struct GLFWwindow;

namespace gui {

/// Collects one window's input; installs its callbacks (the window's user pointer is this).
class GlfwInput {
 public:
  explicit GlfwInput(GLFWwindow* window);
  ~GlfwInput();
  GlfwInput(const GlfwInput&) = delete;
  GlfwInput& operator=(const GlfwInput&) = delete;

  /// The input since the last call (wheel and characters are consumed).
  InputState collect();

  /// Callback targets (public for the C callbacks).
  void onKey(int key, int action, int mods);
  void onButton(int button, int action);
  void onChar(unsigned c) { chars_.push_back(c); }
  void onScroll(double y) { wheel_ += static_cast<float>(y); }

 private:
  GLFWwindow* window_;
  std::array<bool, keys::kCount> keys_{};
  std::array<bool, keys::kCount> keyPressed_{};  // went down since the last collect()
  std::array<bool, 3> buttonPressed_{};          // left, right, middle: the same
  std::array<bool, 3> wasDown_{};                // as reported by the last collect()
  std::array<bool, 3> deferred_{};               // a press held back one frame (see collect)
  float lastX_ = -1.0f, lastY_ = -1.0f;          // the cursor at the last collect()
  int pressMods_ = 0;  // GLFW modifier bits held at those presses (a fast Ctrl+S keeps its Ctrl)
  std::vector<unsigned> chars_;
  float wheel_ = 0.0f;
  double lastTime_ = 0.0;
};

}  // namespace gui
