// `rlpr-lab map ...`: validate, summarise, export, import, convert and generate map files.
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "app/cli/commands.h"
#include "app/cli/common.h"
#include "app/lab/data_dir.h"
#include "engine/map/auto_landmarks.h"
#include "engine/map/building_import.h"
#include "engine/map/generator.h"
#include "engine/map/map_check.h"
#include "engine/map/map_info.h"
#include "engine/map/map_io.h"
#include "engine/map/ros_map.h"
#include "engine/map/shortest_path.h"
#include "engine/map/svg_export.h"
#include "engine/render/image.h"

namespace cli {

namespace {

// Flags of all map subcommands; one instance lives as long as the CLI::App.
struct MapArgs {
  std::vector<std::string> files;
  std::string file;
  std::string out;
  std::string format;
  std::string goal;
  std::string image;
  std::string title;
  double resolution = engine::MapInfoConfig{}.resolution;
  bool json = false;
  bool cap = false;
  std::string size;
  bool noJambs = false;
  bool noLandmarks = false;
  engine::GeneratorConfig generator;
  std::string walls = "boundary";
  std::string inside;
  std::string overlay;
  int overlayScale = 2;
  engine::BuildingImportOptions building;
  bool autoLandmarks = false;
  engine::AutoLandmarkConfig landmarks;
  std::vector<std::string> boundaryFlags;  ///< boundary-only flags given on the command line
};

engine::Map loadOrFail(const std::string& path, bool requireGoal) {
  std::string error;
  engine::MapReadOptions options;
  options.requireGoal = requireGoal;
  const std::string resolved = lab::resolveDataPath(path);
  std::optional<engine::Map> map = engine::loadMap(resolved, error, options);
  if (!map) fail(error + lab::dataPathNote(resolved));
  return *map;
}

// "X,Y,R" in metres -> a goal disc.
engine::Region parseGoal(const std::string& text) {
  std::stringstream ss(text);
  std::string part;
  std::vector<double> v;
  while (std::getline(ss, part, ',')) {
    try {
      size_t used = 0;
      v.push_back(std::stod(part, &used));
      if (used != part.size()) throw std::invalid_argument(part);
    } catch (const std::exception&) {
      fail("--goal: '" + part + "' is not a number in '" + text + "'");
    }
  }
  if (v.size() != 3) fail("--goal: expected X,Y,R (metres), got '" + text + "'");
  engine::Region r;
  r.kind = engine::Region::Kind::kDisc;
  r.center = engine::Vec2(v[0], v[1]);
  r.radius = v[2];
  return r;
}

void runValidate(const MapArgs& args) {
  int invalid = 0;
  for (const std::string& path : args.files) {
    std::string error;
    const std::string resolved = lab::resolveDataPath(path);
    std::optional<engine::Map> map = engine::loadMap(resolved, error);
    if (!map) {
      std::printf("%s%s\n", error.c_str(), lab::dataPathNote(resolved).c_str());
      ++invalid;
      continue;
    }
    const std::vector<engine::MapProblem> problems = engine::checkMap(*map);
    const bool ok = engine::noErrors(problems);
    if (ok) std::printf("%s: ok\n", path.c_str());
    invalid += ok ? 0 : 1;
    for (const engine::MapProblem& p : problems)
      std::printf("%s: %s\n", path.c_str(), engine::formatProblem(p).c_str());
  }
  if (invalid > 0) {
    fail(std::to_string(invalid) + " of " + std::to_string(args.files.size()) +
         " maps are invalid");
  }
}

void runInfo(const MapArgs& args) {
  if (!(args.resolution > 0.0) || !std::isfinite(args.resolution))
    fail("--resolution: must be a finite number > 0, got " + std::to_string(args.resolution));
  const engine::Map map = loadOrFail(args.file, false);
  engine::MapInfoConfig config;
  config.resolution = args.resolution;
  config.episodeCap = args.cap;
  const engine::MapInfo info = engine::mapInfo(map, config);
  const std::string text = args.json ? engine::mapInfoToJson(info) : engine::mapInfoToText(info);
  std::fputs(text.c_str(), stdout);
}

void runExport(const MapArgs& args) {
  const engine::Map map = loadOrFail(args.file, false);
  std::string error;
  if (args.format == "svg") {
    engine::SvgOptions options;
    options.title = args.title;
    if (!engine::saveSvg(map, args.out, options, error)) fail(error);
  } else {
    engine::RosExportOptions options;
    options.resolution = args.resolution;
    options.imageName = args.image;
    if (!engine::exportRosMap(map, args.out, options, error)) fail(error);
  }
  std::printf("wrote %s\n", args.out.c_str());
}

// "X,Y" in metres.
engine::Vec2 parsePoint(const std::string& flag, const std::string& text) {
  const size_t comma = text.find(',');
  try {
    size_t used = 0;
    if (comma == std::string::npos) throw std::invalid_argument(text);
    const double x = std::stod(text.substr(0, comma), &used);
    if (used != comma) throw std::invalid_argument(text);
    const double y = std::stod(text.substr(comma + 1), &used);
    if (used != text.size() - comma - 1) throw std::invalid_argument(text);
    return engine::Vec2(x, y);
  } catch (const std::exception&) {
    fail(flag + ": expected X,Y in metres, got '" + text + "'");
  }
  return engine::Vec2::Zero();
}

void runImport(MapArgs& args) {
  std::string error;
  std::optional<engine::Region> goal;
  if (!args.goal.empty()) goal = parseGoal(args.goal);
  std::optional<engine::Map> map;
  if (args.walls == "centre") {
    // Never ignore a flag silently.
    if (!args.boundaryFlags.empty())
      fail(args.boundaryFlags.front() + ": applies to --walls boundary only");
    map = engine::importRosMap(args.file, error);
    if (!map) fail(error);
  } else {
    const std::optional<engine::OccupancyGrid> grid = engine::loadRosMap(args.file, error);
    if (!grid) fail(error);
    engine::BuildingImportOptions& o = args.building;
    std::string seedFlag = "--inside " + args.inside;
    if (!args.inside.empty()) {
      o.inside = parsePoint("--inside", args.inside);
    } else if (goal) {
      o.inside = goal->center;
      o.insideRadius = goal->radius;
      seedFlag = "--goal " + args.goal;
    }
    engine::BuildingImportReport report;
    const std::string stem = std::filesystem::path(args.file).stem().string();
    map = engine::cleanOccupancyToMap(*grid, stem, o, report, error);
    if (!map) {
      // Name the file and the flag the problem comes from.
      const std::string field = error.substr(0, error.find(':'));
      const std::string flag = field == "inside" ? seedFlag : field == "image" ? "" : "--" + field;
      fail(args.file + ": " + (flag.empty() ? "" : flag + ": ") +
           error.substr(error.find(':') + 2));
    }
    std::printf("cleaned %s (%g m cells, robot radius %g m, tolerance %g m):\n%s",
                args.file.c_str(), grid->resolution, o.robotRadius, o.tolerance,
                engine::formatBuildingReport(report, grid->resolution).c_str());
    if (!args.overlay.empty()) {
      int width = 0, height = 0;
      const std::vector<uint8_t> rgba =
          engine::drawWallsOverGrid(*grid, map->walls, args.overlayScale, width, height);
      if (!engine::writePng(args.overlay, width, height, rgba, error)) fail(error);
      std::printf("wrote %s\n", args.overlay.c_str());
    }
  }
  if (goal) map->goals.push_back(*goal);
  std::vector<engine::MapProblem> problems = engine::checkMapStructure(*map, false);
  if (problems.empty() && goal) {
    // Never write a map that does not validate.
    problems = engine::checkMap(*map);
    std::erase_if(problems, [](const engine::MapProblem& p) {
      return p.severity != engine::Severity::kError;
    });
  }
  if (!problems.empty())
    fail(args.file + ": --goal " + args.goal + ": " + engine::formatProblem(problems.front()));
  if (!engine::saveMap(*map, args.out, error)) fail(error);
  std::printf("wrote %s: %zu walls\n", args.out.c_str(), map->walls.size());
  if (map->goals.empty()) {
    std::fprintf(stderr,
                 "rlpr-lab: note: %s has no goal yet and will not validate until one is placed "
                 "(--goal X,Y,R or the editor)\n",
                 args.out.c_str());
  }
}

// "WxH" in metres (e.g. "30x15").
void parseSize(const std::string& text, double& width, double& height) {
  const size_t x = text.find_first_of("xX");
  try {
    size_t used = 0;
    if (x == std::string::npos) throw std::invalid_argument(text);
    width = std::stod(text.substr(0, x), &used);
    if (used != x) throw std::invalid_argument(text);
    height = std::stod(text.substr(x + 1), &used);
    if (used != text.size() - x - 1) throw std::invalid_argument(text);
  } catch (const std::exception&) {
    fail("--size: expected WIDTHxHEIGHT in metres (e.g. 30x15), got '" + text + "'");
  }
}

void runGenerate(MapArgs& args) {
  engine::GeneratorConfig& g = args.generator;
  if (!args.size.empty()) parseSize(args.size, g.width, g.height);
  g.jambs = !args.noJambs;
  g.pointLandmarks = !args.noLandmarks;
  if (const std::string e = engine::validateGeneratorConfig(g); !e.empty()) fail("--" + e);
  const engine::GeneratedMap gen = engine::generateOffice(g);
  // Never write a map that does not validate.
  const std::vector<engine::MapProblem> problems = engine::checkMap(gen.map);
  if (!engine::noErrors(problems))
    fail("generated map " + gen.map.name +
         " does not validate: " + engine::formatProblem(problems.front()));
  std::string error;
  if (!engine::saveMap(gen.map, args.out, error)) fail(error);
  const engine::EpisodeCap cap = engine::episodeCap(gen.map);
  const double share = gen.map.walls.empty()
                           ? 0.0
                           : 100.0 * gen.coloredWalls / static_cast<double>(gen.map.walls.size());
  std::printf(
      "wrote %s: %s, %g x %g m, %zu rooms, %d + %d corridors, %zu doors, %zu walls (%d coloured, "
      "%.0f %%), %zu point landmarks\nepisode cap: episode.max_steps=%d (%g x longest path %.2f "
      "m / %g m)\n",
      args.out.c_str(), gen.map.name.c_str(), g.width, g.height, gen.rooms.size(), gen.corridors,
      gen.crossCorridors, gen.doors.size(), gen.map.walls.size(), gen.coloredWalls, share,
      gen.map.landmarks.size(), cap.maxSteps, engine::EpisodeCapConfig{}.factor, cap.longestPath,
      engine::EpisodeCapConfig{}.forward);
}

void runLandmarks(const MapArgs& args) {
  if (!args.autoLandmarks) fail("map landmarks: give --auto (the only way so far)");
  const engine::Map map = loadOrFail(args.file, true);
  const std::vector<engine::MapProblem> problems = engine::checkMap(map);
  if (!engine::noErrors(problems))
    fail(args.file + ": " + engine::formatProblem(problems.front()) +
         " (map landmarks needs a valid map: map validate " + args.file + ")");
  if (const std::string e = engine::validateAutoLandmarkConfig(args.landmarks, map); !e.empty())
    fail("--" + e);
  const engine::AutoLandmarkResult r = engine::autoLandmarks(map, args.landmarks);
  // Never write a map that does not validate (the input stays as it was).
  const std::vector<engine::MapProblem> after = engine::checkMap(r.map);
  if (!engine::noErrors(after))
    fail("coloured map does not validate: " + engine::formatProblem(after.front()) + "; " +
         args.out + " not written");
  std::string error;
  if (!engine::saveMap(r.map, args.out, error)) fail(error);
  int rooms = 0;
  for (const engine::AutoPlace& p : r.places) rooms += p.corridor ? 0 : 1;
  const double share =
      r.map.walls.empty() ? 0.0 : 100.0 * r.coloredWalls / static_cast<double>(r.map.walls.size());
  std::printf(
      "wrote %s: %zu places (%d rooms, %zu corridors), %zu doors (%d with jambs), %d corridor "
      "ends, %d posters; %zu walls (%d coloured, %.0f %%)\n",
      args.out.c_str(), r.places.size(), rooms, r.places.size() - static_cast<size_t>(rooms),
      r.doors.size(), r.jambPairs, r.corridorEnds, r.posters, r.map.walls.size(), r.coloredWalls,
      share);
}

void runConvert(const MapArgs& args) {
  const engine::Map map = loadOrFail(args.file, false);
  std::string error;
  if (!engine::saveMap(map, args.out, error)) fail(error);
  std::printf("wrote %s\n", args.out.c_str());
}

// `map validate FILES...` and `map info FILE`.
void addValidateAndInfo(CLI::App* map, const std::shared_ptr<MapArgs>& args) {
  CLI::App* validate = map->add_subcommand("validate",
                                           "Check map files; non-zero exit if any "
                                           "is invalid");
  validate->add_option("files", args->files, "rlpr-map JSON files")->required();
  validate->callback([args] { runValidate(*args); });

  CLI::App* info = map->add_subcommand("info", "Summarise a map: walls, colours, free area");
  info->add_option("file", args->file, "rlpr-map JSON file")->required();
  info->add_flag("--json", args->json, "print JSON instead of text");
  info->add_option("--resolution", args->resolution, "free-space grid cell, metres")
      ->capture_default_str();
  info->add_flag("--cap", args->cap,
                 "also the episode cap: 17 x longest shortest path to the goal / 0.25 m");
  info->callback([args] { runInfo(*args); });
}

// `map export FILE --format ros|svg --out PATH`.
void addExport(CLI::App* map, const std::shared_ptr<MapArgs>& args) {
  CLI::App* exp = map->add_subcommand("export", "Write a map as ROS map_server YAML+image or SVG");
  exp->add_option("file", args->file, "rlpr-map JSON file")->required();
  exp->add_option("--format", args->format, "ros or svg")
      ->required()
      ->check(CLI::IsMember({"ros", "svg"}));
  exp->add_option("--out", args->out, "output path (.yaml for ros, .svg for svg)")->required();
  exp->add_option("--resolution", args->resolution, "ros: metres per pixel")->capture_default_str();
  exp->add_option("--image", args->image, "ros: image file name (.pgm or .png)");
  exp->add_option("--title", args->title, "svg: title (default: the map's name)");
  exp->callback([args] { runExport(*args); });
}

// `map import YAML --format ros --out FILE`: ROS map_server maps, cleaned into walls.
void addImport(CLI::App* map, const std::shared_ptr<MapArgs>& args) {
  CLI::App* imp = map->add_subcommand("import", "Read a ROS map_server map into an rlpr-map");
  imp->add_option("yaml", args->file, "map_server YAML file")->required();
  imp->add_option("--format", args->format, "input format")
      ->required()
      ->check(CLI::IsMember({"ros"}));
  imp->add_option("--out", args->out, "rlpr-map JSON file to write")->required();
  imp->add_option("--goal", args->goal,
                  "goal disc X,Y,R in metres (also where the building is, unless --inside)");
  imp->add_option("--walls", args->walls,
                  "boundary: walls around the free space the robot reaches, cleaned (robot "
                  "maps); centre: centre lines of the occupied cells (clean drawings)")
      ->capture_default_str()
      ->check(CLI::IsMember({"boundary", "centre"}));
  imp->add_option("--inside", args->inside,
                  "boundary: X,Y in metres, a place in the building (default: the goal, else "
                  "the largest free area)");
  imp->add_option("--robot-radius", args->building.robotRadius,
                  "boundary: metres; gaps and spikes up to twice this wide are closed")
      ->capture_default_str();
  imp->add_option("--tolerance", args->building.tolerance,
                  "boundary: simplification tolerance, metres")
      ->capture_default_str();
  imp->add_option("--clutter", args->building.maxClutterSize,
                  "boundary: obstacles inside the free space that fit a square this big (metres) "
                  "are dropped")
      ->capture_default_str();
  imp->add_option("--overlay", args->overlay,
                  "boundary: PNG of the imported walls (red) over the occupancy image");
  imp->add_option("--overlay-scale", args->overlayScale, "pixels per cell of the overlay")
      ->capture_default_str()
      ->check(CLI::Range(1, 8));
  imp->callback([args, imp] {
    args->boundaryFlags.clear();
    for (const char* flag :
         {"--inside", "--robot-radius", "--tolerance", "--clutter", "--overlay", "--overlay-scale"})
      if (imp->count(flag) > 0) args->boundaryFlags.push_back(flag);
    runImport(*args);
  });
}

// `map generate --out FILE`: an office floor from a seed and the generator's knobs.
void addGenerate(CLI::App* map, const std::shared_ptr<MapArgs>& args) {
  CLI::App* gen = map->add_subcommand("generate", "Generate an office floor from a seed");
  engine::GeneratorConfig& g = args->generator;
  gen->add_option("--seed", g.seed, "generator seed")->capture_default_str();
  gen->add_option("--size", args->size, "floor WIDTHxHEIGHT in metres (default 20x12)");
  gen->add_option("--rooms", g.rooms, "rooms wanted (0: about one per 4.5 m of room row)")
      ->capture_default_str();
  gen->add_option("--corridors", g.corridors, "corridors along x (0: by height)")
      ->capture_default_str();
  gen->add_option("--cross-corridors", g.crossCorridors, "corridors along y (0: by width)")
      ->capture_default_str();
  gen->add_option("--corridor-width", g.corridorWidth, "metres")->capture_default_str();
  gen->add_option("--door-width", g.doorWidth, "metres")->capture_default_str();
  gen->add_option("--jamb-length", g.jambLength, "coloured piece beside a door, metres")
      ->capture_default_str();
  gen->add_option("--density", g.density, "chance of each coloured element, 0..1")
      ->capture_default_str();
  gen->add_flag("--no-jambs", args->noJambs, "doors in plain walls");
  gen->add_option("--colors", g.colors, "palette colours used, 1..7 (fewer repeat more)")
      ->capture_default_str();
  gen->add_option("--inner-doors", g.innerDoors, "chance of a door between neighbours")
      ->capture_default_str();
  gen->add_flag("--no-point-landmarks", args->noLandmarks, "no point landmarks");
  gen->add_option("--name", g.name, "map name (default gen-SEED-WxH)");
  gen->add_option("--out", args->out, "rlpr-map JSON file to write")->required();
  gen->callback([args] { runGenerate(*args); });
}

// `map landmarks MAP --auto --out FILE`: walls coloured like the shipped offices'.
void addLandmarks(CLI::App* map, const std::shared_ptr<MapArgs>& args) {
  CLI::App* marks = map->add_subcommand(
      "landmarks", "Colour the walls of a map by the scheme of the shipped offices");
  engine::AutoLandmarkConfig& l = args->landmarks;
  marks->add_option("map", args->file, "rlpr-map JSON file (valid: with a goal)")->required();
  marks->add_flag("--auto", args->autoLandmarks,
                  "back walls of rooms, door jambs, corridor ends, posters (maps/README.md)");
  marks->add_option("--out", args->out, "rlpr-map JSON file to write")->required();
  marks->add_option("--seed", l.seed, "ties between colours, poster places")->capture_default_str();
  marks->add_option("--colors", l.colors, "palette colours used")->capture_default_str();
  marks->add_option("--jamb-length", l.jambLength, "coloured piece beside a door, metres")
      ->capture_default_str();
  marks->add_option("--door-width", l.doorWidth, "openings up to this wide separate places, m")
      ->capture_default_str();
  marks
      ->add_option("--corridor-width", l.corridorWidth,
                   "narrower elongated places are corridors, m")
      ->capture_default_str();
  marks->callback([args] { runLandmarks(*args); });
}

// `map convert IN OUT`: the canonical format.
void addConvert(CLI::App* map, const std::shared_ptr<MapArgs>& args) {
  CLI::App* convert = map->add_subcommand("convert", "Rewrite a map in the canonical format");
  convert->add_option("in", args->file, "rlpr-map JSON file")->required();
  convert->add_option("out", args->out, "file to write")->required();
  convert->callback([args] { runConvert(*args); });
}

}  // namespace

void addMapCommands(CLI::App& app) {
  auto args = std::make_shared<MapArgs>();
  CLI::App* map = app.add_subcommand("map", "Validate, summarise, export, import, convert maps");
  map->require_subcommand(1);
  addValidateAndInfo(map, args);
  addExport(map, args);
  addImport(map, args);
  addGenerate(map, args);
  addLandmarks(map, args);
  addConvert(map, args);
}

}  // namespace cli
