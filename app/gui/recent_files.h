// The list of recently opened maps, kept in a small JSON file in the user's configuration
// folder ($XDG_CONFIG_HOME/rlpr-lab/recent.json, else ~/.config/rlpr-lab/recent.json).
#pragma once

#include <string>
#include <vector>

namespace gui {

/// Recent-files settings (our choice).
struct RecentConfig {
  size_t maxEntries = 10;  ///< paths kept, newest first
};

/// The configuration folder: $XDG_CONFIG_HOME/rlpr-lab, else $HOME/.config/rlpr-lab, else "".
std::string defaultConfigDir();

/// Most recently used paths, newest first, stored as {"recent": [paths]}.
class RecentFiles {
 public:
  /// A list stored in `dir`/recent.json ("" = not stored).
  explicit RecentFiles(const std::string& dir, const RecentConfig& config = {});

  /// Reads the file; a missing file is an empty list. False with a message naming the file if
  /// it exists but cannot be read (the list is then empty).
  bool load(std::string& error);
  /// Moves `path` (made absolute) to the front and writes the file atomically.
  bool add(const std::string& path, std::string& error);
  /// Removes `path` (e.g. it no longer exists) and writes the file.
  bool remove(const std::string& path, std::string& error);
  /// The paths, newest first.
  const std::vector<std::string>& paths() const { return paths_; }
  /// The file the list lives in ("" if not stored).
  std::string file() const;

 private:
  bool write(std::string& error) const;
  std::string dir_;
  RecentConfig config_;
  std::vector<std::string> paths_;
};

}  // namespace gui
