#include "app/lab/compare_video.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>

#include "app/lab/version.h"
#include "app/lab/views/offscreen.h"
#include "app/lab/views/plot_view.h"
#include "app/lab/views/robot_view.h"
#include "app/lab/views/scene.h"
#include "app/lab/views/view_common.h"
#include "engine/render/draw_list.h"
#include "rl/table_io.h"

namespace lab {

using engine::Color;
using engine::Vec2;

views::Series successCurve(const std::vector<EpisodeRecord>& records, int window, int step,
                           const std::string& label) {
  views::Series s;
  s.label = label;
  const size_t n = records.size();
  if (n == 0) return s;
  std::vector<double> prefix(n + 1, 0.0);
  for (size_t i = 0; i < n; ++i) prefix[i + 1] = prefix[i] + (records[i].success ? 1.0 : 0.0);
  const size_t every = static_cast<size_t>(std::max(1, step));
  for (size_t end = std::min(n, every);; end = std::min(n, end + every)) {
    const size_t w = std::min(end, static_cast<size_t>(std::max(1, window)));
    s.x.push_back(records[end - 1].episode);
    s.y.push_back((prefix[end] - prefix[end - w]) / static_cast<double>(w));
    if (end == n) break;
  }
  return s;
}

namespace {

// One side while it learns: its session, the path of its latest episode and where it ended.
struct Learner {
  std::string label;
  std::unique_ptr<Session> session;
  views::Trail trail{views::TrailConfig{}};
  engine::Pose last;
  std::vector<EpisodeRecord>* records = nullptr;

  // The next `n` learning episodes; the last one step by step, for its path.
  void learn(int n) {
    for (int k = 0; k + 1 < n; ++k) records->push_back(session->trainEpisode());
    if (n < 1) return;
    EpisodeRecord r;
    r.epsilon = session->agent().epsilon();
    session->beginEpisode(true);
    engine::Pose p = session->pose();
    trail.clear();
    trail.beginEpisode(Vec2(p.x, p.y));
    double ret = 0.0;
    int steps = 0;
    for (;;) {
      StepInfo info = session->stepEpisode();
      ret += info.reward;
      ++steps;
      trail.add(Vec2(info.after.x, info.after.y));
      last = info.after;
      if (!info.done()) continue;
      r.success = info.goal;
      r.collision = info.collision;
      break;
    }
    r.episode = session->episodesDone();
    r.ret = ret;
    r.steps = steps;
    r.statesSeen = session->agent().distinctObservations();
    records->push_back(r);
  }
};

// Renders the pieces of a frame and puts them together in one RGBA image.
struct Composer {
  const CompareVideoConfig& config;
  views::Offscreen screen;
  engine::DrawList list;
  views::Scene scene;
  std::vector<uint8_t> piece;
  std::vector<uint8_t> frame;
  int panelW = 0, panelH = 0, curveH = 0;

  explicit Composer(const CompareVideoConfig& c) : config(c) {
    panelW = c.width / 2;
    curveH = std::max(2, static_cast<int>(std::lround(c.height * c.curveShare)));
    panelH = c.height - curveH;
    frame.assign(static_cast<size_t>(c.width) * static_cast<size_t>(c.height) * 4, 255);
  }

  bool init(std::string& error) { return screen.init(panelW, panelH, error); }

  // Copies the last rendered piece (w x h) into the frame at (x, y).
  void place(int x, int y, int w, int h) {
    screen.read(piece);
    for (int row = 0; row < h; ++row) {
      const uint8_t* src = piece.data() + static_cast<size_t>(row) * static_cast<size_t>(w) * 4;
      uint8_t* dst =
          frame.data() + (static_cast<size_t>(y + row) * static_cast<size_t>(config.width) +
                          static_cast<size_t>(x)) *
                             4;
      std::copy(src, src + static_cast<size_t>(w) * 4, dst);
    }
  }

