// rlpr-lab render | plot | video: the views as PNG pictures, learning curves as PNG, greedy
// episodes as H.264 MP4, all headless (EGL surfaceless).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "app/cli/commands.h"
#include "app/cli/common.h"
#include "app/cli/grid_options.h"
#include "app/cli/requests.h"
#include "app/lab/compare_video.h"
#include "app/lab/grid_video.h"
#include "app/lab/open_run.h"
#include "app/lab/perception.h"
#include "app/lab/session.h"
#include "app/lab/training.h"
#include "app/lab/video_export.h"
#include "app/lab/views/frame.h"
#include "app/lab/views/offscreen.h"
#include "app/lab/views/plot_view.h"
#include "engine/io/atomic_file.h"

namespace cli {
namespace {

namespace views = lab::views;


// "WxH" in pixels; fails naming the flag.
void parseSize(const std::string& text, int& w, int& h) {
  size_t x = text.find('x');
  try {
    if (x == std::string::npos) throw std::invalid_argument(text);
    size_t used = 0;
    w = std::stoi(text.substr(0, x), &used);
    if (used != x) throw std::invalid_argument(text);
    h = std::stoi(text.substr(x + 1), &used);
    if (used != text.size() - x - 1) throw std::invalid_argument(text);
  } catch (const std::exception&) {
    fail("--size: expected WIDTHxHEIGHT in pixels (e.g. 1280x720), got '" + text + "'");
  }
  if (w < 16 || h < 16 || w > 8192 || h > 8192)
    fail("--size: " + text + " is outside 16x16 .. 8192x8192");
}

// The parent folder of an output file, created if missing.
void prepareOutput(const std::string& path) {
  std::filesystem::path p(path);
  if (p.has_parent_path()) {
    std::error_code ec;
    std::filesystem::create_directories(p.parent_path(), ec);
    if (ec) fail(p.parent_path().string() + ": cannot create folder (" + ec.message() + ")");
  }
}

// The session of a run folder (config + learned table), optionally on another map or seed.
std::unique_ptr<lab::Session> openRunOrFail(const std::string& runDir, const std::string& mapPath,
                                            const uint64_t* seed) {
  lab::RunOverrides overrides;
  overrides.map = mapPath;
  if (seed) overrides.seed = *seed;
  std::string error;
  auto session = lab::openRun(runDir, overrides, error);
  if (!session) fail(error);
  return session;
}

// What the default configuration perceives on a map (pictures without a run folder).
std::unique_ptr<lab::Perception> defaultPerception(const std::string& mapPath,
                                                   const uint64_t* seed) {
  lab::TrainConfig config;
  if (!mapPath.empty()) config.map = mapPath;
  if (seed) config.seed = *seed;
  engine::Map map;
  std::string error;
  if (!lab::loadConfigMap(config.map, map, error)) fail(error);
  auto perception = lab::Perception::create(map, config, error);
  if (!perception) fail(error);
  return perception;
}

// --heading DEG|best into the Q-field configuration.
void parseHeading(const std::string& text, views::QFieldConfig& field) {
  if (text == "best") {
    field.bestHeading = true;
    return;
  }
  try {
    size_t used = 0;
    field.headingDeg = std::stod(text, &used);
    if (used != text.size() || !std::isfinite(field.headingDeg))
      throw std::invalid_argument(text);
  } catch (const std::exception&) {
    fail("--heading: expected degrees or 'best', got '" + text + "'");
  }
  field.bestHeading = false;
}

// ---------------------------------------------------------------------------------------------
// render


bool hasGridViews(const views::ViewSet& v) {
  return v.gridValues || v.gridQ || v.gridPolicy || v.gridTraces;
}

// The grid world views: a run of --algo on the map read as a grid, drawn when it has finished.
void renderGrid(const RenderRequest& f, const views::ViewSet& set, int w, int h) {
  if (set.robot || set.perception || set.rlpr || set.q || set.decision)
    fail("--views: the grid views combine only with map (grid world mode has no robot)");
  if (!f.run.empty())
    fail("--run: the grid views learn by themselves (--algo, --episodes), not from a run folder");
  const std::string mapPath = f.map.empty() ? "maps/grid6x6.json" : f.map;
  GridOptions options = f.grid;
  if (f.seedGiven) options.seed = static_cast<long long>(f.seed);
  lab::GridWorld world;
  engine::Map map;
  loadGridWorld(mapPath, options, world, &map);
  lab::GridRun run(world, gridRunConfig(options));
  run.finish();
  lab::GridSnapshot grid;
  run.snapshot(grid);
  views::ViewStyle style;
  style.scale = f.picture.scale;
  views::FrameContent content;
  content.map = &map;
  content.grid = &grid;
  content.title = views::gridTitle(grid);
  std::string error;
  views::Offscreen screen;
  if (!screen.init(w, h, error)) fail(error);
  engine::Camera camera = views::frameCamera(content, set, w, h, style);
  engine::DrawList list;
  views::composeFrame(content, set, views::FrameConfig{}, style, camera, list);
  prepareOutput(f.picture.out);
  if (!screen.renderPng(list, camera, style.background, f.picture.out, error)) fail(error);
  if (!f.picture.quiet)
    std::printf("wrote %s (%dx%d, views %s; %s)\n", f.picture.out.c_str(), w, h,
                views::viewSetToString(set).c_str(), content.title.c_str());
}

}  // namespace

void runRender(const RenderRequest& f) {
  views::ViewSet set;
  std::string error;
  if (!views::parseViewSet(f.views, set, error)) fail("--views: " + error);
  if (hasGridViews(set)) {
    int gw, gh;
    parseSize(f.picture.size, gw, gh);
    return renderGrid(f, set, gw, gh);
  }
  if ((set.q || set.decision) && f.run.empty())
    fail("--views q and decision show a learned agent: give its run folder with --run DIR");
  if ((set.robot || set.perception || set.rlpr) && f.pose.empty())
    fail("--views robot, perception and rlpr need the robot's pose: --pose X,Y,THETA");
  int w, h;
  parseSize(f.picture.size, w, h);
  views::QFieldConfig fieldConfig;
  parseHeading(f.heading, fieldConfig);
  const uint64_t* seed = f.seedGiven ? &f.seed : nullptr;
  std::unique_ptr<lab::Session> session;
  std::unique_ptr<lab::Perception> own;
  if (!f.run.empty()) session = openRunOrFail(f.run, f.map, seed);
  else own = defaultPerception(f.map, seed);
  const lab::Perception& perception = session ? session->perception() : *own;

  views::ViewStyle style;
  style.scale = f.picture.scale;
  views::Scene scene;
  views::FrameContent content;
  content.map = &perception.map();
  if (!f.pose.empty()) {
    double x, y, thetaDeg;
    parsePose(f.pose, "--pose", x, y, thetaDeg);
    views::captureScene(perception, engine::Pose{x, y, engine::degToRad(thetaDeg)}, scene);
    content.scene = &scene;
  }
  views::QFieldCache cache;
  if (set.q || set.decision) content.field = &cache.get(*session, fieldConfig);

  views::Offscreen screen;
  if (!screen.init(w, h, error)) fail(error);
  engine::Camera camera = views::frameCamera(content, set, w, h, style);
  engine::DrawList list;
  views::composeFrame(content, set, views::FrameConfig{}, style, camera, list);
  prepareOutput(f.picture.out);
  if (!screen.renderPng(list, camera, style.background, f.picture.out, error)) fail(error);
  if (!f.picture.quiet)
    std::printf("wrote %s (%dx%d, views %s)\n", f.picture.out.c_str(), w, h,
                views::viewSetToString(set).c_str());
}

// ---------------------------------------------------------------------------------------------
// plot

void runPlot(const PlotRequest& f) {
  views::PlotMetric metric;
  if (!views::parsePlotMetric(f.metric, metric)) fail("--metric: unknown '" + f.metric + "'");
  int w, h;
  parseSize(f.picture.size, w, h);
  views::Plot plot;
  std::string error;
  if (!views::loadRunPlot(f.runs, metric, plot, error)) fail(error);
  if (!f.title.empty()) plot.title = f.title;
  views::ViewStyle style;
  style.scale = f.picture.scale;
  views::Offscreen screen;
  if (!screen.init(w, h, error)) fail(error);
  engine::DrawList list;
  views::drawPlot(plot, engine::Vec2(0, 0), engine::Vec2(w, h), style, list);
  engine::Camera camera(engine::Vec2::Zero(), 1.0, w, h);
  prepareOutput(f.picture.out);
  if (!screen.renderPng(list, camera, style.background, f.picture.out, error)) fail(error);
  if (!f.picture.quiet)
    std::printf("wrote %s (%dx%d, %s of %zu curve%s)\n", f.picture.out.c_str(), w, h,
                f.metric.c_str(), plot.series.size(), plot.series.size() == 1 ? "" : "s");
}

// ---------------------------------------------------------------------------------------------
// video

namespace {


// The run folder's episodes.csv (if there is one) as the episodes its replay must repeat.
void readEpisodes(const std::string& dir, lab::CompareSide& side) {
  const std::string path = (std::filesystem::path(dir) / "episodes.csv").string();
  if (!std::filesystem::exists(path)) return;
  views::CsvTable t;
  std::string error;
  if (!views::readCsvTable(path, t, error)) fail(error);
  const int ep = t.column("episode"), steps = t.column("steps"), success = t.column("success"),
            collision = t.column("collision");
  if (ep < 0 || steps < 0 || success < 0 || collision < 0)
    fail(path + ": expected the columns episode, steps, success and collision");
  for (const std::vector<double>& row : t.rows) {
    lab::EpisodeRecord r;
    r.episode = static_cast<int>(row[static_cast<size_t>(ep)]);
    r.steps = static_cast<int>(row[static_cast<size_t>(steps)]);
    r.success = row[static_cast<size_t>(success)] != 0.0;
    r.collision = row[static_cast<size_t>(collision)] != 0.0;
    side.expected.push_back(r);
  }
  side.expectedSource = path;
}

// Where the run in `dir` began: its start table (start.bin) if it has one. A run that also
// learned through a SITSA transform (reuse.json) cannot be replayed: the transform is not kept.
void readStart(const std::string& dir, lab::CompareSide& side) {
  namespace fs = std::filesystem;
  const fs::path reuse = fs::path(dir) / "reuse.json";
  if (fs::exists(reuse)) {
    std::string error;
    const std::optional<std::string> text = engine::readFile(reuse.string(), error);
    if (!text) fail(error);
    auto j = nlohmann::json::parse(*text, nullptr, false);
    if (j.is_discarded() || !j.is_object()) fail(reuse.string() + ": not valid JSON");
    if (j.value("sitsa", false))
      fail(dir + ": learned through the SITSA transform of " + j.value("from", std::string("?")) +
           " (reuse.json), which the video cannot rebuild; compare runs from scratch, a "
           "transfer's folders or train --from --init runs");
  }
  const fs::path start = fs::path(dir) / lab::kStartTableFile;
  if (fs::exists(start)) side.startTable = start.string();
}

// Two run folders learning again side by side, their success curves growing beneath.
void runCompareVideo(const VideoRequest& f) {
  if (f.run.empty()) fail("video --versus: --run is required (the left run folder)");
  lab::CompareVideoConfig vc;
  parseSize(f.picture.size, vc.width, vc.height);
  if (vc.width % 4 || vc.height % 2)
    fail("--size: the side-by-side video needs a width divisible by 4 and an even height");
  vc.fps = f.fps;
  vc.seconds = f.seconds;
  vc.holdSeconds = 2.0 * f.titleSeconds;
  vc.episodes = f.episodesGiven ? f.episodes : 0;
  vc.style.scale = f.picture.scale;
  std::array<lab::CompareSide, 2> sides;
  const std::string dirs[2] = {f.run, f.versus};
  for (size_t i = 0; i < 2; ++i) {
    lab::LoadedRun run;
    std::string error;
    if (!lab::loadRunFolder(dirs[i], run, error)) fail(error);
    sides[i].config = run.config;
    sides[i].map = std::move(run.map);
    readEpisodes(dirs[i], sides[i]);
    readStart(dirs[i], sides[i]);
  }
  // Equal representations and learners (two seeds, two maps) are told apart by their folder.
  if (sides[0].config.repr == sides[1].config.repr &&
      sides[0].config.method == sides[1].config.method)
    for (size_t i = 0; i < 2; ++i)
      sides[i].label = std::filesystem::path(dirs[i]).filename().string();
  prepareOutput(f.picture.out);
  lab::CompareVideoResult result;
  std::string error;
  int told = 0;
  auto progress = [&](int done, const lab::CompareVideoResult& r) {
    if (f.picture.quiet || done < told + r.episodes / 10) return;
    told = done;
    std::printf("episode %d of %d\n", done, r.episodes);
    std::fflush(stdout);
  };
  if (!lab::exportCompareVideo(sides, vc, f.picture.out, result, error, progress)) fail(error);
  if (!f.picture.quiet)
    std::printf(
        "wrote %s (%dx%d, %d frames, %.1f s at %d fps; %d learning episodes each, %.1f "
        "per frame; success over the last %d: %s %.0f %%, %s %.0f %%; %.0f s)\n",
        f.picture.out.c_str(), vc.width, vc.height, result.frames,
        static_cast<double>(result.frames) / vc.fps, vc.fps, result.episodes,
        result.episodesPerFrame, vc.window, result.labels[0].c_str(),
        100.0 * result.finalSuccess[0], result.labels[1].c_str(), 100.0 * result.finalSuccess[1],
        result.seconds);
}

// A grid world run learning: one picture per update or per episode (--frame-per).
void runGridVideo(const VideoRequest& f, const views::ViewSet& set) {
  if (set.robot || set.perception || set.rlpr || set.q || set.decision)
    fail("--views: the grid views combine only with map (grid world mode has no robot)");
  if (!f.run.empty())
    fail("--run: the grid views learn by themselves (--algo, --episodes), not from a run folder");
  lab::GridVideoConfig vc;
  vc.views = set;
  parseSize(f.picture.size, vc.width, vc.height);
  if (vc.width % 2 || vc.height % 2) fail("--size: H.264 needs an even width and height");
  vc.step = f.framePer == "episode" ? lab::GridVideoConfig::Step::kEpisode
                                    : lab::GridVideoConfig::Step::kUpdate;
  // Defaults: half a second per sweep of value iteration, 15 moves or 5 episodes a second.
  const bool sweeps = f.grid.algo == "value-iteration";
  vc.framesPerStep = f.framesGiven ? f.framesPerAction
                     : sweeps      ? 15
                     : vc.step == lab::GridVideoConfig::Step::kEpisode ? 6
                                                                       : 2;
  vc.fps = f.fps;
  vc.holdSeconds = f.titleSeconds;
  vc.style.scale = f.picture.scale;
  GridOptions options = f.grid;
  options.episodes = f.episodesGiven ? f.episodes : 20;
  if (f.maxSteps > 0) options.maxSteps = f.maxSteps;
  if (f.seedGiven) options.seed = static_cast<long long>(f.seed);
  const std::string mapPath = f.map.empty() ? "maps/grid6x6.json" : f.map;
  lab::GridWorld world;
  engine::Map map;
  loadGridWorld(mapPath, options, world, &map);
  lab::GridRun run(world, gridRunConfig(options));
  prepareOutput(f.picture.out);
  lab::GridVideoResult result;
  std::string error;
  std::string last;
  auto progress = [&](const lab::GridSnapshot& s) { last = views::gridTitle(s); };
  if (!lab::exportGridVideo(run, map, vc, f.picture.out, result, error, progress)) fail(error);
  if (!f.picture.quiet)
    std::printf(
        "wrote %s (%dx%d, %d frames, %.1f s at %d fps; %d pictures, one per %s; %s; "
        "%.1f frames/s)\n",
        f.picture.out.c_str(), vc.width, vc.height, result.frames,
        static_cast<double>(result.frames) / vc.fps, vc.fps, result.pictures, f.framePer.c_str(),
        last.c_str(), result.seconds > 0 ? result.frames / result.seconds : 0.0);
}

}  // namespace

void runVideo(const VideoRequest& f) {
  lab::VideoExportConfig vc;
  std::string error;
  if (!views::parseViewSet(f.views, vc.views, error)) fail("--views: " + error);
  if (hasGridViews(vc.views)) return runGridVideo(f, vc.views);
  if (!f.versus.empty()) return runCompareVideo(f);
  if (f.run.empty())
    fail(
        "video: --run is required (the run folder with the learned agent), unless --views "
        "shows grid views");
  if (f.episodes > 1000) fail("--episodes: at most 1000 greedy episodes");
  parseSize(f.picture.size, vc.width, vc.height);
  if (vc.width % 2 || vc.height % 2) fail("--size: H.264 needs an even width and height");
  parseHeading(f.heading, vc.field);
  vc.episodes = f.episodes;
  vc.firstStart = f.firstStart;
  vc.fps = f.fps;
  vc.framesPerAction = f.framesPerAction;
  vc.titleSeconds = f.titleSeconds;
  vc.maxActions = f.maxSteps;
  vc.actionsPerFrame = f.actionsPerFrame;
  vc.goalOnly = f.goalOnly;
  vc.fitSeconds = f.fit;
  vc.style.scale = f.picture.scale;
  auto session = openRunOrFail(f.run, f.map, f.seedGiven ? &f.seed : nullptr);
  prepareOutput(f.picture.out);
  lab::VideoExportResult result;
  auto progress = [&](const lab::VideoEpisode& e) {
    if (f.picture.quiet) return;
    std::printf("episode %d (test start %d): %s after %d actions\n",
                static_cast<int>(result.episodes.size()), e.start + 1,
                e.success     ? "goal"
                : e.collision ? "collision"
                : e.cut       ? "cut"
                              : "step cap",
                e.actions);
    std::fflush(stdout);
  };
  if (!lab::exportVideo(*session, vc, f.picture.out, result, error, progress)) fail(error);
  if (!f.picture.quiet) {
    int goals = 0, cut = 0;
    for (const auto& e : result.episodes) {
      goals += e.success ? 1 : 0;
      cut += e.cut ? 1 : 0;
    }
    std::string cutText;
    if (cut > 0)
      cutText =
          ", " + std::to_string(cut) + " cut at " + std::to_string(vc.maxActions) + " actions";
    if (vc.goalOnly) {
      std::string list;
      for (const auto& e : result.episodes)
        list += (list.empty() ? "" : ", ") + std::to_string(e.start + 1);
      std::printf(
          "test starts shown: %s (the first %zu of %d tried from test start %d whose greedy "
          "episode reaches the goal)\n",
          list.c_str(), result.episodes.size(), result.startsTried, vc.firstStart + 1);
    }
    if (result.actionsPerFrame > 1)
      std::printf("playback: a frame every %d actions\n", result.actionsPerFrame);
    else
      std::printf("playback: %d frames per action\n", result.framesPerAction);
    std::printf(
        "wrote %s (%dx%d, %d frames, %.1f s at %d fps; %d of %zu episodes reached the "
        "goal%s; %.1f frames/s)\n",
        f.picture.out.c_str(), vc.width, vc.height, result.frames,
        static_cast<double>(result.frames) / vc.fps, vc.fps, goals, result.episodes.size(),
        cutText.c_str(), result.seconds > 0 ? result.frames / result.seconds : 0.0);
  }
}

namespace {

void addPictureFlags(CLI::App* cmd, PictureRequest& p, const char* outHelp) {
  cmd->add_option("--out", p.out, outHelp)->required();
  cmd->add_option("--size", p.size, "WIDTHxHEIGHT in pixels (default 1280x720)");
  cmd->add_option("--scale", p.scale, "UI scale of lines and text (e.g. 1.5 for a lecture hall)")
      ->check(CLI::Range(0.25, 8.0));
  cmd->add_flag("--quiet", p.quiet, "print nothing on success");
}

std::string viewHelp() {
  std::string s;
  for (const std::string& v : views::viewNames()) {
    s += s.empty() ? "" : ", ";
    s += v;
  }
  return "comma-separated views: " + s;
}

}  // namespace

void addRenderCommands(CLI::App& app) {
  auto r = std::make_shared<RenderRequest>();
  CLI::App* render = app.add_subcommand("render", "draw the views of a map (and run) as PNG");
  addPictureFlags(render, r->picture, "PNG file to write");
  render->add_option("--map", r->map,
                     "map file (default: the run's map, else maps/office.json; grid views: "
                     "maps/grid6x6.json)");
  render->add_option("--run", r->run, "run folder with the learned agent (for q, decision)");
  render->add_option("--pose", r->pose, "robot pose X,Y,THETA (metres, metres, degrees)");
  render->add_option("--views", r->views, viewHelp() + " (default map)");
  render->add_option("--heading", r->heading,
                     "Q field heading in degrees, or 'best' of 12 (default best)");
  render->add_option("--seed", r->seed,
                     "seed of the sensor noise (default: the run's); grid views: of the learner")
      ->each([r](const std::string&) { r->seedGiven = true; });
  addGridOptions(render, r->grid, GridFlagSet::kWithoutSeed);
  render->callback([r] { runRender(*r); });

  auto p = std::make_shared<PlotRequest>();
  CLI::App* plot = app.add_subcommand("plot", "draw learning curves of run folders as PNG");
  addPictureFlags(plot, p->picture, "PNG file to write");
  plot->add_option("--run", p->runs,
                   "run or experiment folder (eval.csv, eval_summary.csv); repeat to compare")
      ->required();
  plot->add_option("--metric", p->metric, "success, collision, steps or return (default success)")
      ->check(CLI::IsMember(views::plotMetricNames()));
  plot->add_option("--title", p->title, "plot title (default: the metric)");
  plot->callback([p] { runPlot(*p); });

  auto v = std::make_shared<VideoRequest>();
  CLI::App* video = app.add_subcommand(
      "video", "record greedy episodes of a run, or a grid world learning, as H.264 MP4");
  addPictureFlags(video, v->picture, "MP4 file to write");
  video->add_option("--run", v->run, "run folder with the learned agent (not for grid views)");
  video->add_option("--map", v->map,
                    "map to run on (default: the run's map; grid views: maps/grid6x6.json)");
  video->add_option("--episodes", v->episodes,
                    "greedy episodes from the test starts (default 1); grid views: learning "
                    "episodes (default 20)")
      ->check(CLI::Range(1, 1000000))
      ->each([v](const std::string&) { v->episodesGiven = true; });
  video->add_option("--first-start", v->firstStart, "index of the first test start (default 0)")
      ->check(CLI::NonNegativeNumber);
  video->add_option("--fps", v->fps, "frames per second (default 30)")->check(CLI::Range(1, 240));
  video->add_option("--frames-per-action", v->framesPerAction,
                    "frames per action, motion interpolated (default 4); grid views: frames "
                    "per picture (default 15 per sweep, 2 per move, 6 per episode)")
      ->check(CLI::Range(1, 120))
      ->each([v](const std::string&) { v->framesGiven = true; });
  video->add_option("--frame-per", v->framePer,
                    "grid views: a picture per update (sweep or move) or per episode "
                    "(default update)")
      ->check(CLI::IsMember({"update", "episode"}));
  addGridOptions(video, v->grid, GridFlagSet::kWithoutRunFlags);
  video->add_option("--title-seconds", v->titleSeconds,
                    "title card before each episode, seconds (default 1); grid views: how long "
                    "the first and last pictures are held")
      ->check(CLI::Range(0.0, 60.0));
  video->add_option("--max-steps", v->maxSteps,
                    "cut each episode after N actions, saying so in the frame (default: no cut); "
                    "grid views: the step cap of each episode")
      ->check(CLI::Range(1, 1000000));
  video->add_option("--actions-per-frame", v->actionsPerFrame,
                    "fast forward: a frame every K actions (with --frames-per-action 1)")
      ->check(CLI::Range(1, 100000));
  video->add_option("--fit", v->fit,
                    "play faster (fewer frames per action, then a frame every few actions) so "
                    "that the video lasts at most SECONDS; the episodes are the evaluated ones")
      ->check(CLI::Range(1.0, 36000.0));
  video->add_flag("--goal-only", v->goalOnly,
                  "show the first test starts (from --first-start) whose greedy episode, as the "
                  "evaluation scores it, reaches the goal");
  video->add_option("--views", v->views, viewHelp() + " (default map,robot,perception,rlpr)");
  video->add_option("--heading", v->heading, "Q field heading in degrees, or 'best'");
  video->add_option("--seed", v->seed, "seed of the motion noise (default: the run's)")
      ->each([v](const std::string&) { v->seedGiven = true; });
  video->add_option("--versus", v->versus,
                    "a second run folder: both runs learn again from their config.json side by "
                    "side (--run on the left), their success curves growing beneath; "
                    "--episodes then counts learning episodes (default: the runs' own)");
  video
      ->add_option("--seconds", v->seconds,
                   "with --versus: seconds of video the learning takes (default 30; the last "
                   "frame is held twice --title-seconds more)")
      ->check(CLI::Range(0.1, 3600.0));
  video->callback([v] { runVideo(*v); });
}

}  // namespace cli
