// EditorApp: the frame, the layout, keyboard shortcuts, the status bar and the alerts.
#include "app/gui/editor_app.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "app/gui/panel_flags.h"
#include "app/gui/tool_common.h"
#include "app/lab/data_dir.h"
#include "imgui.h"

namespace gui {

namespace {

// The folder whose maps Save never overwrites: the configured one, else the installed data.
std::string readOnlyFolder(const EditorConfig& config) {
  if (!config.readOnlyDir.empty()) return config.readOnlyDir;
  const lab::DataDir& d = lab::dataDir();
  return d.source == "installed" ? d.path : "";
}

}  // namespace

EditorApp::EditorApp(const EditorConfig& config)
    : config_(config),
      imgui_(config.imgui),
      live_(config.training, {config.compareRepr, config.compareMethod}, config.speed, config.live),
      files_(doc_, selection_, background_,
             config.configDir.empty() ? defaultConfigDir() : config.configDir,
             {.notify = [this](const std::string& text) { notify(text); },
              .mapReplaced = [this] { panes_[0].requestFit(); },
              .preset =
                  [this](const std::string& name) {
                    std::string error;
                    if (!applyPreset(name, error)) alert(error);
                  }},
             config.autosave, readOnlyFolder(config)),
      panes_{MapPane(config.viewport), MapPane(config.viewport)},
      livePanel_(config.plots),
      lecturePanel_([&config] {
        LivePlotsConfig c = config.plots;
        c.curves = 1;  // the success curve alone, tall, its text as large as the width allows
        c.aspect = 0.9f;
        c.textScale = 1.0f;
        return c;
      }()) {
  for (int k = 0; k < kToolCount; ++k)
    tools_[static_cast<size_t>(k)] = makeTool(static_cast<ToolKind>(k));
}

EditorApp::~EditorApp() { live_.stop(); }

bool EditorApp::init(std::string& error) {
  imgui_.setScale(config_.uiScale);
  if (!imgui_.init(error)) return false;
  for (MapPane& p : panes_)
    if (!p.init(error)) return false;
  if (!livePanel_.init(error) || !lecturePanel_.init(error)) return false;
  if (config_.lecture) setLecture(true);
  openConfigured();
  return true;
}

void EditorApp::openConfigured() {
  std::string error;
  if (!files_.loadRecent(error)) notify(error);
  // What cannot start says why in the window, until dismissed.
  if (!config_.mapPath.empty() && !files_.open(config_.mapPath, error))
    alert("cannot open the map: " + error);
  if (!config_.preset.empty() && !applyPreset(config_.preset, error)) alert(error);
  files_.offerRecovery();
  const char* panels[] = {"live", "observation", "problems", "views"};
  for (int k = 0; k < 4; ++k)
    if (config_.panel == panels[k]) showPanel(static_cast<SidePanel>(k));
  if (config_.train && grid_.active()) {
    grid_.setPlaying(true);  // a grid world preset: --train plays it
  } else if (config_.train) {
    startLive();
    live_.setRunning(true);
  }
}

std::string EditorApp::title() const {
  return "rlpr-lab — " + doc_.displayName() + (doc_.dirty() ? " *" : "");
}

ToolContext EditorApp::toolContext() {
  return ToolContext{doc_,         selection_, panes_[0].camera(), settings_, live_.run(0).trainer(),
                     &background_, ""};
}

void EditorApp::setTool(ToolKind kind) {
  if (kind == toolKind_) return;
  ToolContext ctx = toolContext();
  tools_[static_cast<size_t>(toolKind_)]->cancel(ctx);
  toolKind_ = kind;
}

void EditorApp::toolOptions() {
  ToolContext ctx = toolContext();
  tools_[static_cast<size_t>(toolKind_)]->options(ctx);
  if (!ctx.status.empty()) toolStatus_ = ctx.status;
}

Vec2 EditorApp::worldToWindow(const Vec2& world, int viewport) const {
  return panes_[static_cast<size_t>(std::clamp(viewport, 0, 1))].worldToWindow(world);
}

void EditorApp::notify(const std::string& text) {
  notice_ = text;
  noticeTime_ = time_;
}

void EditorApp::alert(const std::string& text) {
  notify(text);
  if (std::find(alerts_.begin(), alerts_.end(), text) == alerts_.end()) alerts_.push_back(text);
}

void EditorApp::setUiScale(float scale) {
  imgui_.setScale(scale);
  style_.scale = imgui_.scale();
}

void EditorApp::setLecture(bool on) {
  if (on == lecture_) return;
  lecture_ = on;
  // Scale and theme live in the ImGui layer; lecture mode swaps them and gives them back.
  if (on) {
    scaleBeforeLecture_ = imgui_.scale();
    setUiScale(config_.lectureMode.uiScale);
    imgui_.setTheme(UiTheme::kLecture);
  } else {
    setUiScale(scaleBeforeLecture_);
    imgui_.setTheme(config_.imgui.theme);
  }
  panes_[0].requestFit();
}

void EditorApp::requestScreenshot(const std::string& path) {
  screenshotPath_ = path;
  screenshotPending_ = true;
}

void EditorApp::showPanel(SidePanel panel) {
  panel_ = panel;
  selectPanel_ = true;
}

PanelContext EditorApp::panelContext() {
  return PanelContext{doc_,   selection_,  settings_,   views_, showProblems_, problems_,
                      live_,  files_,      background_, style_, config_.live,  *this,
                      items_, pixelScale_, time_,       &grid_};
}

void EditorApp::frame(const InputState& in) {
  target_ = engine::RenderTarget::bound(
      in.framebufferWidth > 0 ? in.framebufferWidth : std::max(1, in.width),
      in.framebufferHeight > 0 ? in.framebufferHeight : std::max(1, in.height));
  pixelScale_ = static_cast<float>(target_.width()) / static_cast<float>(std::max(1, in.width));
  time_ += static_cast<double>(in.deltaTime > 0.0f ? in.deltaTime : 1.0f / 60.0f);
  style_.scale = imgui_.scale();

  imgui_.newFrame(in);
  items_.clear();
  live_.poll([this](const LiveEvent& e) {
    if (!e.notice.empty()) notify(e.notice);
    if (!e.failure.empty()) alert(e.failure);
  });
  live_.sync(doc_, views_.q || views_.decision);
  live_.tick(time_);
  files_.tick(time_);
  syncGrid();
  problems_.update(doc_, selection_);
  shortcuts(in);
  if (lecture_)
    lectureLayout();
  else
    layout();

  // Into the framebuffer the caller had bound: the panels' background colour as a clear (the
  // fixed panels draw none: a clear costs almost nothing, blended quads cost fill rate on
  // llvmpipe), the map pictures and the plots copied in, ImGui on top.
  const ImVec4 bg = ImGui::GetStyle().Colors[ImGuiCol_WindowBg];
  target_.clear(engine::Color{bg.x, bg.y, bg.z, 1.0f});
  for (size_t i = 0; i < (live_.sideBySide() ? 2u : 1u); ++i) panes_[i].blit(target_);
  (lecture_ ? lecturePanel_.blit(target_) : livePanel_.blit(target_));
  imgui_.render();
  if (screenshotPending_) takeScreenshot();
}

void EditorApp::syncGrid() {
  // An edited map is read as a grid world again (it may no longer be one: then it says why).
  if (!grid_.active()) return;
  if (!doc_.previewing() && doc_.revision() != gridRevision_) {
    gridRevision_ = doc_.revision();
    std::string error;
    if (!grid_.start(doc_.map(), doc_.displayName(), grid_.algo(), error))
      alert("the grid world cannot start: " + error);
  }
  grid_.tick(time_);
}

void EditorApp::layout() {
  PanelContext ctx = panelContext();
  menu_.draw(ctx);
  const ImGuiIO& io = ImGui::GetIO();
  const float scale = imgui_.scale();
  const float top = ImGui::GetFrameHeight();
  const float status = ImGui::GetFrameHeight() + 6.0f * scale;
  const float left = std::min(232.0f * scale, io.DisplaySize.x * 0.25f);
  const float right = std::min(350.0f * scale, io.DisplaySize.x * 0.33f);
  const float h = std::max(1.0f, io.DisplaySize.y - top - status);
  toolsPanel_.draw(ctx, Vec2(0, top), Vec2(left, h));
  drawSidePanel(Vec2(io.DisplaySize.x - right, top), Vec2(right, h));
  drawPanes(Vec2(left, top), Vec2(io.DisplaySize.x - left - right, h));
  drawAlerts(Vec2(left, top), Vec2(io.DisplaySize.x - left - right, h));
  drawStatusBar(Vec2(0, io.DisplaySize.y - status), Vec2(io.DisplaySize.x, status));
  files_.draw(items_);
}

void EditorApp::lectureLayout() {
  // The map and one panel, the keys along the bottom: no menus, no tools.
  PanelContext ctx = panelContext();
  const ImGuiIO& io = ImGui::GetIO();
  const float bar = ImGui::GetFrameHeight() + 6.0f * imgui_.scale();
  const float right = std::floor(io.DisplaySize.x * config_.lectureMode.panelShare);
  const float h = std::max(1.0f, io.DisplaySize.y - bar);
  ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x - right, 0.0f));
  ImGui::SetNextWindowSize(ImVec2(right, h));
  ImGui::Begin("##lecture", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove |
                   ImGuiWindowFlags_NoBringToFrontOnFocus | kPanelFlags);
  lecturePanel_.draw(ctx, presetTitle_, imgui_.bold());
  ImGui::End();
  drawPanes(Vec2(0, 0), Vec2(io.DisplaySize.x - right, h));
  drawAlerts(Vec2(0, 0), Vec2(io.DisplaySize.x - right, h));
  ImGui::SetNextWindowPos(ImVec2(0.0f, io.DisplaySize.y - bar));
  ImGui::SetNextWindowSize(ImVec2(io.DisplaySize.x, bar));
  ImGui::Begin("##keys", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove |
                   ImGuiWindowFlags_NoBringToFrontOnFocus | kPanelFlags);
  // The keys always; a notice after them while it is new.
  ImGui::TextUnformatted(lectureKeyHelp());
  if (time_ - noticeTime_ < config_.noticeSeconds && !notice_.empty()) {
    ImGui::SameLine(0.0f, 2.0f * ImGui::GetFontSize());
    ImGui::TextColored(ImVec4(0.6f, 0.0f, 0.0f, 1.0f), "%s", notice_.c_str());
  }
  ImGui::End();
  files_.draw(items_);
}

