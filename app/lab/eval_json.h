// One evaluation as JSON, the same keys in summary.json, transfer.json and `eval --json`.
#pragma once

#include <nlohmann/json.hpp>

#include "app/lab/session.h"

namespace lab {

/// success_rate, collision_rate, mean_steps, mean_return, path_ratio of one evaluation.
inline nlohmann::ordered_json evalJson(const EvalRecord& e) {
  nlohmann::ordered_json j;
  j["success_rate"] = e.successRate;
  j["collision_rate"] = e.collisionRate;
  j["mean_steps"] = e.meanSteps;
  j["mean_return"] = e.meanReturn;
  j["path_ratio"] = e.meanPathRatio;
  return j;
}

}  // namespace lab
