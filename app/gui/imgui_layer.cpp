#include "app/gui/imgui_layer.h"

#include <algorithm>

#include "backends/imgui_impl_opengl3.h"
#include "engine/render/embedded.h"
#include "imgui.h"

namespace gui {

namespace {

// Latin-1, Greek (ψ, τ, ζ …), arrows and mathematical symbols (⊥, ≥, …), dashes and the
// ellipsis: what the views and panels write.
constexpr ImWchar kGlyphRanges[] = {0x0020, 0x00FF, 0x0370, 0x03FF, 0x2013, 0x2014, 0x2022, 0x2026,
                                    0x2190, 0x21FF, 0x2200, 0x22FF, 0x25A0, 0x25CF, 0};

}  // namespace

ImGuiLayer::ImGuiLayer(const ImGuiLayerConfig& config) : config_(config) {}

ImGuiLayer::~ImGuiLayer() {
  if (context_ == nullptr) return;
  ImGui::SetCurrentContext(context_);
  if (backend_) ImGui_ImplOpenGL3_Shutdown();
  ImGui::DestroyContext(context_);
}

bool ImGuiLayer::init(std::string& error) {
  IMGUI_CHECKVERSION();
  context_ = ImGui::CreateContext();
  ImGui::SetCurrentContext(context_);
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // layout is fixed by the editor, nothing to remember
  io.LogFilename = nullptr;
  io.BackendPlatformName = "rlpr-lab InputState";
  const int map[][2] = {
      {ImGuiKey_Tab, keys::kTab},         {ImGuiKey_LeftArrow, keys::kLeft},
      {ImGuiKey_RightArrow, keys::kRight}, {ImGuiKey_UpArrow, keys::kUp},
      {ImGuiKey_DownArrow, keys::kDown},   {ImGuiKey_PageUp, keys::kPageUp},
      {ImGuiKey_PageDown, keys::kPageDown}, {ImGuiKey_Home, keys::kHome},
      {ImGuiKey_End, keys::kEnd},          {ImGuiKey_Insert, keys::kInsert},
      {ImGuiKey_Delete, keys::kDelete},    {ImGuiKey_Backspace, keys::kBackspace},
      {ImGuiKey_Space, keys::kSpace},      {ImGuiKey_Enter, keys::kEnter},
      {ImGuiKey_Escape, keys::kEscape},    {ImGuiKey_KeyPadEnter, keys::kKeypadEnter},
      {ImGuiKey_A, keys::kA},              {ImGuiKey_C, keys::kC},
      {ImGuiKey_V, keys::kV},              {ImGuiKey_X, keys::kX},
      {ImGuiKey_Y, keys::kY},              {ImGuiKey_Z, keys::kZ},
  };
  for (const auto& m : map) io.KeyMap[m[0]] = m[1];
  // The atlas first: the backend makes its texture with the other objects on the first frame.
  rebuildFonts();
  if (!ImGui_ImplOpenGL3_Init("#version 330 core")) {
    error = "ImGui: the OpenGL 3 backend could not initialise (needs a GL 3.3 core context)";
    return false;
  }
  backend_ = true;
  return true;
}

void ImGuiLayer::setScale(float scale) { scale_ = std::clamp(scale, 0.5f, 4.0f); }

void ImGuiLayer::setTheme(UiTheme theme) {
  if (theme == config_.theme) return;
  config_.theme = theme;
  styleDue_ = true;
}

namespace {

// The lecture theme: black text on white, black edges two pixels wide, buttons and headers in
// a saturated blue light enough for black text; nothing translucent (projectors wash out
// pale tints and thin lines).
void lectureColors(ImGuiStyle& style) {
  ImGui::StyleColorsLight(&style);
  ImVec4* c = style.Colors;
  const ImVec4 black(0.0f, 0.0f, 0.0f, 1.0f), white(1.0f, 1.0f, 1.0f, 1.0f);
  c[ImGuiCol_Text] = black;
  c[ImGuiCol_TextDisabled] = ImVec4(0.22f, 0.22f, 0.22f, 1.0f);
  c[ImGuiCol_WindowBg] = white;
  c[ImGuiCol_ChildBg] = white;
  c[ImGuiCol_PopupBg] = white;
  c[ImGuiCol_MenuBarBg] = ImVec4(0.9f, 0.9f, 0.9f, 1.0f);
  c[ImGuiCol_Border] = black;
  c[ImGuiCol_Separator] = black;
  c[ImGuiCol_FrameBg] = white;
  c[ImGuiCol_FrameBgHovered] = ImVec4(0.85f, 0.9f, 1.0f, 1.0f);
  c[ImGuiCol_FrameBgActive] = ImVec4(0.75f, 0.84f, 1.0f, 1.0f);
  c[ImGuiCol_Button] = ImVec4(0.72f, 0.82f, 1.0f, 1.0f);
  c[ImGuiCol_ButtonHovered] = ImVec4(0.58f, 0.73f, 1.0f, 1.0f);
  c[ImGuiCol_ButtonActive] = ImVec4(0.45f, 0.63f, 1.0f, 1.0f);
  c[ImGuiCol_Header] = c[ImGuiCol_Button];
  c[ImGuiCol_HeaderHovered] = c[ImGuiCol_ButtonHovered];
  c[ImGuiCol_HeaderActive] = c[ImGuiCol_ButtonActive];
  c[ImGuiCol_Tab] = ImVec4(0.85f, 0.85f, 0.85f, 1.0f);
  c[ImGuiCol_TabActive] = c[ImGuiCol_Button];
  c[ImGuiCol_TabHovered] = c[ImGuiCol_ButtonHovered];
  c[ImGuiCol_CheckMark] = black;
  c[ImGuiCol_SliderGrab] = black;
  c[ImGuiCol_PlotHistogram] = ImVec4(0.0f, 0.3f, 0.8f, 1.0f);
}

}  // namespace

void ImGuiLayer::applyStyle() {
  // Sizes: start from the default style every time so scaling does not compound.
  ImGuiStyle style;
  switch (config_.theme) {
    case UiTheme::kDark:
      ImGui::StyleColorsDark(&style);
      break;
    case UiTheme::kLight:
      ImGui::StyleColorsLight(&style);
      break;
    case UiTheme::kLecture:
      lectureColors(style);
      break;
  }
  style.WindowRounding = 3.0f;
  style.FrameRounding = 3.0f;
  style.WindowBorderSize = 1.0f;
  // Text fields and check boxes need an edge: in the light theme their white frames vanish
  // in the white dialogs. Dialogs are opaque (the map is copied under ImGui, not dimmed).
  style.FrameBorderSize = 1.0f;
  style.Colors[ImGuiCol_PopupBg].w = 1.0f;
  if (config_.theme == UiTheme::kLecture) {
    style.WindowBorderSize = 2.0f;
    style.FrameBorderSize = 2.0f;
  }
  style.ScaleAllSizes(scale_);
  ImGui::GetStyle() = style;
  styleDue_ = false;
}

void ImGuiLayer::rebuildFonts() {
  ImGuiIO& io = ImGui::GetIO();
  io.Fonts->Clear();
  const float px = config_.fontPx * scale_;
  ImFontConfig cfg;
  cfg.FontDataOwnedByAtlas = false;  // the embedded bytes live in the binary
  cfg.OversampleH = 2;
  auto add = [&](const char* name) -> ImFont* {
    const engine::embedded::File* f = engine::embedded::find(engine::embedded::fonts(), name);
    if (f == nullptr) return nullptr;
    return io.Fonts->AddFontFromMemoryTTF(const_cast<unsigned char*>(f->data),
                                          static_cast<int>(f->size), px, &cfg, kGlyphRanges);
  };
  ImFont* regular = add("assets/fonts/DejaVuSans.ttf");
  if (regular == nullptr) io.Fonts->AddFontDefault();
  bold_ = add("assets/fonts/DejaVuSans-Bold.ttf");
  io.FontDefault = regular;
  if (backend_) {
    ImGui_ImplOpenGL3_DestroyFontsTexture();
    ImGui_ImplOpenGL3_CreateFontsTexture();
  }
  applyStyle();
  builtScale_ = scale_;
}

void ImGuiLayer::newFrame(const InputState& in) {
  ImGui::SetCurrentContext(context_);
  if (builtScale_ != scale_)
    rebuildFonts();
  else if (styleDue_)
    applyStyle();
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(static_cast<float>(std::max(1, in.width)),
                          static_cast<float>(std::max(1, in.height)));
  int fbw = in.framebufferWidth > 0 ? in.framebufferWidth : in.width;
  int fbh = in.framebufferHeight > 0 ? in.framebufferHeight : in.height;
  io.DisplayFramebufferScale = ImVec2(static_cast<float>(fbw) / io.DisplaySize.x,
                                      static_cast<float>(fbh) / io.DisplaySize.y);
  io.DeltaTime = in.deltaTime > 0.0f ? in.deltaTime : 1.0f / 60.0f;
  io.MousePos = ImVec2(in.mouseX, in.mouseY);
  for (int b = 0; b < 3; ++b) io.MouseDown[b] = in.mouseDown[static_cast<size_t>(b)];
  io.MouseWheel = in.wheel;
  for (int k = 0; k < keys::kCount; ++k) io.KeysDown[k] = in.keysDown[static_cast<size_t>(k)];
  io.KeyCtrl = in.ctrl;
  io.KeyShift = in.shift;
  io.KeyAlt = in.alt;
  io.KeySuper = in.super;
  for (unsigned c : in.chars) io.AddInputCharacter(c);
  ImGui_ImplOpenGL3_NewFrame();
  ImGui::NewFrame();
}

void ImGuiLayer::render() {
  ImGui::SetCurrentContext(context_);
  ImGui::Render();
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

}  // namespace gui
