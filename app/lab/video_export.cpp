#include "app/lab/video_export.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <mutex>
#include <thread>

#include "app/lab/views/offscreen.h"
#include "engine/render/draw_list.h"

namespace lab {

using engine::Align;
using engine::Color;
using engine::FontStyle;
using engine::Space;
using engine::Vec2;

int titleFrameCount(const VideoExportConfig& c) {
  if (!(c.titleSeconds > 0.0)) return 0;
  return std::max(1, static_cast<int>(std::lround(c.titleSeconds * c.fps)));
}

int resultFrameCount(const VideoExportConfig& c) {
  if (!(c.resultSeconds > 0.0)) return 0;
  return std::max(1, static_cast<int>(std::lround(c.resultSeconds * c.fps)));
}

std::vector<std::string> outcomeCard(const VideoEpisode& ep, int index,
                                     const VideoExportConfig& c) {
  const std::string outcome = ep.success     ? "goal reached"
                              : ep.collision ? "collision"
                              : ep.cut       ? "cut"
                                             : "step cap reached";
  std::vector<std::string> lines = {
      outcome + " after " + std::to_string(ep.actions) + " actions",
      "episode " + std::to_string(index + 1) + " of " + std::to_string(c.episodes)};
  // A cut episode was still running: say so, so that nobody takes it for where the policy ends.
  if (ep.cut)
    lines.insert(lines.begin() + 1, "still running: the video shows at most " +
                                        std::to_string(c.maxActions) + " actions per episode");
  return lines;
}

int maxActionsWithin(const VideoExportConfig& c, double seconds) {
  if (c.episodes < 1 || c.framesPerAction < 1) return 0;
  const long frames = static_cast<long>(std::floor(seconds * c.fps + 1e-9));
  const long perEpisode = frames / c.episodes - titleFrameCount(c) - resultFrameCount(c);
  return perEpisode < c.framesPerAction ? 0 : static_cast<int>(perEpisode / c.framesPerAction);
}

namespace {

// H.264 encoding on a worker thread: the next frame renders while the last one encodes. At most
// kDepth frames wait; their buffers are recycled, so a warm pipe does not allocate.
class EncoderPipe {
 public:
  static constexpr size_t kDepth = 2;

  bool open(const std::string& path, int width, int height, int fps, std::string& error,
            const engine::VideoOptions& options) {
    if (!encoder_.open(path, width, height, fps, error, options)) return false;
    worker_ = std::thread([this] { run(); });
    return true;
  }
  // A free buffer to render the next frame into.
  std::vector<uint8_t> take() {
    std::unique_lock<std::mutex> lock(mutex_);
    if (free_.empty()) return {};
    std::vector<uint8_t> b = std::move(free_.back());
    free_.pop_back();
    return b;
  }
  // Queues a frame (waits while kDepth frames are queued); false once encoding failed.
  bool push(std::vector<uint8_t>&& frame) {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [this] { return queue_.size() < kDepth || failed_; });
    if (failed_) return false;
    queue_.push_back(std::move(frame));
    changed_.notify_all();
    return true;
  }
  // Encodes what is queued, stops the worker and finishes the file.
  bool close(std::string& error) {
    stop();
    if (failed_) {
      error = error_;
      return false;
    }
    return encoder_.close(error);
  }
  ~EncoderPipe() { stop(); }

 private:
  void stop() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      done_ = true;
      changed_.notify_all();
    }
    if (worker_.joinable()) worker_.join();
  }
  void run() {
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;) {
      changed_.wait(lock, [this] { return !queue_.empty() || done_; });
      if (queue_.empty()) return;  // done and drained
      std::vector<uint8_t> frame = std::move(queue_.front());
      queue_.pop_front();
      lock.unlock();
      std::string err;
      bool ok = encoder_.addFrame(frame.data(), err);
      lock.lock();
      free_.push_back(std::move(frame));
      if (!ok && !failed_) {
        failed_ = true;
        error_ = err;
      }
      changed_.notify_all();
      if (failed_) return;
    }
  }

  engine::VideoEncoder encoder_;
  std::thread worker_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<std::vector<uint8_t>> queue_;
  std::vector<std::vector<uint8_t>> free_;
  bool done_ = false;
  bool failed_ = false;
  std::string error_;
};

