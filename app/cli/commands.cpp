#include "app/cli/commands.h"

namespace cli {

void addCommands(CLI::App& app) {
  addMapCommands(app);
  addTrainCommands(app);
  addObserveCommand(app);
  addDemoCommand(app);
  addSimulateCommand(app);
  addTransferCommands(app);
  addRenderCommands(app);
  addGridCommand(app);
  addExperimentCommands(app);
  addGuiCommand(app);
}

}  // namespace cli
