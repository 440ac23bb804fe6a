#include "app/gui/autosave.h"

#include <sys/stat.h>

#include <ctime>
#include <filesystem>
#include <system_error>

#include "app/gui/document.h"
#include "app/lab/sha256.h"
#include "engine/io/atomic_file.h"
#include "engine/map/map_io.h"

namespace gui {

namespace fs = std::filesystem;

Autosave::Autosave(const std::string& dir, const AutosaveConfig& config)
    : dir_(dir.empty() ? "" : (fs::path(dir) / "autosave").string()), config_(config) {}

std::string Autosave::fileFor(const std::string& mapPath) const {
  if (dir_.empty()) return "";
  if (mapPath.empty()) return (fs::path(dir_) / "untitled.json").string();
  // One file per map: its stem for people, a hash of its absolute path for uniqueness.
  std::error_code ec;
  fs::path abs = fs::absolute(mapPath, ec);
  if (ec) abs = mapPath;
  const std::string hash = lab::sha256Hex(abs.lexically_normal().string()).substr(0, 16);
  return (fs::path(dir_) / (fs::path(mapPath).stem().string() + "-" + hash + ".json")).string();
}

bool Autosave::tick(const Document& doc, double now, std::string& error) {
  if (dir_.empty() || doc.previewing()) return true;  // a drag in progress is not an edit yet
  // Another map, or no unsaved edits left: its autosave has nothing to keep.
  if (haveWritten_ && (written_ != doc.path() || !doc.dirty())) discard(written_);
  if (!doc.dirty() || (haveWritten_ && writtenRevision_ == doc.revision())) return true;
  if (now - lastWrite_ < config_.seconds) return true;
  lastWrite_ = now;
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec) {
    error = "autosave: cannot create " + dir_ + ": " + ec.message();
    return false;
  }
  if (!engine::saveMap(doc.map(), fileFor(doc.path()), error)) {
    error = "autosave: " + error;
    return false;
  }
  written_ = doc.path();
  haveWritten_ = true;
  writtenRevision_ = doc.revision();
  return true;
}

void Autosave::discard(const std::string& mapPath) {
  if (dir_.empty()) return;
  std::error_code ec;
  fs::remove(fileFor(mapPath), ec);
  if (mapPath == written_) haveWritten_ = false;
}

std::optional<AutosaveFound> Autosave::find(const std::string& mapPath,
                                            const engine::Map& current, std::string& error) const {
  const std::string file = fileFor(mapPath);
  std::error_code ec;
  if (file.empty() || !fs::exists(file, ec)) return std::nullopt;
  // Parsed as written (loadMap would name a nameless map after the autosave file).
  const std::optional<std::string> text = engine::readFile(file, error);
  if (!text) return std::nullopt;
  std::optional<engine::Map> map = engine::parseMap(*text, file, error, {.requireGoal = false});
  if (!map) return std::nullopt;
  if (engine::mapToJson(*map) == engine::mapToJson(current)) return std::nullopt;
  AutosaveFound found{*map, file, ""};
  struct stat st {};
  if (stat(file.c_str(), &st) == 0) {
    std::tm local{};
    localtime_r(&st.st_mtime, &local);
    char when[32];
    std::strftime(when, sizeof when, "%Y-%m-%d %H:%M", &local);
    found.when = when;
  }
  return found;
}

}  // namespace gui
