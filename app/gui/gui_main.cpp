#include "app/gui/gui_main.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <chrono>
#include <thread>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <unistd.h>
#include <cstdlib>
#include <filesystem>

#include "app/gui/editor_app.h"
#include "app/gui/glfw_input.h"
#include "app/lab/data_dir.h"
#include "engine/render/glfw_window.h"
#include "engine/render/render_target.h"

namespace gui {

namespace {

// CPU time of the calling thread, seconds (the GUI thread's own cost, whatever the load).
double threadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// CPU seconds used so far by this process's threads whose name starts with `prefix` (Linux
// /proc; 0 elsewhere): Mesa's llvmpipe rasteriser threads are called "llvmpipe-N".
double threadsCpuSeconds(const std::string& prefix) {
  namespace fs = std::filesystem;
  double ticks = 0.0;
  std::error_code ec;
  for (const fs::directory_entry& t : fs::directory_iterator("/proc/self/task", ec)) {
    std::FILE* f = std::fopen((t.path() / "comm").c_str(), "r");
    if (!f) continue;
    char name[64] = {0};
    bool match = std::fgets(name, sizeof name, f) && std::string(name).rfind(prefix, 0) == 0;
    std::fclose(f);
    if (!match) continue;
    f = std::fopen((t.path() / "stat").c_str(), "r");
    if (!f) continue;
    char buf[1024] = {0};
    size_t n = std::fread(buf, 1, sizeof buf - 1, f);
    std::fclose(f);
    buf[n] = '\0';
    // Fields after the ")" that ends the name: state is field 3, utime 14, stime 15.
    const char* p = std::strrchr(buf, ')');
    unsigned long utime = 0, stime = 0;
    if (p && std::sscanf(p + 2, "%*c %*d %*d %*d %*d %*d %*u %*u %*u %*u %*u %lu %lu", &utime,
                         &stime) == 2)
      ticks += static_cast<double>(utime + stime);
  }
  return ticks / static_cast<double>(sysconf(_SC_CLK_TCK));
}

}  // namespace

bool displayAvailable(std::string& why) {
  const char* x = std::getenv("DISPLAY");
  const char* wl = std::getenv("WAYLAND_DISPLAY");
  if ((x == nullptr || *x == '\0') && (wl == nullptr || *wl == '\0')) {
    why = "neither DISPLAY nor WAYLAND_DISPLAY is set";
    return false;
  }
  if (glfwInit() != GLFW_TRUE) {
    const char* desc = nullptr;
    glfwGetError(&desc);
    why = std::string("GLFW cannot initialise") + (desc ? ": " + std::string(desc) : "");
    return false;
  }
  glfwTerminate();
  return true;
}

namespace {

// The editor's start-up settings from the command line.
EditorConfig editorConfig(const GuiOptions& o) {
  EditorConfig ec;
  ec.mapPath = lab::resolveDataPath(o.mapPath);
  ec.preset = o.preset;
  ec.uiScale = o.uiScale;
  ec.captureDir = o.captureDir;
  ec.training.repr = o.repr;
  ec.training.method = o.method;
  ec.training.seed = o.seed;
  ec.live.compareNice = o.compareNice;
  ec.live.fromRun = o.fromRun;
  ec.train = o.train || o.benchmarkSeconds > 0.0;
  ec.panel = o.panel;
  ec.lecture = o.lecture;
  return ec;
}

// The frame-rate benchmark: after a warm-up (fonts, first Q field, caches) it counts frames,
// training actions and CPU time for `seconds`, then prints them once.
class Benchmark {
 public:
  explicit Benchmark(double seconds) : seconds_(seconds) {}
  // Called after every frame; true once the numbers are printed.
  bool frame(const EditorApp& app) {
    if (seconds_ <= 0.0) return false;
    if (actions_ < 0) {
      if (secondsSince(created_) >= kWarmupSeconds) begin(app);
      return false;
    }
    ++frames_;
    const double t = secondsSince(start_);
    if (t < seconds_) return false;
    report(app, t);
    return true;
  }

 private:
  static constexpr double kWarmupSeconds = 1.0;
  using Clock = std::chrono::steady_clock;
  static double secondsSince(Clock::time_point t) {
    return std::chrono::duration<double>(Clock::now() - t).count();
  }
  void begin(const EditorApp& app) {
    start_ = Clock::now();
    actions_ = app.live(0).actions;
    frames_ = 0;
    cpu_ = threadCpuSeconds();
    raster_ = threadsCpuSeconds("llvmpipe");
  }
  void report(const EditorApp& app, double t) const {
    const long actions = app.live(0).actions - actions_;
    const double cpu = threadCpuSeconds() - cpu_;
    const double raster = threadsCpuSeconds("llvmpipe") - raster_;
    const double frames = static_cast<double>(std::max(1, frames_));
    std::printf("benchmark: %.1f s, %d frames: %.1f frames/s; training %ld actions: %.0f "
                "actions/s (episode %d); CPU per frame: GUI thread %.1f ms, llvmpipe "
                "threads %.1f ms; %s\n",
                t, frames_, frames_ / t, actions, static_cast<double>(actions) / t,
                app.live(0).episodes, 1e3 * cpu / frames, 1e3 * raster / frames,
                engine::currentRendererName().c_str());
  }