void EditorApp::drawSidePanel(const Vec2& pos, const Vec2& size) {
  ImGui::SetNextWindowPos(ImVec2(static_cast<float>(pos.x()), static_cast<float>(pos.y())));
  ImGui::SetNextWindowSize(ImVec2(static_cast<float>(size.x()), static_cast<float>(size.y())));
  ImGui::Begin("##side", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                   ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoBringToFrontOnFocus |
                   kPanelFlags);
  if (ImGui::BeginTabBar("side")) {
    PanelContext ctx = panelContext();
    auto tab = [&](const char* name, SidePanel p, auto& panel) {
      ImGuiTabItemFlags flags = 0;
      if (selectPanel_ && panel_ == p) flags |= ImGuiTabItemFlags_SetSelected;
      if (ImGui::BeginTabItem(name, nullptr, flags)) {
        if (!selectPanel_) panel_ = p;
        panel.draw(ctx);
        ImGui::EndTabItem();
      }
    };
    tab("Live", SidePanel::kLive, livePanel_);
    tab("Observation", SidePanel::kObservation, observationPanel_);
    const std::string problems =
        "Problems (" + std::to_string(problems_.problems.size()) + ")###Problems";
    tab(problems.c_str(), SidePanel::kProblems, problemsPanel_);
    tab("Views", SidePanel::kViews, viewsPanel_);
    selectPanel_ = false;
    ImGui::EndTabBar();
  }
  ImGui::End();
}