  // One side's map with its latest episode's path, the robot where it ended, and a caption.
  void panel(int i, const Learner& l) {
    const views::ViewStyle& st = config.style;
    screen.resize(panelW, panelH);
    views::captureScene(l.session->perception(), l.last, scene);
    views::FrameContent content;
    content.map = &l.session->map();
    content.scene = &scene;
    content.trail = &l.trail;
    views::ViewSet v{};
    v.map = true;
    v.robot = true;
    v.legend = false;
    const double top = st.px(st.titlePx) * 2.0 + st.px(st.marginPx);
    engine::Camera cam =
        views::fitMapCamera(l.session->map(), panelW, panelH - static_cast<int>(top), 0.0, st);
    cam = engine::Camera(cam.center() + Vec2(0.0, top / 2.0 / cam.zoom()), cam.zoom(), panelW,
                         panelH);
    views::composeFrame(content, v, config.frame, st, cam, list);
    list.setSpace(engine::Space::kScreen);
    const Color col = views::seriesColor(i);
    const double m = st.px(st.marginPx);
    const float big = st.px(st.titlePx);
    list.rect(Vec2(m, m), Vec2(m + big * 0.8, m + big * 0.8), col);
    list.text(Vec2(m + big * 1.2, m), l.label, st.ink, big, engine::Align::kTopLeft,
              engine::FontStyle::kBold);
    const std::string line = "episode " + std::to_string(l.session->episodesDone());
    list.text(Vec2(m + big * 1.2, m + 1.3 * big), line, st.ink, st.px(st.captionPx),
              engine::Align::kTopLeft, engine::FontStyle::kRegular);
    screen.render(list, cam, st.background);
    place(i * panelW, 0, panelW, panelH);
  }

  // The success curves of both sides so far, over the whole run's episode axis.
  void curves(const std::array<Learner, 2>& learners, int episodes, int step) {
    screen.resize(config.width, curveH);
    views::Plot plot;
    plot.title = "success rate of the learning episodes (moving average of " +
                 std::to_string(config.window) + ")";
    plot.yLabel = "success";
    plot.unitRange = true;
    for (const Learner& l : learners) {
      views::Series s = successCurve(*l.records, config.window, step, l.label);
      // Gaps at episode 0 and the last episode: the axis spans the whole run from the start.
      s.x.insert(s.x.begin(), 0.0);
      s.y.insert(s.y.begin(), std::numeric_limits<double>::quiet_NaN());
      s.x.push_back(episodes);
      s.y.push_back(std::numeric_limits<double>::quiet_NaN());
      plot.series.push_back(std::move(s));
    }
    list.clear();
    list.setSpace(engine::Space::kScreen);
    views::drawPlot(plot, Vec2(0, 0), Vec2(config.width, curveH), config.style, list);
    engine::Camera cam(Vec2::Zero(), 1.0, config.width, curveH);
    screen.render(list, cam, config.style.background);
    place(0, panelH, config.width, curveH);
  }

