#include "app/cli/requests.h"

#include <cstdio>
#include <fstream>
#include <sstream>

#include "app/cli/common.h"
#include "app/lab/ablations.h"

namespace cli {

void ConfigRequest::add(CLI::App* cmd) {
  cmd->add_option("--config", configFile, "JSON file with any configuration fields");
  cmd->add_option("--map", map, "map file (default maps/office.json)");
  cmd->add_option("--repr", repr,
                  "representation: le-rlpr, rlpr, task-space, point-landmarks, metric");
  cmd->add_option("--method", method,
                  "auto, tstc, plain; on metric tiles, acmac or grid (train: also sitsa)");
  cmd->add_option("--ablation", ablations, lab::ablationHelp());
  cmd->add_option("--seed", seed, "seed of the run");
  cmd->add_option("--episodes", episodes, "training episodes");
  cmd->add_option("--set", sets, "PATH=VALUE: set any configuration field (repeatable)");
  cmd->add_flag("--help-config", helpConfig, "list every configuration field and exit");
}

lab::TrainConfig ConfigRequest::build() const {
  lab::TrainConfig c;
  std::string error;
  if (!configFile.empty()) {
    std::ifstream in(configFile);
    if (!in) fail(configFile + ": cannot open");
    std::stringstream ss;
    ss << in.rdbuf();
    if (!lab::configFromJson(ss.str(), configFile, c, error)) fail(error);
  }
  for (const auto& a : ablations)
    if (!lab::applyAblation(c, a, error)) fail("--ablation: " + error);
  if (!map.empty()) c.map = map;
  if (!repr.empty() && !lab::setConfigValue(c, "repr", repr, error)) fail(error);
  if (!method.empty() && !lab::setConfigValue(c, "method", method, error)) fail(error);
  if (seed >= 0) c.seed = static_cast<uint64_t>(seed);
  if (episodes >= 0) c.episodes = episodes;
  for (const auto& s : sets)
    if (!lab::setConfigField(c, s, error)) fail(error);
  // Re-validate the values given by flags through the same checks as the file.
  if (!lab::configFromJson(lab::configToJson(c), "command line", c, error)) fail(error);
  if (helpConfig) {
    std::printf("%s", lab::describeConfig(c).c_str());
    throw CLI::Success();
  }
  return c;
}

}  // namespace cli
