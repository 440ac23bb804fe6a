#include "app/gui/map_files.h"

#include <filesystem>
#include <utility>

#include "app/gui/input_state.h"
#include "app/gui/panel_context.h"
#include "app/lab/data_dir.h"
#include "engine/map/map_io.h"
#include "engine/map/ros_map.h"
#include "engine/map/svg_export.h"
#include "imgui.h"

namespace gui {

namespace fs = std::filesystem;

namespace {

// The folder of a path ("" = the current folder).
std::string folderOf(const std::string& path) {
  if (path.empty()) return "";
  fs::path p = fs::path(path).parent_path();
  return p.empty() ? "" : p.string();
}

// `path` with `ext` appended unless it already ends with it.
std::string withExtension(const std::string& path, const std::string& ext) {
  return matchesExtension(path, {ext}) ? path : path + ext;
}

}  // namespace

MapFiles::MapFiles(Document& doc, Selection& selection, BackgroundImage& background,
                   const std::string& configDir, MapFilesEvents events,
                   const AutosaveConfig& autosave, const std::string& readOnlyDir)
    : doc_(doc),
      selection_(selection),
      background_(background),
      events_(std::move(events)),
      recent_(configDir),
      autosave_(configDir, autosave),
      readOnlyDir_(readOnlyDir) {}

bool MapFiles::readOnly(const std::string& path) const {
  return lab::isInsideFolder(path, readOnlyDir_);
}

bool MapFiles::open(const std::string& path, std::string& error) {
  // Maps being edited may lack a goal: checkMap reports that in the Problems panel instead.
  std::optional<engine::Map> map = engine::loadMap(path, error, {.requireGoal = false});
  if (!map) return false;
  doc_.reset(*map, path);
  selection_.clear();
  events_.mapReplaced();
  addRecent(path);
  events_.notify("opened " + path);
  offerRecoveryOf(path);
  return true;
}

void MapFiles::offerRecovery() {
  if (!recover_ && !doc_.dirty()) offerRecoveryOf("");
}

bool MapFiles::offerRecoveryOf(const std::string& path) {
  std::string error;
  recover_ = autosave_.find(path, doc_.map(), error);
  if (!error.empty()) events_.notify("autosave not read: " + error);
  recoverPath_ = path;
  return recover_.has_value();
}

void MapFiles::tick(double now) {
  std::string error;
  if (!autosave_.tick(doc_, now, error)) events_.notify(error);
}

void MapFiles::addRecent(const std::string& path) {
  std::string error;
  if (!recent_.add(path, error)) events_.notify(error);
}

void MapFiles::guard(Pending action, const std::string& path) {
  pending_ = action;
  pendingPath_ = path;
  if (doc_.dirty())
    unsavedOpen_ = true;  // drawUnsaved asks first
  else
    runPending();
}

void MapFiles::runPending() {
  const Pending p = std::exchange(pending_, Pending::kNone);
  unsavedOpen_ = false;
  std::string error;
  switch (p) {
    case Pending::kNone: break;
    case Pending::kNew: newMap(); break;
    case Pending::kOpen: browseOpen(); break;
    case Pending::kOpenPath:
      if (!open(pendingPath_, error)) {
        events_.notify(error);
        std::string ignored;
        if (!fs::exists(pendingPath_)) recent_.remove(pendingPath_, ignored);
      }
      break;
    case Pending::kPreset: events_.preset(pendingPath_); break;
    case Pending::kQuit: quit_ = true; break;
  }
}

void MapFiles::draw(ItemRects& items) {
  browser_.draw();
  drawUnsaved(items);
  drawRecover(items);
}

void MapFiles::drawRecover(ItemRects& items) {
  const char* title = "Recover unsaved edits";
  if (!recover_ || browser_.isOpen() || unsavedOpen_) return;
  if (!ImGui::IsPopupOpen(title)) ImGui::OpenPopup(title);
  const ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x * 0.5f, io.DisplaySize.y * 0.5f),
                          ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  if (!ImGui::BeginPopupModal(title, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  if (recoverPath_.empty())
    ImGui::Text("An untitled map with edits that were never saved was autosaved at %s.",
                recover_->when.c_str());
  else
    ImGui::Text("%s has edits that were never saved, autosaved at %s.",
                fs::path(recoverPath_).filename().string().c_str(), recover_->when.c_str());
  ImGui::TextUnformatted("Recover them? Ctrl+Z undoes the recovery.");
  ImGui::TextDisabled("autosave: %s", recover_->file.c_str());
  const float w = ImGui::GetFontSize() * 6.0f;
  if (ImGui::Button("Recover", ImVec2(w, 0))) {
    ImGui::CloseCurrentPopup();
    // One undoable edit over the file's map (an untitled map: over an empty one).
    if (recoverPath_ != doc_.path()) {
      doc_.reset(engine::Map{}, recoverPath_);
      selection_.clear();
    }
    const engine::Map recovered = recover_->map;
    doc_.edit("recover autosave", [&](engine::Map& m) {
      m = recovered;
      return true;
    });
    events_.mapReplaced();
    events_.notify("recovered the autosave of " + doc_.displayName() + " (not saved yet)");
    recover_.reset();
  }
  items.remember("recover:Recover");
  ImGui::SameLine();
  if (ImGui::Button("Discard", ImVec2(w, 0))) {
    ImGui::CloseCurrentPopup();
    autosave_.discard(recoverPath_);
    recover_.reset();
  }
  items.remember("recover:Discard");
  ImGui::EndPopup();
}

void MapFiles::drawUnsaved(ItemRects& items) {
  const char* title = "Unsaved changes";
  if (!unsavedOpen_) return;
  if (!ImGui::IsPopupOpen(title)) ImGui::OpenPopup(title);
  const ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x * 0.5f, io.DisplaySize.y * 0.5f),
                          ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  if (!ImGui::BeginPopupModal(title, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  ImGui::Text("%s has unsaved changes.", doc_.displayName().c_str());
  ImGui::TextUnformatted("Save them first?");
  const float w = ImGui::GetFontSize() * 6.0f;
  if (ImGui::Button("Save", ImVec2(w, 0))) {
    ImGui::CloseCurrentPopup();
    unsavedOpen_ = false;
    // Saved under a chosen name if untitled; the waiting action runs once nothing is lost.
    auto saved = [this](const std::string& p) {
      saveTo(p);
      if (!doc_.dirty()) runPending();
    };
    if (doc_.path().empty() || readOnly(doc_.path())) {
      BrowseRequest r;
      r.title = "Save map as";
      r.mode = BrowseMode::kSave;
      r.fileName = doc_.displayName();
      r.done = [saved](const std::string& p) { saved(withExtension(p, ".json")); };
      browser_.open(r);
    } else {
      saved(doc_.path());
    }
  }
  items.remember("unsaved:Save");
  ImGui::SameLine();
  if (ImGui::Button("Discard", ImVec2(w, 0))) {
    ImGui::CloseCurrentPopup();
    autosave_.discard(doc_.path());  // the edits are dropped on purpose: so is their autosave
    runPending();
  }
  items.remember("unsaved:Discard");
  ImGui::SameLine();
  if (ImGui::Button("Cancel", ImVec2(w, 0)) || ImGui::IsKeyPressed(keys::kEscape, false)) {
    ImGui::CloseCurrentPopup();
    pending_ = Pending::kNone;
    unsavedOpen_ = false;
  }
  items.remember("unsaved:Cancel");
  ImGui::EndPopup();
}

void MapFiles::newMap() {
  engine::Map m;
  m.name = "untitled";
  doc_.reset(m, "");
  selection_.clear();
  events_.mapReplaced();
  events_.notify("new map: draw walls with W, place a goal with G");
}

void MapFiles::browseOpen() {
  BrowseRequest r;
  r.title = "Open map";
  r.folder = folderOf(doc_.path());
  r.done = [this](const std::string& p) {
    std::string error;
    if (!open(p, error)) events_.notify(error);
  };
  browser_.open(r);
}

void MapFiles::save(bool as) {
  const bool shipped = readOnly(doc_.path());
  if (!as && !doc_.path().empty() && !shipped) {
    saveTo(doc_.path());
    return;
  }
  BrowseRequest r;
  r.title = "Save map as";
  r.mode = BrowseMode::kSave;
  r.folder = folderOf(doc_.path());
  if (shipped) {
    // The installed maps stay as shipped: the copy goes to the working folder.
    std::error_code ec;
    r.folder = fs::current_path(ec).string();
    events_.notify(doc_.displayName() + " is a shipped map (in " + readOnlyDir_ +
                   "): save your copy in another folder");
  }
  r.fileName = doc_.displayName();
  r.done = [this](const std::string& p) { saveTo(withExtension(p, ".json")); };
  browser_.open(r);
}

void MapFiles::saveTo(const std::string& path) {
  std::string error;
  if (readOnly(path)) {
    events_.notify("not saved: " + path + " is in the installed data folder " + readOnlyDir_ +
                   ": choose another folder");
    return;
  }
  if (!doc_.save(path, error)) {
    events_.notify("not saved: " + error);
    return;
  }
  addRecent(path);
  events_.notify("saved " + path);
}

void MapFiles::browseImport(const std::string& kind) {
  BrowseRequest r;
  r.folder = folderOf(doc_.path());
  if (kind == "mesh") {
    r.title = "Import mesh floor plan";
    r.extensions = {".glb", ".gltf", ".obj", ".stl", ".ply", ".fbx", ".dae", ".3ds"};
  } else {
    r.title = kind == "ros" ? "Import ROS map (robot map, cleaned)" : "Import ROS map (centre lines)";
    r.extensions = {".yaml", ".yml"};
  }
  r.done = [this, kind](const std::string& p) {
    std::string summary, error;
    std::optional<engine::Map> m = importFile(kind, p, summary, error);
    if (!m) {
      events_.notify("import failed: " + error);
      return;
    }
    // Imported walls join the current map as one undoable edit (an empty map: they are the map).
    std::vector<engine::Wall> walls = m->walls;
    doc_.edit("import " + fs::path(p).filename().string(), [&](engine::Map& map) {
      map.walls.insert(map.walls.end(), walls.begin(), walls.end());
      return !walls.empty();
    });
    events_.mapReplaced();
    events_.notify("imported " + std::to_string(walls.size()) + " walls from " + p + summary);
  };
  browser_.open(r);
}

std::optional<engine::Map> MapFiles::importFile(const std::string& kind, const std::string& path,
                                                std::string& summary, std::string& error) const {
  if (kind == "mesh") return engine::importMeshSlice(path, meshImport_, error);
  if (kind == "ros-centre") return engine::importRosMap(path, error);
  const std::optional<engine::OccupancyGrid> grid = engine::loadRosMap(path, error);
  if (!grid) return std::nullopt;
  // The building is where the goal is, if the map has one (else its largest free area).
  engine::BuildingImportOptions o = buildingImport_;
  if (!doc_.map().goals.empty()) {
    o.inside = doc_.map().goals.front().center;
    o.insideRadius = doc_.map().goals.front().radius;
  }
  engine::BuildingImportReport report;
  std::optional<engine::Map> m =
      engine::cleanOccupancyToMap(*grid, fs::path(path).stem().string(), o, report, error);
  if (!m) {
    error = path + ": " + error;
    return std::nullopt;
  }
  summary = " (cleaned: " + std::to_string(report.gapsClosed) + " gaps closed, " +
            std::to_string(report.spikesDropped) + " spikes and " +
            std::to_string(report.clutterDropped) + " clutter pieces dropped, " +
            std::to_string(report.wallsBefore) + " boundary runs simplified to " +
            std::to_string(report.wallsAfter) + " walls)";
  return m;
}

void MapFiles::browseExport(const std::string& kind) {
  BrowseRequest r;
  r.mode = BrowseMode::kSave;
  r.folder = folderOf(doc_.path());
  const std::string stem = fs::path(doc_.displayName()).stem().string();
  const std::string ext = kind == "ros" ? ".yaml" : "." + kind;
  r.title = "Export " + kind;
  r.extensions = {ext};
  r.fileName = stem + ext;
  r.done = [this, kind, ext](const std::string& chosen) {
    exportTo(kind, withExtension(chosen, ext));
  };
  browser_.open(r);
}

void MapFiles::exportTo(const std::string& kind, const std::string& path) {
  std::string error;
  bool ok = false;
  const engine::Map& map = doc_.map();
  if (kind == "ros") {
    ok = engine::exportRosMap(map, path, rosResolution_, error);
  } else if (kind == "svg") {
    ok = engine::saveSvg(map, path, {}, error);
  } else if (auto format = engine::meshFormatFromPath(path)) {
    ok = engine::exportMesh(map, path, *format, meshExport_, error);
  } else {
    error = path + ": unknown mesh format";
  }
  events_.notify(ok ? "exported " + path : "export failed: " + error);
}

void MapFiles::browseBackground() {
  BrowseRequest r;
  r.title = "Background image";
  r.extensions = {".png"};
  r.folder = folderOf(doc_.path());
  r.done = [this](const std::string& p) {
    std::string error;
    if (!loadBackground(p, background_, error)) {
      events_.notify(error);
      return;
    }
    events_.notify("background " + p + ": calibrate its scale with the Calibrate tool (K)");
  };
  browser_.open(r);
}

}  // namespace gui
