#include "app/cli/commands.h"

namespace cli {

void addCommands(CLI::App& app) {
  addMapCommands(app);
  addTrainCommands(app);
  addObserveCommand(app);
  addSimulateCommand(app);
  addTransferCommands(app);
}

}  // namespace cli
