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

int motionFrameCount(int actions, int framesPerAction, int actionsPerFrame) {
  if (actions <= 0) return 0;
  if (actionsPerFrame > 1) return (actions + actionsPerFrame - 1) / actionsPerFrame;
  return framesPerAction * actions;
}

bool fitPlayback(const VideoExportConfig& c, const std::vector<int>& actions, double seconds,
                 int& framesPerAction, int& actionsPerFrame) {
  const long frames = static_cast<long>(std::floor(seconds * c.fps + 1e-9));
  const long room =
      frames - static_cast<long>(actions.size()) * (titleFrameCount(c) + resultFrameCount(c));
  auto motion = [&](int f, int k) {
    long n = 0;
    for (int a : actions) n += motionFrameCount(a, f, k);
    return n;
  };
  if (c.actionsPerFrame <= 1)
    for (framesPerAction = std::max(1, c.framesPerAction); framesPerAction >= 1;
         --framesPerAction) {
      actionsPerFrame = 1;
      if (motion(framesPerAction, 1) <= room) return true;
    }
  framesPerAction = 1;
  long most = 2;
  for (int a : actions) most = std::max<long>(most, a);
  for (actionsPerFrame = std::max(2, c.actionsPerFrame); actionsPerFrame <= most; ++actionsPerFrame)
    if (motion(1, actionsPerFrame) <= room) return true;
  return false;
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
    views::captureScene(session.perception(), pose, scene);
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

namespace {

// One action of an episode as the video shows it: the poses around it and how many primitive
// actions it stood for (a decision of an evaluation trace can last several).
struct PlayedStep {
  engine::Pose before, after;
  int actions = 1;
};

// An episode to show: its record and its steps.
struct Played {
  VideoEpisode record;
  std::vector<PlayedStep> steps;
};

// The greedy episode from test start `start`, driven step-wise by the session (its own
// generator, as before fitSeconds and goalOnly existed).
Played stepwiseEpisode(Session& session, int start, int maxActions) {
  Played p;
  p.record.start = start;
  p.record.startPose = session.testStarts()[static_cast<size_t>(start)];
  session.beginEpisode(false, &p.record.startPose);
  StepInfo info;
  do {
    info = session.stepEpisode();
    ++p.record.actions;
    p.steps.push_back({info.before, info.after, 1});
  } while (session.inEpisode() && (maxActions <= 0 || p.record.actions < maxActions));
  p.record.success = info.goal;
  p.record.collision = info.collision;
  p.record.timeout = info.timeout && !info.goal && !info.collision;
  p.record.cut = session.inEpisode();
  return p;
}

// The greedy episodes of every test start exactly as Session::evaluate scores them (each start
// with its own generator), from its per-decision trace.
std::vector<Played> evaluatedEpisodes(const Session& session) {
  const std::vector<engine::Pose>& starts = session.testStarts();
  std::vector<Played> all(starts.size());
  for (size_t i = 0; i < starts.size(); ++i) {
    all[i].record.start = static_cast<int>(i);
    all[i].record.startPose = starts[i];
  }
  session.evaluate(starts, {}, [&](const EvalStep& s) {
    Played& p = all[s.start];
    p.steps.push_back({s.before, s.after, s.duration});
    p.record.actions = s.step + s.duration;
    p.record.success = s.goal;
    p.record.collision = s.collision;
    p.record.timeout = s.timeout;
  });
  return all;
}

// Why `config` cannot make a video of `session`, or "" if it can.
std::string configProblem(const Session& session, const VideoExportConfig& config) {
  if (config.episodes < 1)
    return "episodes: " + std::to_string(config.episodes) + " is not at least 1";
  if (session.testStarts().empty()) return "the session has no test starts (eval.starts is 0)";
  if (config.fps < 1 || config.framesPerAction < 1 || config.actionsPerFrame < 1)
    return "fps, frames per action and actions per frame must be at least 1";
  if (config.actionsPerFrame > 1 && config.framesPerAction > 1)
    return "a frame every " + std::to_string(config.actionsPerFrame) +
           " actions needs 1 frame per action, not " + std::to_string(config.framesPerAction);
  if (config.width < 2 || config.height < 2 || config.width % 2 || config.height % 2)
    return "video size " + std::to_string(config.width) + "x" + std::to_string(config.height) +
           ": width and height must be even and at least 2";
  return {};
}

// Cuts an evaluated episode after maxActions primitive actions (at the decision that passes
// it): it then counts as cut, neither success nor collision nor timeout.
void cutEpisode(Played& p, int maxActions) {
  p.record.actions = maxActions;
  p.record.cut = true;
  p.record.success = p.record.collision = p.record.timeout = false;
  int kept = 0, taken = 0;
  while (taken < maxActions) taken += p.steps[static_cast<size_t>(kept++)].actions;
  p.steps.resize(static_cast<size_t>(kept));
  p.record.actions = taken;
}

// The episodes first, then the pictures. With goalOnly or fitSeconds they are the evaluated
// episodes (their outcome and length must be known before the first frame); otherwise the
// session steps them with its own generator.
bool chooseEpisodes(Session& session, const VideoExportConfig& config, std::vector<Played>& shown,
                    VideoExportResult& result, std::string& error) {
  const int n = static_cast<int>(session.testStarts().size());
  if (!config.goalOnly && config.fitSeconds <= 0.0) {
    for (int e = 0; e < config.episodes; ++e)
      shown.push_back(stepwiseEpisode(session, (config.firstStart + e) % n, config.maxActions));
    return true;
  }
  std::vector<Played> all = evaluatedEpisodes(session);
  for (int i = 0; i < n && static_cast<int>(shown.size()) < config.episodes; ++i) {
    Played& p = all[static_cast<size_t>((config.firstStart + i) % n)];
    ++result.startsTried;
    if (config.maxActions > 0 && p.record.actions > config.maxActions)
      cutEpisode(p, config.maxActions);
    if (config.goalOnly && !p.record.success) continue;
    shown.push_back(std::move(p));
  }
  if (shown.empty()) {
    error = "no test start's greedy episode reaches the goal (" + std::to_string(n) + " tried)";
    return false;
  }
  return true;
}

// The playback of the chosen episodes: `config` with their number and, for fitSeconds, the
// frames per action or actions per frame that fit them into that length.
bool planPlayback(const VideoExportConfig& config, const std::vector<Played>& shown,
                  VideoExportConfig& c, std::string& error) {
  c = config;
  c.episodes = static_cast<int>(shown.size());
  if (c.fitSeconds <= 0.0) return true;
  std::vector<int> lengths;
  for (const Played& p : shown) lengths.push_back(p.record.actions);
  if (fitPlayback(c, lengths, c.fitSeconds, c.framesPerAction, c.actionsPerFrame)) return true;
  error = "the episodes do not fit into " + std::to_string(c.fitSeconds) +
          " s of video even at one frame per episode";
  return false;
}

// The offscreen target, the Q field (kept in `cache`), the camera framing the map, and the
// encoder writing `path`.
bool setUpExporter(Exporter& ex, views::QFieldCache& cache, const std::string& path,
                   std::string& error) {
  const VideoExportConfig& c = ex.config;
  if (!ex.screen.init(c.width, c.height, error)) return false;
  if (c.views.q || c.views.decision) ex.field = &cache.get(ex.session, c.field);
  views::FrameContent content;
  content.map = &ex.session.map();
  content.scene = &ex.scene;
  content.trail = &ex.trail;
  content.field = ex.field;
  views::captureScene(ex.session.perception(), ex.session.testStarts()[0], ex.scene);
  ex.camera = views::frameCamera(content, c.views, c.width, c.height, c.style);
  return ex.pipe.open(path, c.width, c.height, c.fps, error, c.video);
}

// The title card of episode e (0-based): which episode, map, representation, start, speed.
std::vector<std::string> titleCard(const Session& session, const VideoExportConfig& c,
                                   const VideoEpisode& ep, int e) {
  const TrainConfig& tc = session.config();
  const std::string speed =
      c.actionsPerFrame > 1
          ? "fast forward: a frame every " + std::to_string(c.actionsPerFrame) + " actions"
          : std::to_string(c.framesPerAction) + " frame" + (c.framesPerAction > 1 ? "s" : "") +
                " per action";
  return {
      "Episode " + std::to_string(e + 1) + " of " + std::to_string(c.episodes),
      "map " + session.map().name + "   ·   " + rl::observerName(tc.repr) + ", " +
          rl::methodName(tc.agent.method),
      "greedy policy, test start " + std::to_string(ep.start + 1) + ", " + poseText(ep.startPose),
      speed + (c.goalOnly ? "   ·   test starts whose episode reaches the goal" : "")};
}

// The frames of an episode's motion, extending the trail action by action.
bool playSteps(Exporter& ex, const Played& p, const Color& accent, std::string& error) {
  const VideoExportConfig& c = ex.config;
  int done = 0;
  for (size_t i = 0; i < p.steps.size(); ++i) {
    const PlayedStep& st = p.steps[i];
    const int before = done;
    done += st.actions;
    if (c.actionsPerFrame > 1) {
      // A frame whenever the count passes a multiple of k, and after the last action.
      if (done / c.actionsPerFrame > before / c.actionsPerFrame || i + 1 == p.steps.size())
        if (!ex.frame(st.after, nullptr, accent, CardPlace::kTop, error)) return false;
    } else {
      // Frames k = 1..F of an action show the pose k/F of the way: the last one is the pose
      // the next decision is taken in.
      const int frames = c.framesPerAction * st.actions;
      for (int k = 1; k <= frames; ++k)
        if (!ex.frame(lerpPose(st.before, st.after, static_cast<double>(k) / frames), nullptr,
                      accent, CardPlace::kTop, error))
          return false;
    }
    ex.trail.add(Vec2(st.after.x, st.after.y));
  }
  return true;
}

// Episode e (0-based): its title card, its motion, its outcome card.
bool playEpisode(Exporter& ex, const Played& p, int e, const VideoExportResult& result,
                 std::string& error) {
  const VideoEpisode& ep = p.record;
  const Color accent = Color::hex(0x1F4E9A);
  ex.trail.beginEpisode(Vec2(ep.startPose.x, ep.startPose.y));
  const std::vector<std::string> card = titleCard(ex.session, ex.config, ep, e);
  for (int f = 0; f < result.titleFrames; ++f)
    if (!ex.frame(ep.startPose, &card, accent, CardPlace::kCentre, error)) return false;
  if (!playSteps(ex, p, accent, error)) return false;
  const std::vector<std::string> end = outcomeCard(ep, e, ex.config);
  Color endAccent = ep.success     ? Color::hex(0x2CA02C)
                    : ep.collision ? Color::hex(0xD62728)
                                   : Color::hex(0x6E6E6E);
  const engine::Pose last = p.steps.empty() ? ep.startPose : p.steps.back().after;
  for (int f = 0; f < result.resultFrames; ++f)
    if (!ex.frame(last, &end, endAccent, CardPlace::kTop, error)) return false;
  return true;
}

}  // namespace

bool exportVideo(Session& session, const VideoExportConfig& config, const std::string& path,
                 VideoExportResult& result, std::string& error, const VideoProgressFn& progress) {
  auto t0 = std::chrono::steady_clock::now();
  result = VideoExportResult{};
  const std::string problem = configProblem(session, config);
  if (!problem.empty()) {
    error = problem;
    return false;
  }
  std::vector<Played> shown;
  if (!chooseEpisodes(session, config, shown, result, error)) return false;
  VideoExportConfig c;
  if (!planPlayback(config, shown, c, error)) return false;
  result.framesPerAction = c.framesPerAction;
  result.actionsPerFrame = c.actionsPerFrame;

  Exporter ex(session, c);
  views::QFieldCache cache;
  if (!setUpExporter(ex, cache, path, error)) return false;
  result.titleFrames = titleFrameCount(c);
  result.resultFrames = resultFrameCount(c);
  for (int e = 0; e < c.episodes; ++e) {
    const Played& p = shown[static_cast<size_t>(e)];
    if (!playEpisode(ex, p, e, result, error)) return false;
    result.episodes.push_back(p.record);
    if (progress) progress(p.record);
  }
  if (!ex.pipe.close(error)) return false;
  result.frames = ex.frames;
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return true;
}

}  // namespace lab
