#include "app/cli/commands.h"

namespace cli {

void addCommands(CLI::App& app) {
  addMapCommands(app);
  addSimulateCommand(app);
}

}  // namespace cli