void EditorApp::shortcuts(const InputState& in) {
  const ImGuiIO& io = ImGui::GetIO();
  if (lecture_) {
    PanelContext ctx = panelContext();
    lectureKeys(ctx, in.chars);
    return;
  }
  if (io.WantTextInput || files_.modal()) return;
  auto pressed = [](int key) { return ImGui::IsKeyPressed(key, false); };
  if (io.KeyCtrl) {
    if (pressed(keys::kZ) && (io.KeyShift ? doc_.redo() : doc_.undo())) selection_.clear();
    if (pressed(keys::kY) && doc_.redo()) selection_.clear();
    if (pressed(keys::kS)) files_.save(io.KeyShift);
    if (pressed(keys::kO)) files_.guard(Pending::kOpen);
    if (pressed(keys::kN)) files_.guard(Pending::kNew);
    return;
  }
  if (pressed(keys::kF12)) requestScreenshot("");
  if (pressed(keys::kHome)) fitMap();
  if (pressed(keys::kF5)) {
    startLive();
    live_.setRunning(!live_.running());
  }
  if (!tools_[static_cast<size_t>(toolKind_)]->busy() && !io.KeyAlt)
    for (int k = 0; k < kToolCount; ++k)
      if (pressed(toolKey(static_cast<ToolKind>(k)))) setTool(static_cast<ToolKind>(k));
  driveKeys();
}

