// EditorApp: the menu bar, the tools panel (tools, palette, snapping, background image), the
// views panel and the problems panel.
#include <algorithm>
#include <cmath>

#include "app/gui/editor_app.h"
#include "app/gui/presets.h"
#include "app/lab/views/view_common.h"
#include "app/gui/panel_flags.h"
#include "imgui.h"

namespace gui {

namespace {

ImVec4 toImVec4(const engine::Color& c) { return ImVec4(c.r, c.g, c.b, c.a); }

const char* kToolNames[kToolCount] = {"Select", "Wall", "Door", "Paint", "Landmark",
                                      "Start", "Goal", "Inspect", "Calibrate"};
const char* kToolKeys[kToolCount] = {"V", "W", "D", "P", "L", "S", "G", "I", "K"};

}  // namespace

void EditorApp::showPanel(SidePanel panel) {
  panel_ = panel;
  selectPanel_ = true;
}

void EditorApp::drawMenuBar() {
  if (!ImGui::BeginMainMenuBar()) return;
  const bool file = ImGui::BeginMenu("File");
  rememberItem("menu:File");
  if (file) {
    if (ImGui::MenuItem("New", "Ctrl+N")) guard(Pending::kNew);
    if (ImGui::MenuItem("Open…", "Ctrl+O")) guard(Pending::kOpen);
    if (ImGui::BeginMenu("Open recent", !recent_.paths().empty())) {
      for (const std::string& p : recent_.paths())
        if (ImGui::MenuItem(p.c_str())) guard(Pending::kOpenPath, p);
      ImGui::EndMenu();
    }
    if (ImGui::MenuItem("Save", "Ctrl+S")) save(false);
    if (ImGui::MenuItem("Save as…", "Ctrl+Shift+S")) save(true);
    ImGui::Separator();
    const bool import = ImGui::BeginMenu("Import");
    rememberItem("menu:Import");
    if (import) {
      float h = static_cast<float>(meshImport_.sliceHeight);
      if (ImGui::SliderFloat("slice height (m)", &h, 0.1f, 3.0f, "%.2f"))
        meshImport_.sliceHeight = static_cast<double>(h);
      bool zUp = meshImport_.up == engine::UpAxis::kZ;
      if (ImGui::Checkbox("model is Z-up", &zUp))
        meshImport_.up = zUp ? engine::UpAxis::kZ : engine::UpAxis::kY;
      if (ImGui::MenuItem("Mesh floor plan (slice)…")) browseImport("mesh");
      rememberItem("menu:Import mesh");
      if (ImGui::MenuItem("ROS map (YAML)…")) browseImport("ros");
      rememberItem("menu:Import ROS");
      ImGui::EndMenu();
    }
    const bool exp = ImGui::BeginMenu("Export");
    rememberItem("menu:Export");
    if (exp) {
      float h = static_cast<float>(meshExport_.wallHeight);
      if (ImGui::SliderFloat("wall height (m)", &h, 0.5f, 4.0f, "%.2f"))
        meshExport_.wallHeight = static_cast<double>(h);
      float t = static_cast<float>(meshExport_.wallThickness);
      if (ImGui::SliderFloat("wall thickness (m)", &t, 0.02f, 0.5f, "%.2f"))
        meshExport_.wallThickness = static_cast<double>(t);
      if (ImGui::MenuItem("3D model, glTF 2 (.gltf)…")) browseExport("gltf");
      rememberItem("menu:Export gltf");
      if (ImGui::MenuItem("3D model, binary glTF (.glb)…")) browseExport("glb");
      rememberItem("menu:Export glb");
      if (ImGui::MenuItem("3D model, Wavefront (.obj)…")) browseExport("obj");
      rememberItem("menu:Export obj");
      ImGui::Separator();
      if (ImGui::MenuItem("ROS map (YAML + PGM)…")) browseExport("ros");
      rememberItem("menu:Export ros");
      if (ImGui::MenuItem("SVG drawing…")) browseExport("svg");
      rememberItem("menu:Export svg");
      ImGui::EndMenu();
    }
    ImGui::Separator();
    if (ImGui::MenuItem("Background image…")) browseBackground();
    rememberItem("menu:Background");
    if (ImGui::MenuItem("Remove background image", nullptr, false, background_.loaded()))
      releaseBackground(background_);
    ImGui::Separator();
    if (ImGui::MenuItem("Screenshot", "F12")) requestScreenshot("");
    if (ImGui::MenuItem("Video of greedy episodes")) recordVideo();
    ImGui::Separator();
    if (ImGui::MenuItem("Quit")) requestQuit();
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Edit")) {
    std::string undo = "Undo " + doc_.history().undoLabel();
    std::string redo = "Redo " + doc_.history().redoLabel();
    if (ImGui::MenuItem(undo.c_str(), "Ctrl+Z", false, doc_.history().canUndo()) && doc_.undo())
      selection_.clear();
    if (ImGui::MenuItem(redo.c_str(), "Ctrl+Y", false, doc_.history().canRedo()) && doc_.redo())
      selection_.clear();
    ImGui::Separator();
    if (ImGui::MenuItem("Select all")) {
      selection_ = boxSelect(doc_.map(), Vec2::Constant(-1e12), Vec2::Constant(1e12));
      setTool(ToolKind::kSelect);
    }
    if (ImGui::MenuItem("Delete selection", "Del", false, !selection_.empty())) {
      Selection sel = selection_;
      doc_.edit("delete", [&](engine::Map& m) { return deleteSelection(m, sel); });
      selection_.clear();
    }
    ImGui::Separator();
    if (ImGui::MenuItem("Fit map to view", "Home")) fitPending_ = true;
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("View")) {
    ImGui::MenuItem("Map", nullptr, &views_.map);
    ImGui::MenuItem("Robot and trail", nullptr, &views_.robot);
    ImGui::MenuItem("Perception", nullptr, &views_.perception);
    ImGui::MenuItem("RLPR regions", nullptr, &views_.rlpr);
    ImGui::MenuItem("Q field", nullptr, &views_.q);
    ImGui::MenuItem("Decision states", nullptr, &views_.decision);
    ImGui::MenuItem("Legend", nullptr, &views_.legend);
    ImGui::MenuItem("Problem markers", nullptr, &showProblems_);
    ImGui::Separator();
    bool cmp = compare_;
    if (ImGui::MenuItem("Compare side by side", nullptr, &cmp)) setCompare(cmp);
    float s = imgui_.scale();
    if (ImGui::SliderFloat("UI scale", &s, 0.75f, 2.5f, "%.2f")) setUiScale(s);
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Train")) {
    bool running = snaps_[0].running;
    if (ImGui::MenuItem(running ? "Pause" : "Train", "F5")) {
      startLive();
      for (auto& t : trainers_)
        if (t) t->setRunning(!running);
    }
    if (ImGui::MenuItem("Single step")) {
      startLive();
      for (auto& t : trainers_)
        if (t) t->step(1);
    }
    if (ImGui::MenuItem("Reset", nullptr, false, trainers_[0] != nullptr))
      for (auto& t : trainers_)
        if (t) t->reset();
    if (ImGui::MenuItem("Stop the live view", nullptr, false, trainers_[0] != nullptr)) stopLive();
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Presets")) {
    for (const Preset& p : presets()) {
      if (ImGui::MenuItem(p.title.c_str())) guard(Pending::kPreset, p.name);
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", p.description.c_str());
    }
    ImGui::EndMenu();
  }
  ImGui::EndMainMenuBar();
}

void EditorApp::drawToolsPanel(const Vec2& pos, const Vec2& size) {
  ImGui::SetNextWindowPos(ImVec2(static_cast<float>(pos.x()), static_cast<float>(pos.y())));
  ImGui::SetNextWindowSize(ImVec2(static_cast<float>(size.x()), static_cast<float>(size.y())));
  ImGui::Begin("##tools", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                   ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoBringToFrontOnFocus |
                   kPanelFlags);
  ImGui::TextUnformatted("Tools");
  // Two columns of "Name  (K)" buttons; at large UI scales the key moves into a tooltip, and
  // one column is used if even the names do not fit.
  const float avail = ImGui::GetContentRegionAvail().x;
  const float pad = 2.0f * ImGui::GetStyle().FramePadding.x;
  float widestName = 0.0f;
  for (int k = 0; k < kToolCount; ++k)
    widestName = std::max(widestName, ImGui::CalcTextSize(kToolNames[k]).x + pad);
  const float half = 0.5f * (avail - ImGui::GetStyle().ItemSpacing.x);
  const int columns = widestName <= half ? 2 : 1;
  const float bw = columns == 2 ? half : avail;
  const float room = bw - 0.5f * pad;  // the label may use half the padding
  for (int k = 0; k < kToolCount; ++k) {
    bool active = static_cast<int>(toolKind_) == k;
    if (active) ImGui::PushStyleColor(ImGuiCol_Button, ImGui::GetStyleColorVec4(ImGuiCol_ButtonActive));
    std::string label = std::string(kToolNames[k]) + "  (" + kToolKeys[k] + ")";
    const bool key = ImGui::CalcTextSize(label.c_str()).x <= room;
    if (!key) label = kToolNames[k];
    if (ImGui::Button(label.c_str(), ImVec2(bw, 0))) setTool(static_cast<ToolKind>(k));
    if (!key && ImGui::IsItemHovered()) ImGui::SetTooltip("key %s", kToolKeys[k]);
    rememberItem(std::string("tool:") + kToolNames[k]);
    if (active) ImGui::PopStyleColor();
    if (columns == 2 && k % 2 == 0 && k + 1 < kToolCount) ImGui::SameLine();
  }
  Tool& tool = *tools_[static_cast<size_t>(toolKind_)];
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
  ImGui::TextWrapped("%s", tool.hint());
  ImGui::PopStyleColor();
  ToolContext ctx{doc_, selection_, cameras_[0], settings_, trainers_[0].get(), &background_, ""};
  tool.options(ctx);
  if (!ctx.status.empty()) toolStatus_ = ctx.status;

  ImGui::Separator();
  ImGui::TextUnformatted("Colour");
  const engine::Map& map = doc_.map();
  // Swatches share the panel's width (C + 1 of them, plain wall first).
  const float gap = ImGui::GetStyle().ItemSpacing.x;
  const float slots = static_cast<float>(map.palette.size() + 1);
  const float sw = std::min(ImGui::GetFrameHeight(),
                            (ImGui::GetContentRegionAvail().x - gap * (slots - 1.0f)) / slots);
  for (int c = 0; c <= static_cast<int>(map.palette.size()); ++c) {
    engine::Color col = lab::views::paletteColor(map.palette, c, style_.plainWall);
    ImGui::PushID(c);
    if (settings_.color == c) {
      ImVec2 p = ImGui::GetCursorScreenPos();
      ImGui::GetWindowDrawList()->AddRect(ImVec2(p.x - 2, p.y - 2), ImVec2(p.x + sw + 2, p.y + sw + 2),
                                          IM_COL32(20, 20, 20, 255), 2.0f, 0, 2.0f);
    }
    std::string tip = c == 0 ? "0: plain wall" : std::to_string(c) + ": landmark colour";
    if (ImGui::ColorButton(tip.c_str(), toImVec4(col), ImGuiColorEditFlags_NoAlpha, ImVec2(sw, sw)))
      settings_.color = c;
    rememberItem("colour:" + std::to_string(c));
    ImGui::PopID();
    if (c < static_cast<int>(map.palette.size())) ImGui::SameLine();
  }
  ImGui::Checkbox("new walls in this colour", &wallsColored_);
  settings_.wallColor = wallsColored_ ? settings_.color : 0;

  ImGui::Separator();
  ImGui::TextUnformatted("Snapping (hold Alt: off)");
  SnapConfig& snap = settings_.snap;
  ImGui::Checkbox("grid", &snap.grid);
  ImGui::SameLine();
  ImGui::Checkbox("15° steps", &snap.angle);
  ImGui::SameLine();
  ImGui::Checkbox("ends", &snap.endpoints);
  float step = static_cast<float>(snap.gridStep);
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 6.0f);
  if (ImGui::InputFloat("grid (m)", &step, 0.05f, 0.25f, "%.2f") && step > 0.0f)
    snap.gridStep = static_cast<double>(step);