// Where a card sits: centred over the dimmed frame (title) or as a banner at the top (outcome,
// so the robot's last pose stays visible).
enum class CardPlace { kCentre, kTop };

// Everything one export reuses from frame to frame.
struct Exporter {
  Session& session;
  const VideoExportConfig& config;
  views::Offscreen screen;
  EncoderPipe pipe;
  engine::DrawList list;
  views::Scene scene;
  views::Trail trail;
  const views::QField* field = nullptr;
  engine::Camera camera;
  int frames = 0;

  Exporter(Session& s, const VideoExportConfig& c) : session(s), config(c) {}

  // Composes the scene at pose (plus an optional card on top), renders it and queues it.
  bool frame(const engine::Pose& pose, const std::vector<std::string>* card, const Color& accent,
             CardPlace place, std::string& error) {
    views::captureScene(session, pose, scene);
    views::FrameContent content;
    content.map = &session.map();
    content.scene = &scene;
    content.trail = &trail;
    content.field = field;
    views::composeFrame(content, config.views, config.frame, config.style, camera, list);
    if (card) drawCard(*card, accent, place);
    screen.render(list, camera, config.style.background);
    std::vector<uint8_t> pixels = pipe.take();
    screen.read(pixels);
    ++frames;
    if (pipe.push(std::move(pixels))) return true;
    return pipe.close(error);  // reports the encoder's error
  }

  // A box of text lines; the first line is the title, in the accent colour.
  void drawCard(const std::vector<std::string>& lines, const Color& accent, CardPlace place) {
    const views::ViewStyle& st = config.style;
    list.setSpace(Space::kScreen);
    double w = camera.width(), h = camera.height();
    if (place == CardPlace::kCentre) list.rect(Vec2(0, 0), Vec2(w, h), Color::hex(0xFFFFFF, 0.55f));
    float big = st.px(st.titlePx * 1.3f), small = st.px(st.titlePx * 0.8f);
    double boxW = 0.0, boxH = 0.0;
    for (size_t i = 0; i < lines.size(); ++i) {
      Vec2 s = engine::DrawList::measureText(lines[i], i == 0 ? big : small,
                                             i == 0 ? FontStyle::kBold : FontStyle::kRegular);
      boxW = std::max(boxW, s.x());
      boxH += (i == 0 ? 1.5 * big : 1.45 * small);
    }
    double pad = st.px(2.0f * st.marginPx);
    double top = place == CardPlace::kCentre ? 0.5 * (h - boxH) - pad : st.px(st.marginPx);
    // Centred over the map (left of the legend panel), kept inside the frame.
    Vec2 lo, hi;
    views::mapBounds(session.map(), lo, hi);
    double cx = 0.5 * (camera.worldToScreen(lo).x() + camera.worldToScreen(hi).x());
    cx = std::clamp(cx, 0.5 * boxW + pad, std::max(0.5 * boxW + pad, w - 0.5 * boxW - pad));
    Vec2 a(cx - 0.5 * boxW - pad, top);
    Vec2 b(cx + 0.5 * boxW + pad, top + boxH + 2.0 * pad);
    list.rect(a, b, Color::hex(0xFFFFFF, 0.95f));
    list.rectOutline(a, b, accent, st.px(4.0f));
    double y = a.y() + pad;
    for (size_t i = 0; i < lines.size(); ++i) {
      float size = i == 0 ? big : small;
      list.text(Vec2(cx, y), lines[i], i == 0 ? accent : st.ink, size, Align::kTop,
                i == 0 ? FontStyle::kBold : FontStyle::kRegular);
      y += i == 0 ? 1.5 * big : 1.45 * small;
    }
  }
};

std::string poseText(const engine::Pose& p) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "start (%.2f m, %.2f m, %.0f°)", p.x, p.y,
                engine::radToDeg(p.theta));
  return buf;
}

// The pose a fraction t in [0, 1] of the way from a to b (heading along the shorter turn).
engine::Pose lerpPose(const engine::Pose& a, const engine::Pose& b, double t) {
  double dTheta = engine::wrapAngle(b.theta - a.theta);
  return engine::Pose{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y),
                      engine::wrapAngle(a.theta + t * dTheta)};
}

}  // namespace

