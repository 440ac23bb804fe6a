// Undo / redo of map edits as a history of whole-map snapshots. Maps are small (hundreds of
// walls), so a snapshot per edit is cheap and every edit, whatever it touched, undoes exactly.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <string>

#include "engine/map/map.h"

namespace gui {

/// History settings (our choice).
struct HistoryConfig {
  size_t maxSteps = 500;  ///< undo steps kept; the oldest are forgotten beyond
};

/// The current map with a unique state id, and the undo / redo stacks of earlier states.
class EditHistory {
 public:
  /// Starts a history at `map` (no undo steps).
  explicit EditHistory(const engine::Map& map = {}, const HistoryConfig& config = {});

  /// Forgets all steps and starts again at `map` with a new state id.
  void reset(const engine::Map& map);
  /// Records `changed` as the new current map after an edit named `label`; clears redo.
  void commit(const engine::Map& changed, const std::string& label);
  /// Goes back one step; false if there is none.
  bool undo();
  /// Goes forward one undone step; false if there is none.
  bool redo();

  /// The current map.
  const engine::Map& map() const { return current_; }
  /// Id of the current state: equal ids mean equal maps (used for the dirty marker).
  uint64_t stateId() const { return currentId_; }
  /// True if undo() would do something.
  bool canUndo() const { return !undo_.empty(); }
  /// True if redo() would do something.
  bool canRedo() const { return !redo_.empty(); }
  /// Name of the edit undo() would revert ("" if none).
  std::string undoLabel() const { return undo_.empty() ? "" : undo_.back().label; }
  /// Name of the edit redo() would repeat ("" if none).
  std::string redoLabel() const { return redo_.empty() ? "" : redo_.back().label; }
  /// Number of undo steps.
  size_t undoSteps() const { return undo_.size(); }

 private:
  struct Entry {
    engine::Map map;
    uint64_t id = 0;
    std::string label;  ///< the edit that led away from this state
  };
  HistoryConfig config_;
  engine::Map current_;
  uint64_t currentId_ = 0;
  uint64_t nextId_ = 1;
  std::deque<Entry> undo_;
  std::deque<Entry> redo_;
};

}  // namespace gui