  if (background_.loaded()) {
    ImGui::Separator();
    ImGui::TextUnformatted("Background image");
    ImGui::Checkbox("show", &background_.visible);
    ImGui::SliderFloat("opacity", &background_.opacity, 0.05f, 1.0f, "%.2f");
    float mpp = static_cast<float>(background_.metresPerPixel);
    if (ImGui::InputFloat("m / pixel", &mpp, 0.0f, 0.0f, "%.4f") && mpp > 0.0f)
      background_.metresPerPixel = static_cast<double>(mpp);
    float o[2] = {static_cast<float>(background_.origin.x()), static_cast<float>(background_.origin.y())};
    if (ImGui::DragFloat2("origin (m)", o, 0.05f))
      background_.origin = Vec2(static_cast<double>(o[0]), static_cast<double>(o[1]));
    if (ImGui::Button("Calibrate scale…")) setTool(ToolKind::kCalibrate);
  }

  ImGui::Separator();
  // "1 goal", "2 goals": counts with their nouns in the right number.
  auto count = [](size_t n, const char* one, const char* many) {
    return std::to_string(n) + " " + (n == 1 ? one : many);
  };
  ImGui::TextWrapped("%s · %s · %s · %s", count(map.walls.size(), "wall", "walls").c_str(),
                     count(map.landmarks.size(), "landmark", "landmarks").c_str(),
                     count(map.starts.size(), "start region", "start regions").c_str(),
                     count(map.goals.size(), "goal", "goals").c_str());
  if (!selection_.empty()) {
    ImGui::Text("%zu selected", selection_.size());
    ImGui::SameLine();
    if (ImGui::SmallButton("Delete")) {
      Selection sel = selection_;
      doc_.edit("delete", [&](engine::Map& m) { return deleteSelection(m, sel); });
      selection_.clear();
    }
  }
  ImGui::End();
}

