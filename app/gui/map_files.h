// The editor's files: new / open / save (atomic) with a prompt before losing edits, recent
// files, imports (mesh slice, ROS map) as undoable edits, exports (glTF, GLB, OBJ, ROS map,
// SVG) and the background image, all through the file browser.
#pragma once

#include <functional>
#include <string>

#include "app/gui/autosave.h"
#include "app/gui/background_image.h"
#include "app/gui/document.h"
#include "app/gui/file_browser.h"
#include "app/gui/map_edit.h"
#include "app/gui/recent_files.h"
#include "engine/map/building_import.h"
#include "engine/map/mesh_io.h"

namespace gui {

class ItemRects;

/// One action that would lose unsaved edits, waiting for the user's answer.
enum class Pending { kNone, kNew, kOpen, kOpenPath, kPreset, kQuit };

/// What the files tell the rest of the editor.
struct MapFilesEvents {
  std::function<void(const std::string&)> notify;  ///< a notice for the status bar
  std::function<void()> mapReplaced;               ///< a new map is shown: fit it
  std::function<void(const std::string&)> preset;  ///< apply the preset of that name
};

/// Files of one document.
class MapFiles {
 public:
  /// `configDir`: where the recent files and the autosaves live.
  MapFiles(Document& doc, Selection& selection, BackgroundImage& background,
           const std::string& configDir, MapFilesEvents events,
           const AutosaveConfig& autosave = {}, const std::string& readOnlyDir = "");

  /// Loads the recent files; false with a message if their file is broken.
  bool loadRecent(std::string& error) { return recent_.load(error); }
  /// Opens a map without asking about unsaved edits; false with a message. Offers to recover
  /// the map's autosave if it has one with edits never saved.
  bool open(const std::string& path, std::string& error);
  /// At start: offers to recover the open map's autosave, else an untitled map's.
  void offerRecovery();
  /// Once per frame at time `now` (seconds): the autosave.
  void tick(double now);
  /// The autosave files.
  const Autosave& autosave() const { return autosave_; }
  /// Runs `action` (with a path or preset name) now, or after asking if edits would be lost.
  void guard(Pending action, const std::string& path = "");
  /// Saves to the document's file, or asks for one (always if `as`).
  void save(bool as);
  /// Asks for a file to import: "mesh" (a floor plan slice), "ros" (a robot's ROS map,
  /// cleaned: engine/map/building_import.h) or "ros-centre" (a clean drawing: centre lines).
  void browseImport(const std::string& kind);
  /// Asks for a file to export: "gltf", "glb", "obj", "ros" or "svg".
  void browseExport(const std::string& kind);
  /// Asks for a PNG to show under the map.
  void browseBackground();
  /// Draws the unsaved-changes dialog and the file browser (once per frame).
  void draw(ItemRects& items);

  /// True while a dialog wants the keyboard.
  bool modal() const { return unsavedOpen_ || recover_.has_value() || browser_.isOpen(); }
  /// True once quitting is confirmed.
  bool quitConfirmed() const { return quit_; }
  /// The file dialog.
  FileBrowser& browser() { return browser_; }
  /// The recent files.
  const RecentFiles& recent() const { return recent_; }
  /// Mesh import options (slice height, up axis).
  engine::MeshImportOptions& meshImport() { return meshImport_; }
  /// Cleaning of imported ROS maps (robot radius, tolerance, clutter size).
  engine::BuildingImportOptions& buildingImport() { return buildingImport_; }
  /// Mesh export options (wall height and thickness).
  engine::MeshExportOptions& meshExport() { return meshExport_; }

 private:
  void runPending();
  void drawUnsaved(ItemRects& items);
  bool offerRecoveryOf(const std::string& path);
  void drawRecover(ItemRects& items);
  void newMap();
  void browseOpen();
  void saveTo(const std::string& path);
  void exportTo(const std::string& kind, const std::string& path);
  std::optional<engine::Map> importFile(const std::string& kind, const std::string& path,
                                        std::string& summary, std::string& error) const;
  void addRecent(const std::string& path);
  bool readOnly(const std::string& path) const;

  Document& doc_;
  Selection& selection_;
  BackgroundImage& background_;
  MapFilesEvents events_;
  RecentFiles recent_;
  Autosave autosave_;
  std::optional<AutosaveFound> recover_;  // an autosave offered for recovery
  std::string recoverPath_;               // the map path it belongs to ("" = untitled)
  std::string readOnlyDir_;  // maps in here are never overwritten: Save asks for another file
  FileBrowser browser_;
  engine::MeshImportOptions meshImport_;
  engine::BuildingImportOptions buildingImport_;
  engine::MeshExportOptions meshExport_;
  double rosResolution_ = 0.05;  ///< metres per pixel of ROS map exports (map_server's usual)
  Pending pending_ = Pending::kNone;
  std::string pendingPath_;
  bool unsavedOpen_ = false;
  bool quit_ = false;
};

}  // namespace gui
