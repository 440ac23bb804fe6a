#include "app/gui/edit_history.h"

namespace gui {

EditHistory::EditHistory(const engine::Map& map, const HistoryConfig& config)
    : config_(config), current_(map) {}

void EditHistory::reset(const engine::Map& map) {
  current_ = map;
  currentId_ = nextId_++;
  undo_.clear();
  redo_.clear();
}

void EditHistory::commit(const engine::Map& changed, const std::string& label) {
  undo_.push_back({std::move(current_), currentId_, label});
  if (undo_.size() > config_.maxSteps) undo_.pop_front();
  current_ = changed;
  currentId_ = nextId_++;
  redo_.clear();
}

bool EditHistory::undo() {
  if (undo_.empty()) return false;
  Entry back = std::move(undo_.back());
  undo_.pop_back();
  redo_.push_back({std::move(current_), currentId_, back.label});
  current_ = std::move(back.map);
  currentId_ = back.id;
  return true;
}

bool EditHistory::redo() {
  if (redo_.empty()) return false;
  Entry next = std::move(redo_.back());
  redo_.pop_back();
  undo_.push_back({std::move(current_), currentId_, next.label});
  current_ = std::move(next.map);
  currentId_ = next.id;
  return true;
}

}  // namespace gui
