// Named ablations of le-RLPR (book §6.4, §7.2): each name stands for a few configuration
// assignments, applied like --set, so a run's config.json holds the plain fields it ran with.
#pragma once

#include <string>
#include <vector>

#include "app/lab/config.h"

namespace lab {

/// One named ablation: what it changes and the assignments ("path=value") that do it.
struct Ablation {
  std::string name;
  std::string description;
  std::vector<std::string> sets;
};

/// Every named ablation, in documentation order.
const std::vector<Ablation>& ablations();

/// Help text of an --ablation flag: what it does and the names.
std::string ablationHelp();

/// Applies ablation `name` to config; false with a message listing the names if unknown.
bool applyAblation(TrainConfig& config, const std::string& name, std::string& error);

}  // namespace lab
