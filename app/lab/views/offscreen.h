// Headless drawing for the CLI, tests and video export: an EGL surfaceless context and a
// Renderer, drawing views into RGBA8 images or PNG files.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/render/draw_list.h"
#include "engine/render/egl_context.h"
#include "engine/render/renderer.h"

namespace lab::views {

/// One headless GL context with a renderer of a fixed size.
class Offscreen {
 public:
  /// Creates the context and the renderer (width x height px); false with a message on failure.
  /// samples: MSAA samples, 0 (off) by default as in the GUI's map view, so that headless
  /// pictures are the window's pixels; edges are anti-aliased by the tessellator either way,
  /// and 4x MSAA makes a 1280x720 frame about four times dearer on llvmpipe.
  bool init(int width, int height, std::string& error, int samples = 0);
  /// Changes the image size (px, >= 1).
  void resize(int width, int height);
  /// Renders list through camera (its viewport should be width x height) over `clear`.
  void render(const engine::DrawList& list, const engine::Camera& camera,
              const engine::Color& clear);
  /// The last rendered image, RGBA8, top row first.
  void read(std::vector<uint8_t>& rgba);
  /// Renders and writes a PNG atomically.
  bool renderPng(const engine::DrawList& list, const engine::Camera& camera,
                 const engine::Color& clear, const std::string& path, std::string& error);
  /// Image width in pixels.
  int width() const { return width_; }
  /// Image height in pixels.
  int height() const { return height_; }
  /// The renderer (valid after init()).
  engine::Renderer& renderer() { return *renderer_; }

 private:
  engine::EglContext context_;
  std::unique_ptr<engine::Renderer> renderer_;
  std::vector<uint8_t> pixels_;
  int width_ = 0;
  int height_ = 0;
};

}  // namespace lab::views
