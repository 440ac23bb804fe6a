// The map being edited: its file, its undo history, the dirty state and a live preview for
// edits in progress (a drag shows every mouse move but becomes one undo step on release).
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "app/gui/edit_history.h"
#include "engine/map/map.h"

namespace gui {

/// One open map document.
class Document {
 public:
  /// An untitled empty document.
  Document();

  /// Replaces the document (new or opened file; "" = untitled); clears the history, not dirty.
  void reset(const engine::Map& map, const std::string& path);
  /// The map as shown: the preview while one is active, else the history's current map.
  const engine::Map& map() const { return preview_ ? *preview_ : history_.map(); }
  /// The file path ("" while untitled).
  const std::string& path() const { return path_; }
  /// The file name for titles ("untitled.json" while untitled).
  std::string displayName() const;
  /// True if the map differs from the last saved or opened state.
  bool dirty() const { return preview_.has_value() || history_.stateId() != savedId_; }
  /// Increases whenever map() changes (edits, previews, undo, redo, reset).
  uint64_t revision() const { return revision_; }

  /// Applies `change` to a copy of the map and records it as one undo step named `label`.
  /// Nothing is recorded if `change` returns false.
  void edit(const std::string& label, const std::function<bool(engine::Map&)>& change);
  /// Shows `map` without recording it (an edit in progress).
  void preview(const engine::Map& map);
  /// Records the preview as one undo step; no-op without a preview.
  void commitPreview(const std::string& label);
  /// Drops the preview, back to the recorded map.
  void cancelPreview();
  /// True while a preview is shown.
  bool previewing() const { return preview_.has_value(); }

  /// Reverts the last edit; false if there is none.
  bool undo();
  /// Repeats the last undone edit; false if there is none.
  bool redo();
  /// The undo history (labels, counts).
  const EditHistory& history() const { return history_; }

  /// Saves atomically (engine::saveMap) to `path`; on success the document takes that path and
  /// is no longer dirty. False with the message of saveMap otherwise.
  bool save(const std::string& path, std::string& error);

 private:
  EditHistory history_;
  std::optional<engine::Map> preview_;
  std::string path_;
  uint64_t savedId_ = 0;
  uint64_t revision_ = 1;
};

}  // namespace gui
