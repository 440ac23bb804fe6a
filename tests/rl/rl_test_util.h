// Small builders shared by the rl tests: hand-written observations and schemas.
#pragma once

#include <initializer_list>
#include <string>
#include <vector>

#include "rl/observation.h"

namespace rl::test {

/// An observation with the given discrete values (no continuous part).
inline Observation obs(std::initializer_list<int> values) {
  Observation o;
  for (int v : values) o.v[static_cast<size_t>(o.n++)] = static_cast<int16_t>(v);
  return o;
}

/// A schema from its parts: dimension names with their p^max, the task and structure index
/// sets, and the names of continuous values (metric tests).
inline Schema makeSchema(std::vector<std::string> names, std::vector<int> maxValues,
                         std::vector<int> taskDims, std::vector<int> structureDims,
                         std::vector<std::string> continuousNames = {}) {
  Schema s;
  s.names = std::move(names);
  s.maxValues = std::move(maxValues);
  s.taskDims = std::move(taskDims);
  s.structureDims = std::move(structureDims);
  s.continuousNames = std::move(continuousNames);
  return s;
}

}  // namespace rl::test
