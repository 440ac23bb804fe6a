#include "rl/quota.h"

#include <algorithm>
#include <cassert>
#include <map>

#include "rl/obs_index.h"

namespace rl {

QuotaResult piStarQuota(const std::vector<QuotaSample>& samples) {
  QuotaResult r;
  r.samples = samples.size();
  if (samples.empty()) return r;
  // Count n(c, a) per class c.
  ObsIndex classes;
  std::vector<std::map<int, size_t>> counts;
  for (const QuotaSample& s : samples) {
    assert(s.action >= 0);
    const auto c = static_cast<size_t>(classes.insert(s.abstracted));
    if (c == counts.size()) counts.emplace_back();
    ++counts[c][s.action];
  }
  size_t agreeing = 0;
  for (const auto& perAction : counts) {
    size_t majority = 0;
    for (const auto& [action, n] : perAction) majority = std::max(majority, n);
    agreeing += majority;
    if (perAction.size() == 1) ++r.consistent;
  }
  r.classes = counts.size();
  r.quota = static_cast<double>(agreeing) / static_cast<double>(samples.size());
  return r;
}

}  // namespace rl
