// EditorApp: the live view's commands (start, presets, videos) and screenshots.
#include <ctime>
#include <filesystem>

#include "app/gui/editor_app.h"
#include "app/gui/presets.h"
#include "app/lab/data_dir.h"
#include "engine/render/image.h"

namespace gui {

namespace fs = std::filesystem;

namespace {

// "<dir>/<stem>-YYYYmmdd-HHMMSS<ext>", with -2, -3 … if that exists.
std::string captureName(const std::string& dir, const std::string& stem, const std::string& ext) {
  std::time_t t = std::time(nullptr);
  std::tm tm{};
  localtime_r(&t, &tm);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", &tm);
  std::string base = (fs::path(dir) / (stem + "-" + stamp)).string();
  std::string name = base + ext;
  for (int i = 2; fs::exists(name); ++i) name = base + "-" + std::to_string(i) + ext;
  return name;
}

}  // namespace

void EditorApp::startLive() {
  if (live_.start(doc_)) views_.robot = true;
}

bool EditorApp::applyPreset(const std::string& name, std::string& error) {
  const Preset* p = findPreset(name);
  if (p == nullptr) {
    error = "unknown preset '" + name + "' (valid:";
    for (const Preset& q : presets()) error += " " + q.name;
    error += ")";
    return false;
  }
  // The map: relative to the working folder, else a shipped map in the data folder.
  const std::string path = lab::resolveDataPath(p->map);
  if (!files_.open(path, error)) {
    error += lab::dataPathNote(path);
    error = "preset '" + name + "' cannot start: " + error;
    return false;
  }
  grid_.stop();
  if (p->gridWorld) {
    live_.stop();
    if (!grid_.start(doc_.map(), path, p->gridAlgo, error)) {
      error = "preset '" + name + "' cannot start: " + error;
      return false;
    }
    gridRevision_ = doc_.revision();
  } else {
    live_.applyPreset(*p, doc_);
  }
  views_ = p->views;
  showPanel(p->observationPanel ? SidePanel::kObservation : SidePanel::kLive);
  if (p->focus) panes_[0].focusOn(p->focusCenter, p->focusWidth);
  presetTitle_ = p->title;
  notify("preset: " + p->title);
  if (p->fromRun && config_.live.fromRun.empty())
    notify("preset: " + p->title + ": le-RLPR learns from nothing here; start the window with "
           "--from RUN, a run folder learned on maps/office.json (rlpr-lab train --out RUN)");
  return true;
}

void EditorApp::recordVideo() {
  startLive();
  std::error_code ec;
  fs::create_directories(config_.captureDir, ec);
  const std::string path = captureName(config_.captureDir, "video", ".mp4");
  lab::VideoExportConfig vc = config_.video;
  vc.views = views_;
  vc.views.robot = true;
  vc.style = style_;
  live_.run(0).trainer()->recordVideo(path, vc);
  notify("recording a greedy episode to " + path + " …");
}

void EditorApp::takeScreenshot() {
  std::string path = screenshotPath_;
  screenshotPath_.clear();
  screenshotPending_ = false;
  std::error_code ec;
  if (path.empty()) {
    fs::create_directories(config_.captureDir, ec);
    path = captureName(config_.captureDir, "screenshot", ".png");
  } else if (fs::path p(path); !p.parent_path().empty()) {
    fs::create_directories(p.parent_path(), ec);
  }
  // The window's back buffer after ImGui: what the user sees, opaque.
  std::vector<uint8_t> rgba;
  target_.readPixels(rgba);
  for (size_t i = 3; i < rgba.size(); i += 4) rgba[i] = 255;
  std::string error;
  if (!engine::writePng(path, target_.width(), target_.height(), rgba, error)) {
    notify("screenshot failed: " + error);
    return;
  }
  lastScreenshot_ = path;
  notify("screenshot " + path);
}

}  // namespace gui
