// Registration of the headless subcommands (one file per command family).
#pragma once

#include <CLI/CLI.hpp>

namespace cli {

/// Registers every subcommand on the application.
void addCommands(CLI::App& app);

/// Registers `map` with validate, info, export, import and convert (app/cli/cmd_map.cpp).
void addMapCommands(CLI::App& app);

/// Registers `train` and `eval` (app/cli/cmd_train.cpp).
void addTrainCommands(CLI::App& app);

/// Registers `observe` (app/cli/cmd_observe.cpp).
void addObserveCommand(CLI::App& app);

/// Registers `simulate` (app/cli/cmd_simulate.cpp).
void addSimulateCommand(CLI::App& app);

/// Registers `analyze` and `transfer` (app/cli/cmd_transfer.cpp).
void addTransferCommands(CLI::App& app);

}  // namespace cli
