// The state of the project's generator (base/random.h) as text, for checkpoints of training
// runs: a generator restored from saveState continues the sequence it was saved in.
#pragma once

#include <sstream>
#include <string>

#include "base/random.h"

namespace base {

/// The generator's whole state as text (the standard library's stream form of the engine). The
/// form is the one of the standard library this was built with, so a checkpoint is read back
/// by the same build.
inline std::string saveState(const Rng& rng) {
  std::ostringstream out;
  out << rng;
  return out.str();
}

/// Sets `rng` to a state written by saveState; false (rng unchanged) if `text` is not one.
inline bool restoreState(Rng& rng, const std::string& text) {
  std::istringstream in(text);
  Rng restored;
  in >> restored;
  if (in.fail()) return false;
  in >> std::ws;
  if (!in.eof()) return false;
  rng = restored;
  return true;
}

}  // namespace base
