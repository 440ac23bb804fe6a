#include "app/lab/views/offscreen.h"

#include "engine/render/image.h"

namespace lab::views {

bool Offscreen::init(int width, int height, std::string& error, int samples) {
  if (width < 1 || height < 1) {
    error = "image size " + std::to_string(width) + "x" + std::to_string(height) +
            " is not positive";
    return false;
  }
  if (!context_.create(error)) return false;
  engine::RendererConfig rc;
  rc.width = width;
  rc.height = height;
  rc.samples = samples;
  renderer_ = std::make_unique<engine::Renderer>(rc);
  if (!renderer_->init(error)) {
    renderer_.reset();
    return false;
  }
  renderer_->resize(width, height);
  width_ = width;
  height_ = height;
  return true;
}

void Offscreen::resize(int width, int height) {
  renderer_->resize(width, height);
  width_ = renderer_->width();
  height_ = renderer_->height();
}

void Offscreen::render(const engine::DrawList& list, const engine::Camera& camera,
                       const engine::Color& clear) {
  renderer_->render(list, camera, clear);
}

void Offscreen::read(std::vector<uint8_t>& rgba) { renderer_->readPixels(rgba); }

bool Offscreen::renderPng(const engine::DrawList& list, const engine::Camera& camera,
                          const engine::Color& clear, const std::string& path,
                          std::string& error) {
  render(list, camera, clear);
  read(pixels_);
  return engine::writePng(path, width_, height_, pixels_, error);
}

}  // namespace lab::views
