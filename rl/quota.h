// The pi*-preservation quota q_pi* of an abstraction (book §4.4.2).
#pragma once

#include <cstddef>
#include <vector>

#include "rl/observation.h"

namespace rl {

/// One sampled state: its abstracted observation kappa(s) and the reference policy's action.
struct QuotaSample {
  Observation abstracted;
  int action = 0;
};

/// q_pi* and the class counts it came from.
struct QuotaResult {
  /// q_pi* = (1/N) sum over classes c of max_a n(c, a), where n(c, a) counts the samples of
  /// abstraction class c (equal discrete abstracted observation) with reference action a: the
  /// share of samples whose action equals their class's majority action (one majority action
  /// per class on ties). 1 iff every class is consistent with the reference policy; 0 if empty.
  double quota = 0.0;
  size_t samples = 0;     ///< N
  size_t classes = 0;     ///< distinct abstraction classes
  size_t consistent = 0;  ///< classes whose samples all share one action
};

/// q_pi* of the samples (actions must be >= 0).
QuotaResult piStarQuota(const std::vector<QuotaSample>& samples);

}  // namespace rl