void EditorApp::driveKeys() {
  // Driving by hand: up = forward, left / right = the turn actions (key repeat allowed).
  const int drive[3] = {keys::kUp, keys::kLeft, keys::kRight};
  for (int a = 0; a < 3; ++a)
    if (ImGui::IsKeyPressed(drive[a], true)) {
      startLive();
      live_.drive(a);
    }
}

void EditorApp::drawStatusBar(const Vec2& pos, const Vec2& size) {
  ImGui::SetNextWindowPos(ImVec2(static_cast<float>(pos.x()), static_cast<float>(pos.y())));
  ImGui::SetNextWindowSize(ImVec2(static_cast<float>(size.x()), static_cast<float>(size.y())));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(8.0f, 3.0f));
  ImGui::Begin("##status", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove |
                   ImGuiWindowFlags_NoBringToFrontOnFocus | kPanelFlags);
  const Tool& tool = activeTool();
  ImGui::Text("%s", tool.name());
  ImGui::SameLine();
  ImGui::TextDisabled("|");
  ImGui::SameLine();
  if (hoverValid_) {
    ImGui::Text("x %.2f  y %.2f m", hoverWorld_.x(), hoverWorld_.y());
    ImGui::SameLine();
    ImGui::TextDisabled("|");
    ImGui::SameLine();
  }
  if (time_ - noticeTime_ < config_.noticeSeconds && !notice_.empty())
    ImGui::TextColored(ImVec4(0.75f, 0.22f, 0.0f, 1.0f), "%s", notice_.c_str());
  else
    ImGui::TextUnformatted(toolStatus_.empty() ? tool.hint() : toolStatus_.c_str());
  ImGui::End();
  ImGui::PopStyleVar();
}

void EditorApp::drawAlerts(const Vec2& pos, const Vec2& size) {
  // Over the top of the map, below the run's caption: red boxes that stay until dismissed.
  if (alerts_.empty()) return;
  const float em = ImGui::GetFontSize();
  const float caption = live_.active() ? ImGui::GetTextLineHeightWithSpacing() + 8.0f : 0.0f;
  // Left of the legends, which may take 40 % of the width.
  const float width = std::min(0.6f * static_cast<float>(size.x()) - 16.0f, 40.0f * em);
  ImGui::SetNextWindowPos(ImVec2(static_cast<float>(pos.x()) + 8.0f,
                                 static_cast<float>(pos.y()) + 8.0f + caption));
  ImGui::SetNextWindowSize(ImVec2(std::max(width, 8.0f * em), 0.0f));
  ImGui::PushStyleColor(ImGuiCol_WindowBg, ImVec4(0.99f, 0.91f, 0.89f, 1.0f));
  ImGui::PushStyleColor(ImGuiCol_Border, ImVec4(0.8f, 0.1f, 0.1f, 1.0f));
  ImGui::Begin("##alerts", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove |
                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing);
  for (size_t k = 0; k < alerts_.size(); ++k) {
    ImGui::PushID(static_cast<int>(k));
    if (k > 0) ImGui::Separator();
    const std::string name = "alert:" + std::to_string(k);
    const float button = ImGui::CalcTextSize("Dismiss").x + 2.0f * ImGui::GetStyle().FramePadding.x;
    ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + ImGui::GetContentRegionAvail().x - button - em);
    ImGui::TextColored(ImVec4(0.6f, 0.0f, 0.0f, 1.0f), "%s", alerts_[k].c_str());
    ImGui::PopTextWrapPos();
    items_.remember(name);
    ImGui::SameLine(ImGui::GetWindowContentRegionMax().x - button);
    const bool dismiss = ImGui::Button("Dismiss");
    items_.remember(name + ":dismiss");
    ImGui::PopID();
    if (dismiss) {
      alerts_.erase(alerts_.begin() + static_cast<std::ptrdiff_t>(k));
      break;
    }
  }
  ImGui::End();
  ImGui::PopStyleColor(2);
}

}  // namespace gui
