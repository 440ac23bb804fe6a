// rlpr-lab gui [MAP]: the editor and live view in a window, with flags for automation
// (screenshots under Xvfb, the frame-rate benchmark).
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

#include "app/cli/commands.h"
#include "app/gui/gui_main.h"
#include "app/gui/presets.h"

namespace cli {
namespace {

// --repr and --method of the live view, parsed by their name tables (IsMember runs first).
void addLiveChoices(CLI::App* cmd, const std::shared_ptr<gui::GuiOptions>& o) {
  cmd->add_option_function<std::string>(
         "--repr",
         [o](const std::string& s) { rl::parseNamed(rl::observerKindNames(), s, o->repr); },
         "Representation of the live view")
      ->check(CLI::IsMember(rl::observerNames()));
  cmd->add_option_function<std::string>(
         "--method",
         [o](const std::string& s) { rl::parseNamed(lab::methodChoiceNames(), s, o->method); },
         "Learner of the live view: auto, tstc, plain, tiles")
      ->check(CLI::IsMember(rl::namesOf(lab::methodChoiceNames())));
}

}  // namespace

void addGuiCommand(CLI::App& app) {
  auto o = std::make_shared<gui::GuiOptions>();
  auto size = std::make_shared<std::string>("1280x800");
  CLI::App* cmd = app.add_subcommand("gui", "Open the map editor and live view (needs a display)");
  cmd->add_option("map", o->mapPath, "Map file to open (default: a new map)");
  cmd->add_option("--screenshot", o->screenshot,
                  "Write the window (after ImGui) to this PNG after --frames frames and exit");
  cmd->add_option("--frames", o->frames, "Frames to run before the screenshot or exit (0: until closed)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--seconds", o->seconds,
                  "Run at least this long (wall time) before the screenshot or exit")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--panel", o->panel, "Side panel to show: live, observation, problems, views")
      ->check(CLI::IsMember({"live", "observation", "problems", "views"}));
  cmd->add_option("--benchmark-seconds", o->benchmarkSeconds,
                  "Train at full speed for N seconds (after a 1 s warm-up, vsync off, no frame "
                  "limit unless --max-fps is given) and print the window's frames/s and the "
                  "training actions/s")
      ->check(CLI::NonNegativeNumber);
  CLI::Option* maxFps =
      cmd->add_option("--max-fps", o->maxFps, "Frames per second at most (0: no limit)")
          ->capture_default_str()
          ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--train", o->train, "Start live training at once (a grid world preset: play it)");
  std::string presetNames;
  for (const gui::Preset& p : gui::presets())
    presetNames += (presetNames.empty() ? "" : ", ") + p.name;
  cmd->add_option("--preset", o->preset, "Classroom preset: " + presetNames);
  cmd->add_flag("--lecture", o->lecture,
                "Lecture mode: large text and high contrast for a projector, the map and one "
                "panel, keys only (space, →, + −, 1-9, Esc)");
  cmd->add_option("--ui-scale", o->uiScale, "UI scale (fonts, widgets, view lines)")
      ->check(CLI::Range(0.5f, 4.0f));
  cmd->add_option("--size", *size, "Window size WIDTHxHEIGHT in screen coordinates");
  cmd->add_option("--captures", o->captureDir, "Folder for screenshots (F12) and videos");
  addLiveChoices(cmd, o);
  cmd->add_option("--seed", o->seed, "Seed of the live training run");
  cmd->add_option("--from", o->fromRun,
                  "Run folder the live run starts from: its configuration and learned table, on "
                  "the map shown (the transfer preset)");
  cmd->add_option("--compare-nice", o->compareNice,
                  "Niceness of the two live trainers side by side (0-19): the window's frames "
                  "come first")
      ->capture_default_str()
      ->check(CLI::Range(0, 19));
  auto noVsync = std::make_shared<bool>(false);
  cmd->add_flag("--no-vsync", *noVsync, "Do not wait for vertical sync");
  cmd->callback([o, size, noVsync, maxFps] {
    o->vsync = !*noVsync;
    // The benchmark measures what the window can do, unless asked to run at a given rate.
    if (o->benchmarkSeconds > 0.0 && maxFps->count() == 0) o->maxFps = 0.0;
    if (std::sscanf(size->c_str(), "%dx%d", &o->width, &o->height) != 2 || o->width < 320 ||
        o->height < 240) {
      std::fprintf(stderr, "rlpr-lab: --size: expected WIDTHxHEIGHT of at least 320x240, got '%s'\n",
                   size->c_str());
      std::exit(2);
    }
    int code = gui::runGui(*o);
    if (code != 0) std::exit(code);
  });
}

}  // namespace cli
