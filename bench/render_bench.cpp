// Frame cost of a realistic live view at 1280 x 720: a few hundred wall lines, 13 translucent
// RLPR sectors, a few hundred rays and arrows, a 4 000-cell heat map and 50 labels; rendered
// and read back on llvmpipe (target <= 10 ms), and exported to H.264 (target >= 30 frames/s).
// Run: build/<dir>/bench/render_bench (or --benchmark_filter=Video); RLPR_BENCH_PNG=frame.png
// also saves the measured frame to look at.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <random>

#include "base/random.h"
#include "engine/render/egl_context.h"
#include "engine/render/image.h"
#include "engine/render/renderer.h"
#include "engine/render/tessellator.h"
#include "engine/video/video_encoder.h"

namespace engine {
namespace {

constexpr int kW = 1280, kH = 720;
constexpr double kMapW = 20.0, kMapH = 12.0;

struct Walls {
  std::vector<std::pair<Vec2, Vec2>> segments;
  std::vector<Color> colors;
};

// An office-like floor: an outer wall, room walls on a grid with doorway gaps.
Walls makeWalls() {
  std::mt19937_64 rng(7);
  auto u = [&rng] { return base::uniform01(rng); };
  Walls w;
  auto add = [&](Vec2 a, Vec2 b) {
    w.segments.emplace_back(a, b);
    w.colors.push_back(u() < 0.2 ? Color::hex(0xE6194B) : Color::rgb8(40, 40, 48));
  };
  for (int i = 0; i < 40; ++i) {
    add(Vec2(i * 0.5, 0), Vec2(i * 0.5 + 0.5, 0));
    add(Vec2(i * 0.5, kMapH), Vec2(i * 0.5 + 0.5, kMapH));
  }
  for (int i = 0; i < 24; ++i) {
    add(Vec2(0, i * 0.5), Vec2(0, i * 0.5 + 0.5));
    add(Vec2(kMapW, i * 0.5), Vec2(kMapW, i * 0.5 + 0.5));
  }
  for (int gx = 1; gx < 8; ++gx)
    for (int k = 0; k < 12; ++k)
      if (u() > 0.15) add(Vec2(gx * 2.5, k), Vec2(gx * 2.5, k + 0.9));
  for (int gy = 1; gy < 4; ++gy)
    for (int k = 0; k < 20; ++k)
      if (u() > 0.15) add(Vec2(k, gy * 3.0), Vec2(k + 0.9, gy * 3.0));
  return w;
}

// One frame of the live view with the robot at parameter t (it drives along the corridor).
void buildScene(const Walls& walls, double t, DrawList& dl) {
  dl.clear();
  // Heat map: 80 x 50 tiles of a value that varies smoothly over the floor.
  for (int i = 0; i < 80; ++i)
    for (int j = 0; j < 50; ++j) {
      float v = static_cast<float>(0.5 + 0.5 * std::sin(i * 0.21 + t) * std::cos(j * 0.17));
      dl.tile(Vec2(i * 0.25, j * 0.24), Vec2(i * 0.25 + 0.25, j * 0.24 + 0.24),
              Color::lerp(Color::rgb8(30, 40, 140), Color::rgb8(250, 210, 50), v).withAlpha(0.6f));
    }
  for (size_t k = 0; k < walls.segments.size(); ++k)
    dl.line(walls.segments[k].first, walls.segments[k].second, walls.colors[k], 3.0f,
            LineCap::kRound);
  const Vec2 robot(2.0 + 16.0 * (0.5 + 0.5 * std::sin(t)), 4.5);
  const double heading = t;
  // 13 RLPR sectors as translucent polygons around the robot.
  const double b = 0.2, dn = 0.5, far = 2.5;
  const double xs[] = {-far, -b, b, b + dn, far}, ys[] = {-far, -b, b, far};
  auto rot = [&](double x, double y) {
    return Vec2(robot.x() + std::cos(heading) * x - std::sin(heading) * y,
                robot.y() + std::sin(heading) * x + std::cos(heading) * y);
  };
  int sector = 0;
  for (int i = 0; i < 4 && sector < 13; ++i)
    for (int j = 0; j < 3 && sector < 13; ++j, ++sector) {
      const std::vector<Vec2> quad = {rot(xs[i], ys[j]), rot(xs[i + 1], ys[j]),
                                      rot(xs[i + 1], ys[j + 1]), rot(xs[i], ys[j + 1])};
      dl.polygon(quad, Color::hex(0x3CB44B + 0x101010 * static_cast<uint32_t>(sector), 0.25f));
    }
  dl.polygon(std::vector<Vec2>{rot(b, -b), rot(far, -b), rot(far, b), rot(b, b)},
             Color::hex(0x911EB4, 0.25f));
  // 300 rays and 60 Q-value arrows.
  for (int k = 0; k < 300; ++k) {
    double a = heading + k * 2.0 * 3.14159265 / 300.0;
    dl.line(robot, robot + 1.5 * Vec2(std::cos(a), std::sin(a)), Color::hex(0xF58231, 0.5f), 1.0f);
  }
  for (int k = 0; k < 60; ++k) {
    Vec2 p(1.0 + (k % 15) * 1.2, 1.0 + (k / 15) * 2.7);
    dl.arrow(p, p + 0.5 * Vec2(std::cos(k + t), std::sin(k + t)), Color::rgb8(20, 20, 20), 1.5f,
             8.0f);
  }
  dl.disc(robot, 0.2, Color::hex(0xE6194B));
  dl.arrow(robot, rot(0.35, 0), colors::kWhite, 2.0f, 7.0f);
  // 50 labels: room names in the world, a legend and captions in screen space.
  char buf[64];
  for (int k = 0; k < 40; ++k) {
    std::snprintf(buf, sizeof buf, "room %d  Q=%.2f", k, 0.01 * k);
    dl.text(Vec2(1.25 + (k % 8) * 2.5, 1.5 + (k / 8) * 2.4), buf, Color::rgb8(10, 10, 10), 13.0f,
            Align::kCenter);
  }
  dl.setSpace(Space::kScreen);
  dl.rect(Vec2(kW - 260, 10), Vec2(kW - 10, 180), Color::rgb8(255, 255, 255, 220));
  for (int k = 0; k < 10; ++k) {
    std::snprintf(buf, sizeof buf, "ψ_S bit %d: %s  ε=0.15", k, k % 2 ? "1" : "0");
    dl.text(Vec2(kW - 250, 18 + 16 * k), buf, Color::rgb8(0, 0, 0), 14.0f);
  }
}

struct Gl {
  EglContext context;
  std::string error;
  Gl() { context.create(error); }
};

Gl& gl() {
  static Gl g;
  return g;
}

void BM_TessellateScene(benchmark::State& state) {
  GlyphAtlas atlas;
  std::string error;
  if (!atlas.build(GlyphAtlasConfig{}, error)) return state.SkipWithError(error.c_str());
  Tessellator tess(atlas);
  const Walls walls = makeWalls();
  DrawList dl;
  Mesh mesh;
  Camera cam;
  cam.fit(Vec2(0, 0), Vec2(kMapW, kMapH), kW, kH, 20.0);
  double t = 0.0;
  for (auto _ : state) {
    buildScene(walls, t += 0.01, dl);
    tess.run(dl, cam, kW, kH, mesh);
    benchmark::DoNotOptimize(mesh.indices.data());
  }
  state.counters["commands"] = static_cast<double>(dl.commands().size());
  state.counters["vertices"] = static_cast<double>(mesh.vertices.size());
  state.counters["triangles"] = static_cast<double>(mesh.indices.size() / 3);
}
BENCHMARK(BM_TessellateScene)->Unit(benchmark::kMillisecond);

// Build + tessellate + draw + read back one frame; the argument is the MSAA sample count.
void BM_RenderAndReadBack(benchmark::State& state) {
  if (!gl().context.valid()) return state.SkipWithError(gl().error.c_str());
  RendererConfig cfg;
  cfg.samples = static_cast<int>(state.range(0));
  Renderer renderer(cfg);
  std::string error;
  if (!renderer.init(error)) return state.SkipWithError(error.c_str());
  renderer.resize(kW, kH);
  const Walls walls = makeWalls();
  DrawList dl;
  Camera cam;
  cam.fit(Vec2(0, 0), Vec2(kMapW, kMapH), kW, kH, 20.0);
  std::vector<uint8_t> rgba;
  double t = 0.0;
  for (auto _ : state) {
    buildScene(walls, t += 0.01, dl);
    renderer.render(dl, cam, colors::kWhite);
    renderer.readPixels(rgba);
    benchmark::DoNotOptimize(rgba.data());
  }
  state.counters["drawCalls"] = renderer.stats().drawCalls;
  state.counters["samples"] = renderer.samples();
  if (const char* png = std::getenv("RLPR_BENCH_PNG"); png != nullptr && !rgba.empty())
    writePng(png, kW, kH, rgba, error);
}
BENCHMARK(BM_RenderAndReadBack)->Arg(0)->Arg(4)->Unit(benchmark::kMillisecond)->UseRealTime();

// The same frame, then H.264 encoding (libx264 veryfast, crf 20): frames per second of export.
void BM_VideoExport(benchmark::State& state) {
  if (!gl().context.valid()) return state.SkipWithError(gl().error.c_str());
  Renderer renderer;
  std::string error;
  if (!renderer.init(error)) return state.SkipWithError(error.c_str());
  renderer.resize(kW, kH);
  const std::string path =
      (std::filesystem::temp_directory_path() / "rlpr_render_bench.mp4").string();
  VideoEncoder enc;
  if (!enc.open(path, kW, kH, 30, error)) return state.SkipWithError(error.c_str());
  const Walls walls = makeWalls();
  DrawList dl;
  Camera cam;
  cam.fit(Vec2(0, 0), Vec2(kMapW, kMapH), kW, kH, 20.0);
  std::vector<uint8_t> rgba;
  double t = 0.0;
  for (auto _ : state) {
    buildScene(walls, t += 0.05, dl);
    renderer.render(dl, cam, colors::kWhite);
    renderer.readPixels(rgba);
    if (!enc.addFrame(rgba.data(), error)) return state.SkipWithError(error.c_str());
  }
  state.SetItemsProcessed(state.iterations());
  if (!enc.close(error)) state.SkipWithError(error.c_str());
  std::filesystem::remove(path);
}
BENCHMARK(BM_VideoExport)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(3.0);

// Encoding alone, cycling through 30 pre-rendered frames of the scene (the share of x264).
void BM_VideoEncodeOnly(benchmark::State& state) {
  if (!gl().context.valid()) return state.SkipWithError(gl().error.c_str());
  Renderer renderer;
  std::string error;
  if (!renderer.init(error)) return state.SkipWithError(error.c_str());
  renderer.resize(kW, kH);
  const Walls walls = makeWalls();
  DrawList dl;
  Camera cam;
  cam.fit(Vec2(0, 0), Vec2(kMapW, kMapH), kW, kH, 20.0);
  std::vector<std::vector<uint8_t>> frames(30);
  for (size_t k = 0; k < frames.size(); ++k) {
    buildScene(walls, 0.05 * static_cast<double>(k), dl);
    renderer.render(dl, cam, colors::kWhite);
    renderer.readPixels(frames[k]);
  }
  const std::string path =
      (std::filesystem::temp_directory_path() / "rlpr_render_bench_enc.mp4").string();
  VideoEncoder enc;
  if (!enc.open(path, kW, kH, 30, error)) return state.SkipWithError(error.c_str());
  size_t k = 0;
  for (auto _ : state) {
    if (!enc.addFrame(frames[k++ % frames.size()].data(), error))
      return state.SkipWithError(error.c_str());
  }
  state.SetItemsProcessed(state.iterations());
  if (!enc.close(error)) state.SkipWithError(error.c_str());
  std::filesystem::remove(path);
}
BENCHMARK(BM_VideoEncodeOnly)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(3.0);

void BM_GlyphAtlasBuild(benchmark::State& state) {
  std::string error;
  for (auto _ : state) {
    GlyphAtlas atlas;
    if (!atlas.build(GlyphAtlasConfig{}, error)) return state.SkipWithError(error.c_str());
    benchmark::DoNotOptimize(atlas.pixels().data());
    state.counters["height"] = atlas.height();
  }
}
BENCHMARK(BM_GlyphAtlasBuild)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace engine

BENCHMARK_MAIN();
