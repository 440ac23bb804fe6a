// A small file dialog drawn with ImGui (which has none): a folder listing with the parent and
// sub-folders, files filtered by extension, a path entry and OK / Cancel, as a modal popup.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace gui {

/// What the dialog is for.
enum class BrowseMode { kOpen, kSave };

/// One request to the browser.
struct BrowseRequest {
  std::string title = "Open";               ///< popup title and OK button text
  BrowseMode mode = BrowseMode::kOpen;
  std::vector<std::string> extensions = {".json"};  ///< shown files (lower case); empty: all
  std::string folder;                        ///< where to start ("" = the current folder)
  std::string fileName;                      ///< prefilled name (save)
  std::function<void(const std::string&)> done;  ///< called with the chosen path on OK
};

/// The file browser popup.
class FileBrowser {
 public:
  /// Opens the dialog (shown from the next draw()).
  void open(const BrowseRequest& request);
  /// True while the dialog is open.
  bool isOpen() const { return open_; }
  /// Draws the popup if open; calls the request's callback when the user confirms.
  void draw();
  /// The folder being listed.
  const std::string& folder() const { return folder_; }
  /// Confirms `path` as if typed and OK was pressed (automation, tests).
  void choose(const std::string& path);

 private:
  void list(const std::string& folder);
  void confirm();
  void drawEntries();

  BrowseRequest request_;
  bool open_ = false;
  bool justOpened_ = false;
  bool shown_ = false;  // the ImGui popup is open
  std::string folder_;
  std::string pathText_;
  std::string error_;
  struct Entry {
    std::string name;
    bool dir = false;
  };
  std::vector<Entry> entries_;
};

/// True if `name` ends with one of the extensions (case-insensitive); an empty list matches all.
bool matchesExtension(const std::string& name, const std::vector<std::string>& extensions);

}  // namespace gui
