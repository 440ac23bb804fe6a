// The windowed face of rlpr-lab: a GLFW window running EditorApp, plus automation flags for
// screenshots and a benchmark. No ImGui or GLFW types here: the CLI includes this header.
#pragma once

#include <cstdint>
#include <string>

#include "app/gui/live_trainer.h"
#include "app/lab/config.h"

namespace gui {

/// What `rlpr-lab gui` was asked to do.
struct GuiOptions {
  std::string mapPath;            ///< map to open ("" = new map)
  std::string screenshot;         ///< write the window to this PNG after `frames` frames, exit
  int frames = 0;                 ///< frames to run (0 = until the window is closed)
  double seconds = 0.0;           ///< ... and at least this much wall time (live training)
  std::string panel;              ///< side panel to show: live, observation, problems, views
  double benchmarkSeconds = 0.0;  ///< > 0: train at full speed this long, print frames/s, exit
  bool train = false;             ///< start training at once
  std::string preset;             ///< classroom preset to apply
  bool lecture = false;           ///< start in lecture mode
  float uiScale = 1.0f;
  int width = 1280;               ///< window size, screen coordinates
  int height = 800;
  bool vsync = true;              ///< off for the benchmark (measures what the window can do)
  /// Frames per second at most (0 = no limit): the loop sleeps out the rest of each frame, so
  /// an idle editor does not spin where vsync does nothing (Xvfb, llvmpipe) and training
  /// keeps the CPU the window does not need.
  double maxFps = 60.0;
  std::string captureDir = "runs/captures";
  rl::ObserverKind repr = rl::ObserverKind::kLeRlpr;  ///< live view representation
  lab::MethodChoice method;                           ///< its method (unset: auto)
  uint64_t seed = 1;
  /// Niceness of the live trainers while two runs train side by side (Linux, 0 … 19): the
  /// window's frames come first, training takes the CPU they leave.
  int compareNice = LiveConfig{}.compareNice;
  /// A run folder the primary live run starts from (its configuration and learned table).
  std::string fromRun;
};

/// True if a display is there: DISPLAY or WAYLAND_DISPLAY is set and GLFW initialises.
/// Otherwise false with the reason in `why`.
bool displayAvailable(std::string& why);

/// Opens the window and runs the editor until it is closed (or the automation ends); returns
/// the process exit code. Errors go to stderr; the benchmark prints its numbers to stdout.
int runGui(const GuiOptions& options);

}  // namespace gui
