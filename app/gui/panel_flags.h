// ImGui window flags shared by the editor's fixed panels (internal to app/gui).
#pragma once

#include "imgui.h"

namespace gui {

/// The fixed panels draw no background: EditorApp::frame clears the window to the panel colour
/// first, which costs almost nothing, while full-height blended quads cost fill rate on llvmpipe.
inline constexpr ImGuiWindowFlags kPanelFlags = ImGuiWindowFlags_NoBackground;

}  // namespace gui
