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
              keys::kTab == GLFW_KEY_TAB && keys::kSpace == GLFW_KEY_SPACE);

namespace {

GlfwInput* self(GLFWwindow* w) { return static_cast<GlfwInput*>(glfwGetWindowUserPointer(w)); }

}  // namespace

GlfwInput::GlfwInput(GLFWwindow* window) : window_(window) {
  glfwSetWindowUserPointer(window, this);
  glfwSetKeyCallback(window, [](GLFWwindow* w, int key, int, int action, int) {
    self(w)->onKey(key, action);
  });
  glfwSetCharCallback(window, [](GLFWwindow* w, unsigned c) { self(w)->onChar(c); });
  glfwSetScrollCallback(window, [](GLFWwindow* w, double, double y) { self(w)->onScroll(y); });
  lastTime_ = glfwGetTime();
}

GlfwInput::~GlfwInput() {
  glfwSetKeyCallback(window_, nullptr);
  glfwSetCharCallback(window_, nullptr);
  glfwSetScrollCallback(window_, nullptr);
  glfwSetWindowUserPointer(window_, nullptr);
}

void GlfwInput::onKey(int key, int action) {
  if (key < 0 || key >= keys::kCount) return;
  keys_[static_cast<size_t>(key)] = action != GLFW_RELEASE;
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
  in.mouseDown[0] = glfwGetMouseButton(window_, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
  in.mouseDown[1] = glfwGetMouseButton(window_, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS;
  in.mouseDown[2] = glfwGetMouseButton(window_, GLFW_MOUSE_BUTTON_MIDDLE) == GLFW_PRESS;
  in.wheel = wheel_;
  wheel_ = 0.0f;
  in.keysDown = keys_;
  in.ctrl = keys_[GLFW_KEY_LEFT_CONTROL] || keys_[GLFW_KEY_RIGHT_CONTROL];
  in.shift = keys_[GLFW_KEY_LEFT_SHIFT] || keys_[GLFW_KEY_RIGHT_SHIFT];
  in.alt = keys_[GLFW_KEY_LEFT_ALT] || keys_[GLFW_KEY_RIGHT_ALT];
  in.super = keys_[GLFW_KEY_LEFT_SUPER] || keys_[GLFW_KEY_RIGHT_SUPER];
  in.chars.swap(chars_);
  chars_.clear();
  return in;
}

}  // namespace gui