bool exportVideo(Session& session, const VideoExportConfig& config, const std::string& path,
                 VideoExportResult& result, std::string& error, const VideoProgressFn& progress) {
  auto t0 = std::chrono::steady_clock::now();
  result = VideoExportResult{};
  const std::vector<engine::Pose>& starts = session.testStarts();
  if (config.episodes < 1) {
    error = "episodes: " + std::to_string(config.episodes) + " is not at least 1";
    return false;
  }
  if (starts.empty()) {
    error = "the session has no test starts (eval.starts is 0)";
    return false;
  }
  if (config.fps < 1 || config.framesPerAction < 1) {
    error = "fps and frames per action must be at least 1";
    return false;
  }
  if (config.width < 2 || config.height < 2 || config.width % 2 || config.height % 2) {
    error = "video size " + std::to_string(config.width) + "x" + std::to_string(config.height) +
            ": width and height must be even and at least 2";
    return false;
  }
  Exporter ex(session, config);
  if (!ex.screen.init(config.width, config.height, error)) return false;
  views::QFieldCache cache;
  if (config.views.q || config.views.decision) ex.field = &cache.get(session, config.field);
  {
    views::FrameContent content;
    content.map = &session.map();
    content.scene = &ex.scene;
    content.trail = &ex.trail;
    content.field = ex.field;
    views::captureScene(session, starts[0], ex.scene);
    ex.camera = views::frameCamera(content, config.views, config.width, config.height,
                                   config.style);
  }
  if (!ex.pipe.open(path, config.width, config.height, config.fps, error, config.video))
    return false;
  result.titleFrames = titleFrameCount(config);
  result.resultFrames = resultFrameCount(config);
  const TrainConfig& tc = session.config();
  const Color accent = Color::hex(0x1F4E9A);

  for (int e = 0; e < config.episodes; ++e) {
    VideoEpisode ep;
    ep.start = (config.firstStart + e) % static_cast<int>(starts.size());
    ep.startPose = starts[static_cast<size_t>(ep.start)];
    ex.trail.beginEpisode(Vec2(ep.startPose.x, ep.startPose.y));
    std::vector<std::string> card = {
        "Episode " + std::to_string(e + 1) + " of " + std::to_string(config.episodes),
        "map " + session.map().name + "   ·   " + tc.repr + ", " + tc.agent.method,
        "greedy policy, test start " + std::to_string(ep.start + 1) + ", " +
            poseText(ep.startPose)};
    for (int f = 0; f < result.titleFrames; ++f)
      if (!ex.frame(ep.startPose, &card, accent, CardPlace::kCentre, error)) return false;

    session.beginEpisode(false, &ep.startPose);
    StepInfo info;
    do {
      info = session.stepEpisode();
      ++ep.actions;
      // Frames k = 1..F of an action show the pose k/F of the way: the last one is the pose
      // the next decision is taken in.
      for (int k = 1; k <= config.framesPerAction; ++k) {
        double t = static_cast<double>(k) / config.framesPerAction;
        if (!ex.frame(lerpPose(info.before, info.after, t), nullptr, accent, CardPlace::kTop,
                      error))
          return false;
      }
      ex.trail.add(Vec2(info.after.x, info.after.y));
    } while (session.inEpisode() && (config.maxActions <= 0 || ep.actions < config.maxActions));
    ep.success = info.goal;
    ep.collision = info.collision;
    ep.timeout = info.timeout && !info.goal && !info.collision;
    ep.cut = session.inEpisode();

    const std::vector<std::string> end = outcomeCard(ep, e, config);
    Color endAccent = ep.success     ? Color::hex(0x2CA02C)
                      : ep.collision ? Color::hex(0xD62728)
                                     : Color::hex(0x6E6E6E);
    for (int f = 0; f < result.resultFrames; ++f)
      if (!ex.frame(info.after, &end, endAccent, CardPlace::kTop, error)) return false;
    result.episodes.push_back(ep);
    if (progress) progress(ep);
  }
  if (!ex.pipe.close(error)) return false;
  result.frames = ex.frames;
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return true;
}

}  // namespace lab
