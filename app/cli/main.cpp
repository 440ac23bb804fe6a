// rlpr-lab: with a command, runs it headless; without one, opens the editor (when a display
// is there) or says how to run headless.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <cstdlib>

#include "app/cli/commands.h"
#include "app/lab/version.h"

int main(int argc, char** argv) {
  CLI::App app{"rlpr-lab: reinforcement learning with qualitative spatial abstraction (le-RLPR)"};
  app.set_version_flag("--version", lab::version());
  app.require_subcommand(0, 1);
  cli::addCommands(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  if (app.get_subcommands().empty()) {
    std::printf("%s\n", app.help().c_str());
    return 0;
  }
  return 0;
}
