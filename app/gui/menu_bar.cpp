// The menu bar.
#include "app/gui/map_files.h"
#include "app/gui/panels.h"
#include "app/gui/presets.h"
#include "imgui.h"

namespace gui {

namespace {

// A slider over a length in metres (ImGui's sliders take floats), two decimals.
void sliderMetres(const char* label, double& value, float lo, float hi) {
  float v = static_cast<float>(value);
  if (ImGui::SliderFloat(label, &v, lo, hi, "%.2f")) value = static_cast<double>(v);
}

}  // namespace

void MenuBar::draw(PanelContext& ctx) {
  if (!ImGui::BeginMainMenuBar()) return;
  fileMenu(ctx);
  editMenu(ctx);
  viewMenu(ctx);
  trainMenu(ctx);
  presetsMenu(ctx);
  ImGui::EndMainMenuBar();
}

void MenuBar::fileMenu(PanelContext& ctx) {
  const bool open = ImGui::BeginMenu("File");
  ctx.items.remember("menu:File");
  if (!open) return;
  MapFiles& files = ctx.files;
  if (ImGui::MenuItem("New", "Ctrl+N")) files.guard(Pending::kNew);
  if (ImGui::MenuItem("Open…", "Ctrl+O")) files.guard(Pending::kOpen);
  if (ImGui::BeginMenu("Open recent", !files.recent().paths().empty())) {
    for (const std::string& p : files.recent().paths())
      if (ImGui::MenuItem(p.c_str())) files.guard(Pending::kOpenPath, p);
    ImGui::EndMenu();
  }
  if (ImGui::MenuItem("Save", "Ctrl+S")) files.save(false);
  if (ImGui::MenuItem("Save as…", "Ctrl+Shift+S")) files.save(true);
  ImGui::Separator();
  importMenu(ctx);
  exportMenu(ctx);
  ImGui::Separator();
  if (ImGui::MenuItem("Background image…")) files.browseBackground();
  ctx.items.remember("menu:Background");
  if (ImGui::MenuItem("Remove background image", nullptr, false, ctx.background.loaded()))
    releaseBackground(ctx.background);
  ImGui::Separator();
  if (ImGui::MenuItem("Screenshot", "F12")) ctx.editor.requestScreenshot("");
  if (ImGui::MenuItem("Video of greedy episodes")) ctx.editor.recordVideo();
  ImGui::Separator();
  if (ImGui::MenuItem("Quit")) ctx.editor.requestQuit();
  ImGui::EndMenu();
}

void MenuBar::importMenu(PanelContext& ctx) {
  const bool open = ImGui::BeginMenu("Import");
  ctx.items.remember("menu:Import");
  if (!open) return;
  engine::MeshImportOptions& o = ctx.files.meshImport();
  sliderMetres("slice height (m)", o.sliceHeight, 0.1f, 3.0f);
  bool zUp = o.up == engine::UpAxis::kZ;
  if (ImGui::Checkbox("model is Z-up", &zUp)) o.up = zUp ? engine::UpAxis::kZ : engine::UpAxis::kY;
  if (ImGui::MenuItem("Mesh floor plan (slice)…")) ctx.files.browseImport("mesh");
  ctx.items.remember("menu:Import mesh");
  ImGui::Separator();
  // A robot's map is cleaned (gaps, laser rays, clutter: docs/buildings.md); a clean drawing
  // keeps the centre lines of its occupied cells.
  engine::BuildingImportOptions& b = ctx.files.buildingImport();
  sliderMetres("tolerance (m)", b.tolerance, 0.0f, 0.5f);
  sliderMetres("clutter up to (m)", b.maxClutterSize, 0.0f, 3.0f);
  sliderMetres("robot radius (m)", b.robotRadius, 0.05f, 1.0f);
  if (ImGui::MenuItem("ROS map, robot's (cleaned)…")) ctx.files.browseImport("ros");
  ctx.items.remember("menu:Import ROS");
  if (ImGui::MenuItem("ROS map, drawing (centre lines)…")) ctx.files.browseImport("ros-centre");
  ctx.items.remember("menu:Import ROS centre");
  ImGui::EndMenu();
}

void MenuBar::exportMenu(PanelContext& ctx) {
  const bool open = ImGui::BeginMenu("Export");
  ctx.items.remember("menu:Export");
  if (!open) return;
  engine::MeshExportOptions& o = ctx.files.meshExport();
  sliderMetres("wall height (m)", o.wallHeight, 0.5f, 4.0f);
  sliderMetres("wall thickness (m)", o.wallThickness, 0.02f, 0.5f);
  // Menu text and export kind (the item is remembered as "menu:Export <kind>").
  const char* items[][2] = {{"3D model, glTF 2 (.gltf)…", "gltf"},
                            {"3D model, binary glTF (.glb)…", "glb"},
                            {"3D model, Wavefront (.obj)…", "obj"},
                            {nullptr, nullptr},
                            {"ROS map (YAML + PGM)…", "ros"},
                            {"SVG drawing…", "svg"}};
  for (const auto& item : items) {
    if (item[0] == nullptr) {
      ImGui::Separator();
      continue;
    }
    if (ImGui::MenuItem(item[0])) ctx.files.browseExport(item[1]);
    ctx.items.remember(std::string("menu:Export ") + item[1]);
  }
  ImGui::EndMenu();
}

void MenuBar::editMenu(PanelContext& ctx) {
  if (!ImGui::BeginMenu("Edit")) return;
  Document& doc = ctx.doc;
  const std::string undo = "Undo " + doc.history().undoLabel();
  const std::string redo = "Redo " + doc.history().redoLabel();
  if (ImGui::MenuItem(undo.c_str(), "Ctrl+Z", false, doc.history().canUndo()) && doc.undo())
    ctx.selection.clear();
  if (ImGui::MenuItem(redo.c_str(), "Ctrl+Y", false, doc.history().canRedo()) && doc.redo())
    ctx.selection.clear();
  ImGui::Separator();
  if (ImGui::MenuItem("Select all")) {
    ctx.selection = boxSelect(doc.map(), Vec2::Constant(-1e12), Vec2::Constant(1e12));
    ctx.editor.setTool(ToolKind::kSelect);
  }
  if (ImGui::MenuItem("Delete selection", "Del", false, !ctx.selection.empty()))
    deleteSelected(doc, ctx.selection);
  ImGui::Separator();
  if (ImGui::MenuItem("Fit map to view", "Home")) ctx.editor.fitMap();
  ImGui::EndMenu();
}

void MenuBar::viewMenu(PanelContext& ctx) {
  if (!ImGui::BeginMenu("View")) return;
  lab::views::ViewSet& v = ctx.views;
  ImGui::MenuItem("Map", nullptr, &v.map);
  ImGui::MenuItem("Robot and trail", nullptr, &v.robot);
  ImGui::MenuItem("Perception", nullptr, &v.perception);
  ImGui::MenuItem("RLPR regions", nullptr, &v.rlpr);
  ImGui::MenuItem("Q field", nullptr, &v.q);
  ImGui::MenuItem("Decision states", nullptr, &v.decision);
  ImGui::MenuItem("Legend", nullptr, &v.legend);
  ImGui::MenuItem("Problem markers", nullptr, &ctx.showProblems);
  ImGui::Separator();
  bool compare = ctx.live.comparing();
  if (ImGui::MenuItem("Compare side by side", nullptr, &compare)) ctx.editor.setCompare(compare);
  float s = ctx.editor.uiScale();
  if (ImGui::SliderFloat("UI scale", &s, 0.75f, 2.5f, "%.2f")) ctx.editor.setUiScale(s);
  ImGui::Separator();
  if (ImGui::MenuItem("Lecture mode (Esc leaves)")) ctx.editor.setLecture(true);
  ctx.items.remember("menu:Lecture mode");
  ImGui::EndMenu();
}

void MenuBar::trainMenu(PanelContext& ctx) {
  if (!ImGui::BeginMenu("Train")) return;
  LiveRuns& live = ctx.live;
  const bool running = live.running();
  if (ImGui::MenuItem(running ? "Pause" : "Train", "F5")) {
    ctx.editor.startLive();
    live.setRunning(!running);
  }
  if (ImGui::MenuItem("Single step")) {
    ctx.editor.startLive();
    live.step(1);
  }
  if (ImGui::MenuItem("Reset", nullptr, false, live.active())) live.reset();
  if (ImGui::MenuItem("Stop the live view", nullptr, false, live.active())) ctx.editor.stopLive();
  ImGui::EndMenu();
}

void MenuBar::presetsMenu(PanelContext& ctx) {
  if (!ImGui::BeginMenu("Presets")) return;
  for (const Preset& p : presets()) {
    if (ImGui::MenuItem(p.title.c_str())) ctx.files.guard(Pending::kPreset, p.name);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", p.description.c_str());
  }
  ImGui::EndMenu();
}

}  // namespace gui
