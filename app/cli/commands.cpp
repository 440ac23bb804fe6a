#include "app/cli/commands.h"

namespace cli {

void addCommands(CLI::App& app) { (void)app; }

}  // namespace cli