void EditorApp::drawViewsPanel() {
  ImGui::TextUnformatted("Views on the map");
  ImGui::Checkbox("map", &views_.map);
  rememberItem("view:map");
  ImGui::Checkbox("robot and trail", &views_.robot);
  rememberItem("view:robot");
  ImGui::Checkbox("perception (rays, seen walls)", &views_.perception);
  rememberItem("view:perception");
  ImGui::Checkbox("RLPR regions", &views_.rlpr);
  rememberItem("view:rlpr");
  ImGui::Checkbox("Q field (max Q, greedy action)", &views_.q);
  rememberItem("view:q");
  ImGui::Checkbox("decision states (SITSA)", &views_.decision);
  rememberItem("view:decision");
  ImGui::Checkbox("legend", &views_.legend);
  ImGui::Checkbox("problem markers", &showProblems_);
  ImGui::Separator();
  ImGui::TextUnformatted("Q field sampling");
  ImGui::TextDisabled("cell %.2f m, %s", config_.live.field.cell,
                      config_.live.field.bestHeading ? "best of 12 headings" : "fixed heading");
  ImGui::Separator();
  ImGui::TextUnformatted("Lecture comfort");
  float s = imgui_.scale();
  if (ImGui::SliderFloat("UI scale", &s, 0.75f, 2.5f, "%.2f")) setUiScale(s);
  rememberItem("ui-scale");
  ImGui::TextDisabled("fonts, widgets and view line widths");
  bool cmp = compare_;
  if (ImGui::Checkbox("compare two representations", &cmp)) setCompare(cmp);
  rememberItem("compare");
}

