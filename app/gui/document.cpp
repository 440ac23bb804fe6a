#include "app/gui/document.h"

#include <filesystem>

#include "engine/map/map_io.h"

namespace gui {

Document::Document() { reset(engine::Map{}, ""); }

void Document::reset(const engine::Map& map, const std::string& path) {
  preview_.reset();
  history_.reset(map);
  path_ = path;
  savedId_ = history_.stateId();
  ++revision_;
}

std::string Document::displayName() const {
  if (path_.empty()) return "untitled.json";
  return std::filesystem::path(path_).filename().string();
}

void Document::edit(const std::string& label, const std::function<bool(engine::Map&)>& change) {
  engine::Map copy = map();
  if (!change(copy)) return;
  preview_.reset();
  history_.commit(copy, label);
  ++revision_;
}

void Document::preview(const engine::Map& map) {
  preview_ = map;
  ++revision_;
}

void Document::commitPreview(const std::string& label) {
  if (!preview_) return;
  engine::Map m = std::move(*preview_);
  preview_.reset();
  history_.commit(m, label);
  ++revision_;
}

void Document::cancelPreview() {
  if (!preview_) return;
  preview_.reset();
  ++revision_;
}

bool Document::undo() {
  cancelPreview();
  if (!history_.undo()) return false;
  ++revision_;
  return true;
}

bool Document::redo() {
  cancelPreview();
  if (!history_.redo()) return false;
  ++revision_;
  return true;
}

bool Document::save(const std::string& path, std::string& error) {
  commitPreview("edit");
  if (!engine::saveMap(history_.map(), path, error)) return false;
  path_ = path;
  savedId_ = history_.stateId();
  return true;
}

}  // namespace gui
