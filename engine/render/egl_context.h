// A headless OpenGL context: EGL on Mesa's surfaceless platform (no display, no window, no
// X server), for the CLI, tests and video export. Render into a Renderer's framebuffer.
#pragma once

#include <string>

namespace engine {

/// Requested context version (core profile).
struct EglContextConfig {
  int major = 3;
  int minor = 3;
};

/// Owns one EGL context; create() makes it current on the calling thread.
class EglContext {
 public:
  EglContext() = default;
  ~EglContext();
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

  /// Creates a GL core context on EGL_PLATFORM_SURFACELESS_MESA and makes it current.
  /// False with a message naming the missing piece (EGL, the extension, the GL version).
  bool create(std::string& error, const EglContextConfig& config = {});
  /// Makes the context current on the calling thread; false if it could not.
  bool makeCurrent();
  /// Releases and destroys the context (also done by the destructor).
  void destroy();
  /// True after a successful create().
  bool valid() const { return context_ != nullptr; }
  /// The GL_RENDERER string of the context (e.g. "llvmpipe (LLVM 15.0.6, 256 bits)").
  std::string rendererName() const;

 private:
  void* display_ = nullptr;  ///< EGLDisplay
  void* context_ = nullptr;  ///< EGLContext
};

}  // namespace engine
