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

/// Registers `render`, `plot` and `video` (app/cli/cmd_render.cpp).
void addRenderCommands(CLI::App& app);

/// Registers `grid`, grid world mode (app/cli/cmd_grid.cpp).
void addGridCommand(CLI::App& app);

/// Registers `gui [MAP]`, the editor and live view in a window (app/gui/gui_command.cpp).
void addGuiCommand(CLI::App& app);

/// Registers `experiment` with run, status, list and cell (app/cli/cmd_experiment.cpp).
void addExperimentCommands(CLI::App& app);

/// Registers `demo`, the headless main job (app/cli/cmd_demo.cpp).
void addDemoCommand(CLI::App& app);

}  // namespace cli
