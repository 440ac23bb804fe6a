// Registration of the headless subcommands (one file per command family).
#pragma once

#include <CLI/CLI.hpp>

namespace cli {

/// Registers every subcommand on the application.
void addCommands(CLI::App& app);

}  // namespace cli
