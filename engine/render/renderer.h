// The OpenGL 3.3 core renderer: draws a DrawList into its own framebuffer, which a window
// blits (GlfwWindow::present) and headless code reads back (readPixels). Whoever made the GL
// context (GlfwWindow or EglContext), the pixels are the same.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "engine/render/draw_list.h"
#include "engine/render/font.h"
#include "engine/render/tessellator.h"

namespace engine {

/// Renderer settings.
struct RendererConfig {
  /// MSAA samples of the drawing framebuffer, resolved into the readable one; 0 or 1 turns it
  /// off. Off by default: every edge is already anti-aliased by the tessellator, 4x MSAA made
  /// the 1280x720 bench frame 3.5x dearer on llvmpipe (50 vs 14 ms of CPU), and llvmpipe 22.3
  /// widens scissor rectangles by half a pixel to the left and top under MSAA.
  int samples = 0;
  /// Framebuffer size before the first resize(), pixels.
  int width = 640;
  int height = 480;
  GlyphAtlasConfig atlas;
  TessellatorConfig tessellator;
};

/// What the last render() drew.
struct FrameStats {
  uint32_t vertices = 0;
  uint32_t indices = 0;
  uint32_t drawCalls = 0;
};

/// Draws draw lists from one vertex buffer with three shaders (shapes, text, images) and a draw
/// call per run of one shader within a clip rectangle (and per image).
/// All methods need the GL context that was current at init().
class Renderer {
 public:
  explicit Renderer(const RendererConfig& config = {});
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Compiles the shaders, bakes the glyph atlas and creates the framebuffer; needs a current
  /// GL 3.3 core context. False with a message on failure.
  bool init(std::string& error);
  /// Sets the framebuffer size in pixels, clamped to 1 .. the driver's largest; cheap if
  /// unchanged.
  void resize(int width, int height);
  /// Clears to clear and draws list through camera (use a camera with this viewport size).
  void render(const DrawList& list, const Camera& camera, const Color& clear);
  /// The framebuffer as RGBA8, top row first, width() * height() * 4 bytes.
  void readPixels(std::vector<uint8_t>& rgba) const;

  /// GL name of the colour texture (RGBA8). Its row 0 is the top of the image, so
  /// ImGui::Image(tex, size, {0, 0}, {1, 1}) shows it upright.
  unsigned framebufferTexture() const;
  /// GL name of the single-sample framebuffer holding that texture (the blit source).
  unsigned framebuffer() const;
  /// Framebuffer width in pixels.
  int width() const;
  /// Framebuffer height in pixels.
  int height() const;
  /// MSAA samples in use (0 when off).
  int samples() const;
  /// Counts of the last frame.
  const FrameStats& stats() const;
  /// The glyph atlas (valid after init()).
  const GlyphAtlas& atlas() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace engine
