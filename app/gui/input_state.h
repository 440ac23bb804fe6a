// The input of one GUI frame, independent of where it came from: the GLFW window fills it from
// its events, the headless tests fill it by hand. EditorApp::frame() hands it to ImGui.
// Key indices are GLFW key codes (printable keys are their upper-case ASCII code).
#pragma once

#include <array>
#include <vector>

namespace gui {

/// Key indices (the GLFW 3.3 key codes; glfw_input.cpp checks them against GLFW's).
namespace keys {
inline constexpr int kSpace = 32;
inline constexpr int kMinus = 45;
inline constexpr int k1 = 49;  ///< k1 + i for the digit key i + 1 (i < 9)
inline constexpr int kEqual = 61;
inline constexpr int kA = 65;
inline constexpr int kC = 67;
inline constexpr int kD = 68;
inline constexpr int kG = 71;
inline constexpr int kI = 73;
inline constexpr int kK = 75;
inline constexpr int kL = 76;
inline constexpr int kN = 78;
inline constexpr int kO = 79;
inline constexpr int kP = 80;
inline constexpr int kR = 82;
inline constexpr int kS = 83;
inline constexpr int kV = 86;
inline constexpr int kW = 87;
inline constexpr int kX = 88;
inline constexpr int kY = 89;
inline constexpr int kZ = 90;
inline constexpr int kEscape = 256;
inline constexpr int kEnter = 257;
inline constexpr int kTab = 258;
inline constexpr int kBackspace = 259;
inline constexpr int kInsert = 260;
inline constexpr int kDelete = 261;
inline constexpr int kRight = 262;
inline constexpr int kLeft = 263;
inline constexpr int kDown = 264;
inline constexpr int kUp = 265;
inline constexpr int kPageUp = 266;
inline constexpr int kPageDown = 267;
inline constexpr int kHome = 268;
inline constexpr int kEnd = 269;
inline constexpr int kF5 = 294;
inline constexpr int kF12 = 301;
inline constexpr int kKeypad1 = 321;  ///< kKeypad1 + i for the keypad digit i + 1 (i < 9)
inline constexpr int kKeypadSubtract = 333;
inline constexpr int kKeypadAdd = 334;
inline constexpr int kKeypadEnter = 335;
inline constexpr int kCount = 512;  ///< size of the key table (ImGui's KeysDown)
}  // namespace keys

/// Everything one frame needs from the platform.
struct InputState {
  int width = 1280;          ///< window size in screen coordinates (ImGui's DisplaySize)
  int height = 800;
  int framebufferWidth = 0;  ///< framebuffer size in pixels; 0 = same as the window size
  int framebufferHeight = 0;
  float deltaTime = 1.0f / 60.0f;  ///< seconds since the previous frame (> 0)
  float mouseX = -1e9f;      ///< mouse position in screen coordinates; far away = no mouse
  float mouseY = -1e9f;
  std::array<bool, 3> mouseDown{};  ///< left, right, middle
  float wheel = 0.0f;        ///< vertical wheel steps this frame (+ = away from the user)
  std::array<bool, keys::kCount> keysDown{};  ///< held keys, by GLFW key code
  bool ctrl = false;
  bool shift = false;
  bool alt = false;
  bool super = false;
  std::vector<unsigned> chars;  ///< Unicode characters typed this frame

  /// Sets the mouse position (screen coordinates).
  void mouse(float x, float y) {
    mouseX = x;
    mouseY = y;
  }
};

}  // namespace gui
