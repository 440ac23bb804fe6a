// rlpr-lab: with a command, runs it headless; without one, opens the editor (when a display
// is there) or says so and runs the headless demo.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "app/cli/commands.h"
#include "app/cli/common.h"
#include "app/cli/requests.h"
#include "app/gui/gui_main.h"
#include "app/lab/data_dir.h"
#include "app/lab/version.h"

int main(int argc, char** argv) {
  // A data folder asked for but missing is an error at once, not a fallback to another one.
  if (std::getenv("RLPR_DATA_DIR") != nullptr && lab::dataDir().path.empty()) {
    std::fprintf(stderr, "rlpr-lab: %s\n", lab::dataDir().error.c_str());
    return 2;
  }
  CLI::App app{"rlpr-lab: reinforcement learning with qualitative spatial abstraction (le-RLPR)"};
  app.set_version_flag("--version", lab::version());
  app.require_subcommand(0, 1);
  std::string mapPath;
  app.add_option("map", mapPath,
                 "Without a command: the map to open in the editor (default: the office)");
  bool lecture = false;
  app.add_flag("--lecture", lecture,
               "Without a command: the editor in lecture mode (1920x1080, large text, high "
               "contrast, keys only; see rlpr-lab gui --lecture)");
  cli::addCommands(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  if (app.get_subcommands().empty()) {
    std::string why;
    if (gui::displayAvailable(why)) {
      gui::GuiOptions options;
      options.mapPath = mapPath.empty() ? cli::defaultMapPath() : mapPath;
      if (lecture) {
        options.lecture = true;
        options.width = 1920;  // a 1080p projector
        options.height = 1080;
      }
      return gui::runGui(options);
    }
    std::printf("rlpr-lab: no display (%s): running the headless demo instead.\n"
                "  (rlpr-lab demo does the same; rlpr-lab --help lists all headless commands)\n",
                why.c_str());
    std::fflush(stdout);
    try {
      cli::DemoRequest demo;
      demo.map = mapPath;
      cli::runDemo(demo);
    } catch (const CLI::Error& e) {
      return e.get_exit_code();
    }
    return 0;
  }
  return 0;
}
