// The Dear ImGui context of the editor: created with only the OpenGL 3 renderer backend (no
// platform backend), so the window and the headless tests feed it the same InputState. Fonts
// are the embedded DejaVu faces, rebuilt when the UI scale changes.
#pragma once

#include <string>

#include "app/gui/input_state.h"

struct ImGuiContext;
struct ImFont;

namespace gui {

/// Fonts and style of the ImGui layer (our choices).
struct ImGuiLayerConfig {
  float fontPx = 16.0f;  ///< UI font size at scale 1, pixels
  bool dark = false;     ///< dark colour theme (the light one suits projectors)
};

/// Owns one ImGui context with the opengl3 backend.
class ImGuiLayer {
 public:
  explicit ImGuiLayer(const ImGuiLayerConfig& config = {});
  ~ImGuiLayer();
  ImGuiLayer(const ImGuiLayer&) = delete;
  ImGuiLayer& operator=(const ImGuiLayer&) = delete;

  /// Creates the context and the backend objects; needs a current GL 3.3 core context.
  bool init(std::string& error);
  /// Sets the UI scale (fonts and sizes are rebuilt before the next frame).
  void setScale(float scale);
  /// The UI scale.
  float scale() const { return scale_; }
  /// Makes the context current and starts a frame with this input.
  void newFrame(const InputState& input);
  /// Ends the frame and draws it into the bound framebuffer.
  void render();
  /// The bold face (for headings), or nullptr.
  ImFont* bold() const { return bold_; }

 private:
  void rebuildFonts();
  ImGuiLayerConfig config_;
  ImGuiContext* context_ = nullptr;
  ImFont* bold_ = nullptr;
  float scale_ = 1.0f;
  float builtScale_ = 0.0f;
  bool backend_ = false;
};

}  // namespace gui
