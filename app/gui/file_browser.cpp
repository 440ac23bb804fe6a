#include "app/gui/file_browser.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "imgui.h"
#include "imgui_stdlib.h"

namespace gui {

namespace fs = std::filesystem;

bool matchesExtension(const std::string& name, const std::vector<std::string>& extensions) {
  if (extensions.empty()) return true;
  std::string lower = name;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (const std::string& e : extensions)
    if (lower.size() >= e.size() && lower.compare(lower.size() - e.size(), e.size(), e) == 0)
      return true;
  return false;
}

void FileBrowser::open(const BrowseRequest& request) {
  request_ = request;
  open_ = true;
  justOpened_ = true;
  error_.clear();
  std::error_code ec;
  std::string start = request.folder.empty() ? fs::current_path(ec).string() : request.folder;
  list(start);
  pathText_ = (fs::path(folder_) / request.fileName).string();
  if (request.fileName.empty()) pathText_ = folder_ + "/";
}

void FileBrowser::list(const std::string& folder) {
  std::error_code ec;
  fs::path p = fs::absolute(folder, ec).lexically_normal();
  entries_.clear();
  fs::directory_iterator it(p, fs::directory_options::skip_permission_denied, ec);
  if (ec) {
    error_ = p.string() + ": " + ec.message();
    return;
  }
  folder_ = p.string();
  for (const fs::directory_entry& e : it) {
    std::string name = e.path().filename().string();
    if (name.empty() || name[0] == '.') continue;
    bool dir = e.is_directory(ec);
    if (dir || matchesExtension(name, request_.extensions)) entries_.push_back({name, dir});
  }
  std::sort(entries_.begin(), entries_.end(), [](const Entry& a, const Entry& b) {
    return a.dir != b.dir ? a.dir : a.name < b.name;
  });
}

void FileBrowser::choose(const std::string& path) {
  pathText_ = path;
  confirm();
}

void FileBrowser::confirm() {
  std::error_code ec;
  fs::path p(pathText_);
  if (fs::is_directory(p, ec)) {
    list(p.string());
    pathText_ = folder_ + "/";
    return;
  }
  if (request_.mode == BrowseMode::kOpen && !fs::exists(p, ec)) {
    error_ = pathText_ + ": no such file";
    return;
  }
  if (p.filename().empty()) {
    error_ = "type a file name";
    return;
  }
  open_ = false;  // draw() closes the popup
  if (request_.done) request_.done(p.string());
}

void FileBrowser::drawEntries() {
  const float footer = ImGui::GetFrameHeightWithSpacing() * 2.6f;
  ImGui::BeginChild("entries", ImVec2(0, -footer), true);
  if (ImGui::Selectable("[..]  parent folder")) list(fs::path(folder_).parent_path().string());
  std::string enter;
  for (const Entry& e : entries_) {
    std::string label = e.dir ? "[" + e.name + "]" : e.name;
    bool selected = fs::path(pathText_).filename() == e.name;
    if (ImGui::Selectable(label.c_str(), selected, ImGuiSelectableFlags_AllowDoubleClick)) {
      pathText_ = (fs::path(folder_) / e.name).string();
      if (e.dir || ImGui::IsMouseDoubleClicked(0)) enter = pathText_;
    }
  }
  ImGui::EndChild();
  // A folder (or a double-clicked file) is entered once the list is drawn.
  if (!enter.empty()) {
    pathText_ = enter;
    confirm();
  }
}

void FileBrowser::draw() {
  if (!open_ && !shown_) return;
  const char* title = request_.title.c_str();
  if (justOpened_) {
    ImGui::OpenPopup(title);
    justOpened_ = false;
  }
  ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowSize(ImVec2(io.DisplaySize.x * 0.55f, io.DisplaySize.y * 0.6f),
                           ImGuiCond_Appearing);
  ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x * 0.5f, io.DisplaySize.y * 0.5f),
                          ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  if (!ImGui::BeginPopupModal(title, nullptr)) {
    open_ = shown_ = false;
    return;
  }
  shown_ = true;
  if (!open_) {
    ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
    shown_ = false;
    return;
  }
  ImGui::TextUnformatted(folder_.c_str());
  std::string filter;
  for (const std::string& e : request_.extensions) filter += (filter.empty() ? "*" : ", *") + e;
  if (!filter.empty()) {
    ImGui::SameLine();
    ImGui::TextDisabled("(%s)", filter.c_str());
  }
  drawEntries();
  ImGui::SetNextItemWidth(-1.0f);
  if (ImGui::InputText("##path", &pathText_, ImGuiInputTextFlags_EnterReturnsTrue)) confirm();
  if (!error_.empty()) ImGui::TextColored(ImVec4(0.8f, 0.1f, 0.1f, 1.0f), "%s", error_.c_str());
  if (ImGui::Button(request_.title.c_str(), ImVec2(ImGui::GetFontSize() * 7.0f, 0))) confirm();
  ImGui::SameLine();
  if (ImGui::Button("Cancel", ImVec2(ImGui::GetFontSize() * 7.0f, 0)) ||
      ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) {
    open_ = false;
  }
  if (!open_) {
    ImGui::CloseCurrentPopup();
    shown_ = false;
  }
  ImGui::EndPopup();
}

}  // namespace gui
