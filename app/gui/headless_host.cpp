#include "app/gui/headless_host.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>

namespace gui {

HeadlessHost::~HeadlessHost() {
  if (!context_.valid()) return;
  context_.makeCurrent();
  app_.reset();  // its GL objects go while the context is current
  if (fbo_ != 0) glDeleteFramebuffers(1, &fbo_);
  if (color_ != 0) glDeleteRenderbuffers(1, &color_);
}

bool HeadlessHost::init(int width, int height, const EditorConfig& config, std::string& error) {
  if (!context_.create(error)) return false;
  width_ = width;
  height_ = height;
  glGenRenderbuffers(1, &color_);
  glBindRenderbuffer(GL_RENDERBUFFER, color_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  glGenFramebuffers(1, &fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    error = "headless host: the " + std::to_string(width) + "x" + std::to_string(height) +
            " framebuffer is incomplete";
    return false;
  }
  app_ = std::make_unique<EditorApp>(config);
  return app_->init(error);
}

void HeadlessHost::frame(InputState input) {
  input.width = width_;
  input.height = height_;
  input.framebufferWidth = width_;
  input.framebufferHeight = height_;
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  app_->frame(input);
}

void HeadlessHost::readPixels(std::vector<uint8_t>& rgba) const {
  const size_t row = static_cast<size_t>(width_) * 4;
  std::vector<uint8_t> raw(row * static_cast<size_t>(height_));
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, raw.data());
  rgba.resize(raw.size());
  for (int y = 0; y < height_; ++y)
    std::copy_n(raw.data() + static_cast<size_t>(height_ - 1 - y) * row, row,
                rgba.data() + static_cast<size_t>(y) * row);
}

}  // namespace gui
