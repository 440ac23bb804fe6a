#include "rl/linear_q.h"

namespace rl {

LinearQ::LinearQ(int numActions, std::array<double, 2> init)
    : numActions_(numActions), init_(init) {
  assert(numActions >= 1 && numActions <= kMaxActions);
}

uint32_t LinearQ::addRow(int block) {
  auto& w = w_[static_cast<size_t>(block)];
  const auto r = static_cast<uint32_t>(w.size() / width());
  assert(r <= kRowMask);
  w.insert(w.end(), width(), init_[static_cast<size_t>(block)]);
  return featureId(block, r);
}

void LinearQ::resetBlock(int block, size_t rows) {
  w_[static_cast<size_t>(block)].assign(rows * width(), init_[static_cast<size_t>(block)]);
}

void LinearQ::values(const FeatureVec& s, double* out) const {
  for (int a = 0; a < numActions_; ++a) out[a] = 0.0;
  for (int i = 0; i < s.count; ++i) {
    const double* r = row(s.id[static_cast<size_t>(i)]);
    for (int a = 0; a < numActions_; ++a) out[a] += r[a];
  }
  for (int a = 0; a < numActions_; ++a) out[a] = s.bias + s.scale * out[a];
}

}  // namespace rl
