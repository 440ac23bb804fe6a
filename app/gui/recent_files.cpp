#include "app/gui/recent_files.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "engine/io/atomic_file.h"

namespace gui {

namespace fs = std::filesystem;

std::string defaultConfigDir() {
  if (const char* x = std::getenv("XDG_CONFIG_HOME"); x && *x)
    return (fs::path(x) / "rlpr-lab").string();
  if (const char* h = std::getenv("HOME"); h && *h)
    return (fs::path(h) / ".config" / "rlpr-lab").string();
  return "";
}

RecentFiles::RecentFiles(const std::string& dir, const RecentConfig& config)
    : dir_(dir), config_(config) {}

std::string RecentFiles::file() const {
  return dir_.empty() ? "" : (fs::path(dir_) / "recent.json").string();
}

bool RecentFiles::load(std::string& error) {
  paths_.clear();
  if (dir_.empty() || !fs::exists(file())) return true;
  auto text = engine::readFile(file(), error);
  if (!text) return false;
  nlohmann::json j = nlohmann::json::parse(*text, nullptr, false);
  if (j.is_discarded() || !j.is_object() || !j.contains("recent") || !j["recent"].is_array()) {
    error = file() + ": expected {\"recent\": [paths]}";
    return false;
  }
  for (const auto& p : j["recent"])
    if (p.is_string() && paths_.size() < config_.maxEntries) paths_.push_back(p.get<std::string>());
  return true;
}

bool RecentFiles::add(const std::string& path, std::string& error) {
  std::error_code ec;
  std::string abs = fs::absolute(path, ec).lexically_normal().string();
  if (ec) abs = path;
  paths_.erase(std::remove(paths_.begin(), paths_.end(), abs), paths_.end());
  paths_.insert(paths_.begin(), abs);
  if (paths_.size() > config_.maxEntries) paths_.resize(config_.maxEntries);
  return write(error);
}

bool RecentFiles::remove(const std::string& path, std::string& error) {
  paths_.erase(std::remove(paths_.begin(), paths_.end(), path), paths_.end());
  return write(error);
}

bool RecentFiles::write(std::string& error) const {
  if (dir_.empty()) return true;
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec) {
    error = dir_ + ": " + ec.message();
    return false;
  }
  nlohmann::json j;
  j["recent"] = paths_;
  return engine::writeFileAtomic(file(), j.dump(2) + "\n", error);
}

}  // namespace gui
