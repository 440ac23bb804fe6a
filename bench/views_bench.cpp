// The views on the default office (maps/office.json) at 1280 x 720 on llvmpipe: one frame with
// all views on (map, robot with trail, perception, RLPR, Q field, decision states; the Q field
// sampled once and cached), target <= 10 ms; sampling the Q field itself (the cached part); and
// video export of a greedy episode including H.264 encoding, target >= 30 frames/s.
// Run: LP_NUM_THREADS=0 build/<dir>/bench/views_bench --benchmark_repetitions=5 (0: llvmpipe
// rasterises on the calling thread, so the numbers do not depend on other processes' load as
// much; the proc_cpu_ms counters include every thread). RLPR_BENCH_PNG=frame.png saves the
// measured all-views frame (no MSAA).
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <ctime>
#include <filesystem>

#include "app/lab/training.h"
#include "app/lab/video_export.h"
#include "app/lab/views/frame.h"
#include "app/lab/views/offscreen.h"
#include "engine/render/image.h"

namespace lab::views {
namespace {

constexpr int kW = 1280, kH = 720;

// The default office with an agent filled by hand (values rising towards the goal, as a trained
// agent's do), so the Q field has known cells, arrows and decision states everywhere.
struct Office {
  std::unique_ptr<Session> session;
  std::string error;

