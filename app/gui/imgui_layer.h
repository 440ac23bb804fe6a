// The Dear ImGui context of the editor: created with only the OpenGL 3 renderer backend (no
// platform backend), so the window and the headless tests feed it the same InputState. Fonts
// are the embedded DejaVu faces, rebuilt when the UI scale changes.
#pragma once

#include <string>

#include "app/gui/input_state.h"

struct ImGuiContext;
struct ImFont;

namespace gui {

/// Colour themes of the UI.
enum class UiTheme {
  kLight,    ///< ImGui's light theme with framed fields (the editor's default)
  kDark,     ///< ImGui's dark theme
  kLecture,  ///< high contrast for a projector: black on white, strong edges, bold accents
};

/// Fonts and style of the ImGui layer (our choices).
struct ImGuiLayerConfig {
  float fontPx = 16.0f;  ///< UI font size at scale 1, pixels
  UiTheme theme = UiTheme::kLight;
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
  /// Sets the colour theme (applied before the next frame, with the sizes).
  void setTheme(UiTheme theme);
  /// The colour theme.
  UiTheme theme() const { return config_.theme; }
  /// The body text size at the current scale, pixels of ImGui's display (before the
  /// framebuffer scale).
  float fontPx() const { return config_.fontPx * scale_; }
  /// Makes the context current and starts a frame with this input.
  void newFrame(const InputState& input);
  /// Ends the frame and draws it into the bound framebuffer.
  void render();
  /// The bold face (for headings), or nullptr.
  ImFont* bold() const { return bold_; }

 private:
  void rebuildFonts();
  void applyStyle();
  ImGuiLayerConfig config_;
  ImGuiContext* context_ = nullptr;
  ImFont* bold_ = nullptr;
  float scale_ = 1.0f;
  float builtScale_ = 0.0f;
  bool styleDue_ = true;  // the theme changed: the style is set again before the next frame
  bool backend_ = false;
};

}  // namespace gui
