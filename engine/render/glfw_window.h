// A GLFW 3.3 window with an OpenGL 3.3 core context that presents a Renderer's framebuffer.
// The GUI layer draws ImGui on top between present() and swapBuffers(). Needs a display (X11);
// headless code uses EglContext instead.
#pragma once

#include <string>

struct GLFWwindow;

namespace engine {

class Renderer;

/// Window settings.
struct WindowConfig {
  std::string title = "rlpr-lab";
  int width = 1280;  ///< initial client size, screen coordinates
  int height = 720;
  bool visible = true;
  bool resizable = true;
  bool vsync = true;  ///< swap interval 1
};

/// Owns GLFW (initialised on open(), terminated on close()) and one window; one per process.
class GlfwWindow {
 public:
  GlfwWindow() = default;
  ~GlfwWindow();
  GlfwWindow(const GlfwWindow&) = delete;
  GlfwWindow& operator=(const GlfwWindow&) = delete;

  /// Opens the window and makes its context current; false with GLFW's message (e.g. no
  /// DISPLAY) on failure.
  bool open(const WindowConfig& config, std::string& error);
  /// Destroys the window and terminates GLFW (also done by the destructor).
  void close();
  /// The GLFW handle for input callbacks and the ImGui GLFW backend (nullptr if not open).
  GLFWwindow* handle() const { return window_; }
  /// True once the user asked to close the window.
  bool shouldClose() const;
  /// Processes pending window events.
  void pollEvents();
  /// Size of the default framebuffer in pixels.
  void framebufferSize(int& width, int& height) const;
  /// Makes the window's context current on the calling thread.
  void makeCurrent();
  /// Copies the renderer's framebuffer into the window's back buffer (stretched to fill it)
  /// and leaves the default framebuffer bound for drawing on top.
  void present(const Renderer& renderer);
  /// Shows the back buffer.
  void swapBuffers();

 private:
  GLFWwindow* window_ = nullptr;
  bool initialised_ = false;
};

}  // namespace engine