  Office() {
    engine::Map map;
    TrainConfig config;
    config.episodes = 0;
    config.eval.starts = 20;
    config.episode.maxSteps = 60;  // bounds the exported episode
    if (!loadConfigMap(config.map, map, error)) return;
    session = startRun(map, config, error);
    if (!session) return;
    const engine::Vec2 goal = map.goals[0].kind == engine::Region::Kind::kDisc
                                  ? map.goals[0].center
                                  : map.goals[0].polygon[0];
    engine::Percept percept;
    rl::Observation obs;
    Vec2 lo, hi;
    mapBounds(map, lo, hi);
    for (double y = lo.y() + 0.125; y < hi.y(); y += 0.25)
      for (double x = lo.x() + 0.125; x < hi.x(); x += 0.25)
        for (int h = 0; h < 12; ++h) {
          double theta = 2.0 * engine::kPi * h / 12;
          session->perception().observeAt(engine::Pose{x, y, theta}, percept, obs);
          double bearing = std::atan2(goal.y() - y, goal.x() - x);
          double q[3];
          for (int a = 0; a < 3; ++a) {
            double dir = theta + (a == 0 ? 0.0 : a == 1 ? 0.52 : -0.52);
            q[a] = 100.0 * std::pow(0.98, (goal - engine::Vec2(x, y)).norm() / 0.25) +
                   5.0 * std::cos(dir - bearing);
          }
          session->agent().setQValues(obs, q, 5);
        }
  }
};

Office& office() {
  static Office o;
  return o;
}

// CPU time of the whole process in milliseconds: Google Benchmark's CPU column counts only the
// benchmark's own thread, but llvmpipe rasterises (LP_NUM_THREADS > 0) and the video export
// encodes on other threads. This counter is what a frame costs the machine.
double processCpuMs() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

void BM_QFieldSample(benchmark::State& state) {
  Office& o = office();
  if (!o.session) return state.SkipWithError(o.error.c_str());
  QField field;
  for (auto _ : state) sampleQField(*o.session, QFieldConfig{}, field);
  state.counters["cells"] = static_cast<double>(field.cells.size());
  state.counters["known"] = field.known;
}
BENCHMARK(BM_QFieldSample)->Unit(benchmark::kMillisecond)->UseRealTime();

// One live frame: sense at the pose, compose all views, render, read back; arguments: MSAA
// samples (0: edges anti-aliased by feathering only) and the views (127: all; without the
// legend bit 64 the map fills the whole width, so 63 and 17 shade more pixels than 127).
void BM_AllViewsFrame(benchmark::State& state) {
  Office& o = office();
  if (!o.session) return state.SkipWithError(o.error.c_str());
  Offscreen screen;
  std::string error;
  if (!screen.init(kW, kH, error, static_cast<int>(state.range(0))))
    return state.SkipWithError(error.c_str());
  QFieldCache cache;
  const QField& field = cache.get(*o.session, QFieldConfig{});
  // Argument 1 selects the views: bit 0 map, 1 robot, 2 perception, 3 rlpr, 4 q, 5 decision,
  // 6 legend panel.
  auto bit = [&](int b) { return (state.range(1) >> b & 1) != 0; };
  ViewSet views{bit(0), bit(1), bit(2), bit(3), bit(4), bit(5), bit(6)};
  Scene scene;
  Trail trail;
  engine::Pose pose = o.session->testStarts()[0];
  trail.beginEpisode(Vec2(pose.x, pose.y));
  for (int k = 1; k < 200; ++k)
    trail.add(Vec2(pose.x + 0.02 * k, pose.y + 0.3 * std::sin(0.1 * k)));
  FrameContent content;
  content.map = &o.session->map();
  content.scene = &scene;
  content.trail = &trail;
  content.field = &field;
  ViewStyle style;
  captureScene(o.session->perception(), pose, scene);
  engine::Camera camera = frameCamera(content, views, kW, kH, style);
  engine::DrawList list;
  std::vector<uint8_t> rgba;
  double t = 0.0;
  double cpu0 = processCpuMs();
  for (auto _ : state) {
    engine::Pose p{pose.x + 0.3 * std::sin(t), pose.y, pose.theta + t};
    t += 0.05;
    captureScene(o.session->perception(), p, scene);
    composeFrame(content, views, FrameConfig{}, style, camera, list);
    screen.render(list, camera, style.background);
    screen.read(rgba);
  }
  state.counters["proc_cpu_ms"] =
      benchmark::Counter(processCpuMs() - cpu0, benchmark::Counter::kAvgIterations);
  state.counters["commands"] = static_cast<double>(list.commands().size());
  state.counters["vertices"] = screen.renderer().stats().vertices;
  state.counters["triangles"] = screen.renderer().stats().indices / 3;
  state.counters["calls"] = screen.renderer().stats().drawCalls;
  const bool allViewsNoMsaa = state.range(0) == 0 && state.range(1) == 127;
  if (const char* png = std::getenv("RLPR_BENCH_PNG"); png && allViewsNoMsaa)
    engine::writePng(png, kW, kH, rgba, error);
}
BENCHMARK(BM_AllViewsFrame)
    ->Args({0, 127})
    ->Args({4, 127})
    ->Args({0, 1})
    ->Args({0, 17})
    ->Args({0, 33})
    ->Args({0, 15})
    ->Args({0, 64})
    ->Args({0, 63})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// Video export of greedy episodes (title card, 4 frames per action, outcome) with the default
// views; frames/s includes sensing, composing, rendering, read-back and H.264 encoding.
void BM_VideoExport(benchmark::State& state) {
  Office& o = office();
  if (!o.session) return state.SkipWithError(o.error.c_str());
  VideoExportConfig vc;
  vc.episodes = 2;
  std::string path = (std::filesystem::temp_directory_path() / "rlpr_views_bench.mp4").string();
  std::string error;
  int frames = 0;
  double seconds = 0.0;
  double cpu0 = processCpuMs();
  for (auto _ : state) {
    VideoExportResult r;
    if (!exportVideo(*o.session, vc, path, r, error)) return state.SkipWithError(error.c_str());
    frames += r.frames;
    seconds += r.seconds;
  }
  std::filesystem::remove(path);
  state.counters["frames"] = frames;
  state.counters["frames_per_s"] = seconds > 0.0 ? frames / seconds : 0.0;
  state.counters["proc_cpu_ms_per_frame"] = frames > 0 ? (processCpuMs() - cpu0) / frames : 0.0;
}
BENCHMARK(BM_VideoExport)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

}  // namespace
}  // namespace lab::views

BENCHMARK_MAIN();
