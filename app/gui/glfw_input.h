// GLFW events to an InputState: key and character callbacks, the wheel, mouse and window size.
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
  void onKey(int key, int action);
  void onChar(unsigned c) { chars_.push_back(c); }
  void onScroll(double y) { wheel_ += static_cast<float>(y); }

 private:
  GLFWwindow* window_;
  std::array<bool, keys::kCount> keys_{};
  std::vector<unsigned> chars_;
  float wheel_ = 0.0f;
  double lastTime_ = 0.0;
};

}  // namespace gui
