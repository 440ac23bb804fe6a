#include "app/gui/glfw_input.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace gui {

// Our key codes are GLFW's: check the ones the editor uses.
static_assert(keys::kEscape == GLFW_KEY_ESCAPE && keys::kEnter == GLFW_KEY_ENTER &&
              keys::kDelete == GLFW_KEY_DELETE && keys::kUp == GLFW_KEY_UP &&
              keys::kLeft == GLFW_KEY_LEFT && keys::kRight == GLFW_KEY_RIGHT &&
              keys::kHome == GLFW_KEY_HOME && keys::kF5 == GLFW_KEY_F5 &&
              keys::kF12 == GLFW_KEY_F12 && keys::kZ == GLFW_KEY_Z && keys::kA == GLFW_KEY_A &&
              keys::kKeypadEnter == GLFW_KEY_KP_ENTER && keys::kBackspace == GLFW_KEY_BACKSPACE &&
              keys::kTab == GLFW_KEY_TAB && keys::kSpace == GLFW_KEY_SPACE &&
              keys::k1 == GLFW_KEY_1 && keys::kMinus == GLFW_KEY_MINUS &&
              keys::kEqual == GLFW_KEY_EQUAL && keys::kKeypad1 == GLFW_KEY_KP_1 &&
              keys::kKeypadAdd == GLFW_KEY_KP_ADD && keys::kKeypadSubtract == GLFW_KEY_KP_SUBTRACT);

namespace {

GlfwInput* self(GLFWwindow* w) { return static_cast<GlfwInput*>(glfwGetWindowUserPointer(w)); }

}  // namespace

GlfwInput::GlfwInput(GLFWwindow* window) : window_(window) {
  glfwSetWindowUserPointer(window, this);
  glfwSetKeyCallback(window, [](GLFWwindow* w, int key, int, int action, int mods) {
    self(w)->onKey(key, action, mods);
  });
  glfwSetMouseButtonCallback(window, [](GLFWwindow* w, int button, int action, int) {
    self(w)->onButton(button, action);
  });
  glfwSetCharCallback(window, [](GLFWwindow* w, unsigned c) { self(w)->onChar(c); });
  glfwSetScrollCallback(window, [](GLFWwindow* w, double, double y) { self(w)->onScroll(y); });
  lastTime_ = glfwGetTime();
}

GlfwInput::~GlfwInput() {
  glfwSetKeyCallback(window_, nullptr);
  glfwSetMouseButtonCallback(window_, nullptr);
  glfwSetCharCallback(window_, nullptr);
  glfwSetScrollCallback(window_, nullptr);
  glfwSetWindowUserPointer(window_, nullptr);
}

void GlfwInput::onKey(int key, int action, int mods) {
  if (key < 0 || key >= keys::kCount) return;
  keys_[static_cast<size_t>(key)] = action != GLFW_RELEASE;
  if (action == GLFW_PRESS) {
    keyPressed_[static_cast<size_t>(key)] = true;
    pressMods_ |= mods;
  }
}

void GlfwInput::onButton(int button, int action) {
  // GLFW numbers left, right, middle as 0, 1, 2, like InputState.
  if (button < 0 || button >= static_cast<int>(buttonPressed_.size())) return;
  if (action == GLFW_PRESS) buttonPressed_[static_cast<size_t>(button)] = true;
}

InputState GlfwInput::collect() {
  InputState in;
  glfwGetWindowSize(window_, &in.width, &in.height);
  glfwGetFramebufferSize(window_, &in.framebufferWidth, &in.framebufferHeight);
  double now = glfwGetTime();
  in.deltaTime = static_cast<float>(now - lastTime_);
  if (in.deltaTime <= 0.0f) in.deltaTime = 1e-4f;
  lastTime_ = now;
  if (glfwGetWindowAttrib(window_, GLFW_HOVERED) || glfwGetWindowAttrib(window_, GLFW_FOCUSED)) {
    double x = 0.0, y = 0.0;
    glfwGetCursorPos(window_, &x, &y);
    in.mouse(static_cast<float>(x), static_cast<float>(y));
  }
  // A press that arrives with a cursor move waits one frame: ImGui needs a frame of hover over
  // an item (tabs, overlapping items) before the click that picks it.
  const bool moved = in.mouseX != lastX_ || in.mouseY != lastY_;
  lastX_ = in.mouseX;
  lastY_ = in.mouseY;
  const int buttons[3] = {GLFW_MOUSE_BUTTON_LEFT, GLFW_MOUSE_BUTTON_RIGHT, GLFW_MOUSE_BUTTON_MIDDLE};
  for (size_t b = 0; b < 3; ++b) {
    const bool held = glfwGetMouseButton(window_, buttons[b]) == GLFW_PRESS;
    if (buttonPressed_[b] && moved && !wasDown_[b] && !deferred_[b]) {
      in.mouseDown[b] = false;  // buttonPressed_ stays set: down next frame (once deferred)
      deferred_[b] = true;
    } else {
      in.mouseDown[b] = buttonPressed_[b] || held;
      buttonPressed_[b] = false;
      deferred_[b] = false;
    }
    wasDown_[b] = in.mouseDown[b];
  }
  in.wheel = wheel_;
  wheel_ = 0.0f;
  for (size_t k = 0; k < keys_.size(); ++k) {
    in.keysDown[k] = keys_[k] || keyPressed_[k];
    keyPressed_[k] = false;
  }
  const auto& k = in.keysDown;
  in.ctrl = k[GLFW_KEY_LEFT_CONTROL] || k[GLFW_KEY_RIGHT_CONTROL] || (pressMods_ & GLFW_MOD_CONTROL);
  in.shift = k[GLFW_KEY_LEFT_SHIFT] || k[GLFW_KEY_RIGHT_SHIFT] || (pressMods_ & GLFW_MOD_SHIFT);
  in.alt = k[GLFW_KEY_LEFT_ALT] || k[GLFW_KEY_RIGHT_ALT] || (pressMods_ & GLFW_MOD_ALT);
  in.super = k[GLFW_KEY_LEFT_SUPER] || k[GLFW_KEY_RIGHT_SUPER] || (pressMods_ & GLFW_MOD_SUPER);
  pressMods_ = 0;
  in.chars.swap(chars_);
  chars_.clear();
  return in;
}

}  // namespace gui