  // A dark line between the two maps.
  void divider() {
    const int w = std::max(2, static_cast<int>(std::lround(config.style.px(2.0f))));
    for (int y = 0; y < panelH; ++y)
      for (int x = panelW - w / 2; x < panelW - w / 2 + w; ++x) {
        uint8_t* p = frame.data() + (static_cast<size_t>(y) * static_cast<size_t>(config.width) +
                                     static_cast<size_t>(x)) *
                                        4;
        p[0] = p[1] = p[2] = 40;
        p[3] = 255;
      }
  }
};

// The first replayed episode from `from` on that differs from the run's own record.
bool checkReplay(const CompareSide& side, const std::vector<EpisodeRecord>& replayed, size_t from,
                 std::string& error) {
  for (size_t e = from; e < replayed.size() && e < side.expected.size(); ++e) {
    const EpisodeRecord& a = replayed[e];
    const EpisodeRecord& b = side.expected[e];
    if (a.steps == b.steps && a.success == b.success && a.collision == b.collision) continue;
    error = side.expectedSource + ": episode " + std::to_string(b.episode) + " took " +
            std::to_string(b.steps) + " steps (" + (b.success ? "goal" : "no goal") +
            ") but replays with " + std::to_string(a.steps) + " (" +
            (a.success ? "goal" : "no goal") +
            "): the run did not learn from nothing with this configuration (a transfer or a "
            "SITSA run?), so it cannot be replayed";
    return false;
  }
  return true;
}

bool checkConfig(const CompareVideoConfig& c, std::string& error) {
  if (c.width < 64 || c.height < 64 || c.width % 4 || c.height % 2) {
    error = "video size " + std::to_string(c.width) + "x" + std::to_string(c.height) +
            ": the width must be a multiple of 4 and the height even, both at least 64";
    return false;
  }
  if (c.fps < 1 || !(c.seconds > 0.0) || c.holdSeconds < 0.0) {
    error = "fps must be at least 1, seconds above 0 and the hold not negative";
    return false;
  }
  if (!(c.curveShare > 0.1 && c.curveShare < 0.7)) {
    error = "curve share must lie in (0.1, 0.7)";
    return false;
  }
  return true;
}

// A session per side, labelled by the side or by its representation and learner.
bool startLearners(const std::array<CompareSide, 2>& sides, CompareVideoResult& result,
                   std::array<Learner, 2>& learners, std::string& error) {
  for (size_t i = 0; i < 2; ++i) {
    Learner& l = learners[i];
    l.records = &result.records[i];
    l.session = startRun(sides[i].map, sides[i].config, error);
    if (l.session && !sides[i].startTable.empty()) {
      auto start = rl::loadAgent(sides[i].startTable, l.session->agent().schema(), version(), error);
      if (start) l.session->setAgent(std::move(start));
      else l.session.reset();
    }
    if (!l.session) {
      error = (sides[i].label.empty() ? rl::observerName(sides[i].config.repr) : sides[i].label) +
              ": " + error;
      return false;
    }
    const TrainConfig& tc = l.session->config();
    l.label = sides[i].label;
    if (l.label.empty()) {
      l.label = std::string(rl::observerName(tc.repr)) + " · " + rl::methodName(tc.agent.method);
      if (!sides[i].startTable.empty()) l.label += ", from a learned table";
    }
    result.labels[i] = l.label;
    learners[i].last = learners[i].session->pose();
  }
  return true;
}

// Success rate over the last `window` records.
double recentSuccess(const std::vector<EpisodeRecord>& r, int window) {
  const size_t k = std::min(r.size(), static_cast<size_t>(std::max(1, window)));
  size_t s = 0;
  for (size_t j = r.size() - k; j < r.size(); ++j) s += r[j].success ? 1 : 0;
  return k > 0 ? static_cast<double>(s) / static_cast<double>(k) : 0.0;
}

}  // namespace

bool exportCompareVideo(const std::array<CompareSide, 2>& sides, const CompareVideoConfig& config,
                        const std::string& path, CompareVideoResult& result, std::string& error,
                        const CompareProgressFn& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  result = CompareVideoResult{};
  if (!checkConfig(config, error)) return false;
  std::array<Learner, 2> learners;
  if (!startLearners(sides, result, learners, error)) return false;
  const int episodes = config.episodes > 0
                           ? config.episodes
                           : std::max(sides[0].config.episodes, sides[1].config.episodes);
  if (episodes < 1) {
    error = "episodes: " + std::to_string(episodes) + " is not at least 1";
    return false;
  }
  // Frame k shows episode round(k N / F): F frames for the wanted seconds (N if fewer).
  const int wanted = std::max(1, static_cast<int>(std::lround(config.seconds * config.fps)));
  const int frames = std::min(wanted, episodes);
  result.episodes = episodes;
  result.episodesPerFrame = static_cast<double>(episodes) / frames;
  Composer c(config);
  if (!c.init(error)) return false;
  engine::VideoEncoder encoder;
  if (!encoder.open(path, config.width, config.height, config.fps, error, config.video))
    return false;
  // Curve points every few frames' worth of episodes: at most about 400 per curve.
  const int curveStep =
      std::max(static_cast<int>(std::ceil(result.episodesPerFrame)), (episodes + 399) / 400);
  int done = 0;
  for (int k = 1; k <= frames; ++k) {
    const int n = static_cast<int>(static_cast<long long>(episodes) * k / frames) - done;
    for (size_t i = 0; i < 2; ++i) {
      learners[i].learn(n);
      if (!checkReplay(sides[i], result.records[i], static_cast<size_t>(done), error)) return false;
    }
    done += n;
    for (int i = 0; i < 2; ++i) c.panel(i, learners[static_cast<size_t>(i)]);
    c.divider();
    c.curves(learners, episodes, curveStep);
    if (!encoder.addFrame(c.frame.data(), error)) return false;
    ++result.learningFrames;
    if (progress) progress(done, result);
  }
  const int hold = static_cast<int>(std::lround(config.holdSeconds * config.fps));
  for (int k = 0; k < hold; ++k)
    if (!encoder.addFrame(c.frame.data(), error)) return false;
  if (!encoder.close(error)) return false;
  result.frames = result.learningFrames + hold;
  for (size_t i = 0; i < 2; ++i)
    result.finalSuccess[i] = recentSuccess(result.records[i], config.window);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return true;
}

}  // namespace lab
