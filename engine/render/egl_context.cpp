#include "engine/render/egl_context.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>

#include <cstdio>
#include <cstring>

namespace engine {
namespace {

std::string eglErrorText(const char* what) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "EGL: %s failed (error 0x%04x)", what,
                static_cast<unsigned>(eglGetError()));
  return buf;
}

bool hasExtension(const char* list, const char* name) {
  if (list == nullptr) return false;
  const size_t n = std::strlen(name);
  for (const char* p = std::strstr(list, name); p != nullptr; p = std::strstr(p + n, name))
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
  return false;
}

}  // namespace

EglContext::~EglContext() { destroy(); }

bool EglContext::create(std::string& error, const EglContextConfig& config) {
  destroy();
  // Client extensions: the surfaceless platform is what works without a DISPLAY.
  const char* clientExt = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (clientExt == nullptr) {
    error = "EGL: no client extensions; libEGL is missing or too old (install libegl-mesa0)";
    return false;
  }
  if (!hasExtension(clientExt, "EGL_MESA_platform_surfaceless")) {
    error = "EGL: EGL_MESA_platform_surfaceless is not available (needs Mesa's libegl-mesa0)";
    return false;
  }
  auto getPlatformDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (getPlatformDisplay == nullptr) {
    error = "EGL: eglGetPlatformDisplayEXT is not available";
    return false;
  }
  EGLDisplay dpy = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  EGLint vMajor = 0, vMinor = 0;
  if (dpy == EGL_NO_DISPLAY || eglInitialize(dpy, &vMajor, &vMinor) != EGL_TRUE) {
    error = eglErrorText("eglInitialize on the surfaceless platform");
    return false;
  }
  if (eglBindAPI(EGL_OPENGL_API) != EGL_TRUE) {
    error = eglErrorText("eglBindAPI(EGL_OPENGL_API)");
    return false;
  }
  // Any desktop-GL config will do: rendering goes to the renderer's own framebuffer objects.
  // The surface type must be given: its default (window) matches nothing without a display.
  const EGLint configAttribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE,
                                  EGL_OPENGL_BIT, EGL_NONE};
  EGLConfig cfg = nullptr;
  EGLint count = 0;
  if (eglChooseConfig(dpy, configAttribs, &cfg, 1, &count) != EGL_TRUE || count < 1) {
    error = "EGL: no desktop OpenGL config on the surfaceless platform";
    return false;
  }
  const EGLint contextAttribs[] = {EGL_CONTEXT_MAJOR_VERSION,
                                   config.major,
                                   EGL_CONTEXT_MINOR_VERSION,
                                   config.minor,
                                   EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                   EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                   EGL_NONE};
  EGLContext ctx = eglCreateContext(dpy, cfg, EGL_NO_CONTEXT, contextAttribs);
  if (ctx == EGL_NO_CONTEXT) {
    error = eglErrorText(("eglCreateContext for OpenGL " + std::to_string(config.major) + "." +
                          std::to_string(config.minor) + " core")
                             .c_str());
    return false;
  }
  if (eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx) != EGL_TRUE) {
    error = eglErrorText("eglMakeCurrent without a surface");
    eglDestroyContext(dpy, ctx);
    return false;
  }
  display_ = dpy;
  context_ = ctx;
  return true;
}

bool EglContext::makeCurrent() {
  if (context_ == nullptr) return false;
  return eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_) == EGL_TRUE;
}

void EglContext::destroy() {
  if (context_ == nullptr) return;
  if (eglGetCurrentContext() == context_)
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  eglDestroyContext(display_, context_);
  // No eglTerminate: the surfaceless display is shared by every context of the process.
  context_ = nullptr;
  display_ = nullptr;
}

std::string EglContext::rendererName() const {
  if (context_ == nullptr || eglGetCurrentContext() != context_) return {};
  const GLubyte* s = glGetString(GL_RENDERER);
  return s ? reinterpret_cast<const char*>(s) : "";
}

}  // namespace engine