  double seconds_;
  Clock::time_point created_ = Clock::now();
  Clock::time_point start_;
  long actions_ = -1;  // actions when measuring began (-1: warming up)
  int frames_ = 0;
  double cpu_ = 0.0;
  double raster_ = 0.0;
};

// At most maxFps frames a second: sleeps out the rest of each frame (a late frame resets the
// schedule).
class FramePacer {
 public:
  explicit FramePacer(double maxFps)
      : period_(std::chrono::duration_cast<Clock::duration>(
            std::chrono::duration<double>(maxFps > 0.0 ? 1.0 / maxFps : 0.0))),
        on_(maxFps > 0.0) {}
  void wait() {
    if (!on_) return;
    next_ += period_;
    const Clock::time_point now = Clock::now();
    if (next_ > now)
      std::this_thread::sleep_until(next_);
    else
      next_ = now;
  }

 private:
  using Clock = std::chrono::steady_clock;
  Clock::duration period_;
  bool on_;
  Clock::time_point next_ = Clock::now();
};

// After an automated run (--frames, --seconds, --screenshot), for scripts: the alerts the window
// shows and whether the grid world or each live run started (scripts/ci/install.sh opens every
// preset so).
void printLiveStatus(EditorApp& app) {
  for (const std::string& a : app.alerts()) std::printf("alert: %s\n", a.c_str());
  if (app.grid().active()) {
    std::printf("grid world: %s\n", app.grid().title().c_str());
    return;
  }
  for (int i = 0; i < app.liveRunCount(); ++i) {
    const LiveSnapshot& s = app.live(i);
    if (!s.ready) {
      std::printf("live run %d: not started%s%s\n", i, s.error.empty() ? "" : ": ",
                  s.error.c_str());
      continue;
    }
    std::printf("live run %d: ready, %s, %s/%s, %d episodes, %ld actions\n", i,
                s.running ? "training" : "paused", s.repr.c_str(), s.method.c_str(), s.episodes,
                s.actions);
  }
}

}  // namespace

int runGui(const GuiOptions& o) {
  engine::GlfwWindow window;
  engine::WindowConfig wc;
  wc.width = o.width;
  wc.height = o.height;
  wc.vsync = o.vsync && o.benchmarkSeconds <= 0.0;
  std::string error;
  if (!window.open(wc, error)) {
    std::fprintf(stderr, "rlpr-lab: %s\n", error.c_str());
    return 1;
  }
  auto app = std::make_unique<EditorApp>(editorConfig(o));
  if (!app->init(error)) {
    std::fprintf(stderr, "rlpr-lab: %s\n", error.c_str());
    return 1;
  }
  GlfwInput input(window.handle());
  using Clock = std::chrono::steady_clock;
  const Clock::time_point start = Clock::now();
  // The automation ends after `frames` frames and `seconds` seconds, whichever is later.
  auto automationDone = [&](int frame) {
    return frame >= std::max(1, o.frames) &&
           std::chrono::duration<double>(Clock::now() - start).count() >= o.seconds;
  };
  Benchmark benchmark(o.benchmarkSeconds);
  FramePacer pacer(o.maxFps);
  std::string title;
  bool shotRequested = false;
  for (int frame = 1;; ++frame) {
    pacer.wait();
    window.pollEvents();
    if (window.shouldClose()) {
      glfwSetWindowShouldClose(window.handle(), GLFW_FALSE);
      app->requestQuit();
    }
    if (!o.screenshot.empty() && !shotRequested && automationDone(frame)) {
      app->requestScreenshot(o.screenshot);
      shotRequested = true;
    }
    app->frame(input.collect());
    window.swapBuffers();
    if (app->title() != title) {
      title = app->title();
      glfwSetWindowTitle(window.handle(), title.c_str());
    }
    if (app->quitConfirmed()) break;
    if (shotRequested) {
      if (app->lastScreenshot().empty()) {
        std::fprintf(stderr, "rlpr-lab: %s\n", app->notice().c_str());
        return 1;
      }
      std::printf("screenshot %s (%d frames)\n", app->lastScreenshot().c_str(), frame);
      break;
    }
    if (o.screenshot.empty() && (o.frames > 0 || o.seconds > 0.0) && automationDone(frame)) break;
    if (benchmark.frame(*app)) break;
  }
  if (o.frames > 0 || o.seconds > 0.0 || !o.screenshot.empty()) printLiveStatus(*app);
  app.reset();
  return 0;
}

}  // namespace gui