void EditorApp::drawProblemsPanel() {
  if (problems_.empty()) {
    ImGui::TextColored(ImVec4(0.1f, 0.55f, 0.1f, 1.0f), "No problems: the map can be trained on.");
    return;
  }
  ImGui::TextWrapped("Click a problem to show it on the map.");
  for (size_t k = 0; k < problems_.size(); ++k) {
    const engine::MapProblem& p = problems_[k];
    ImVec4 c = p.severity == engine::Severity::kError ? ImVec4(0.85f, 0.15f, 0.12f, 1.0f)
                                                      : ImVec4(0.9f, 0.5f, 0.0f, 1.0f);
    ImGui::PushID(static_cast<int>(k));
    ImGui::TextColored(c, "%s", p.severity == engine::Severity::kError ? "●" : "▲");
    ImGui::SameLine();
    std::string text = engine::formatProblem(p);
    ImGui::PushTextWrapPos(0.0f);
    if (ImGui::Selectable(text.c_str(), focusProblem_ == static_cast<int>(k))) {
      focusProblem_ = static_cast<int>(k);
      if (p.hasLocation) cameras_[0].setCenter(p.location);
    }
    ImGui::PopTextWrapPos();
    rememberItem("problem:" + std::to_string(k));
    ImGui::PopID();
  }
}

}  // namespace gui
