#include "rl/learners.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace rl {

const std::vector<Named<LearnerKind>>& learnerNames() {
  static const std::vector<Named<LearnerKind>> kNames = {{LearnerKind::kQLambda, "q-lambda"},
                                                         {LearnerKind::kQ, "q"},
                                                         {LearnerKind::kSarsaLambda, "sarsa-lambda"}};
  return kNames;
}

void TraceList::clear() {
  for (const Entry& en : entries_)
    slot_[static_cast<size_t>(featureBlock(en.feature))][featureRow(en.feature)] = -1;
  entries_.clear();
}

int32_t& TraceList::slot(uint32_t f) {
  auto& map = slot_[static_cast<size_t>(featureBlock(f))];
  const size_t r = featureRow(f);
  // Grows only when a new table row shows up, never in steady state.
  if (r >= map.size()) map.resize(std::max(2 * map.size(), r + 1), -1);
  return map[r];
}

void TraceList::remove(size_t i) {
  const Entry gone = entries_[i];
  slot(gone.feature) = -1;
  if (i + 1 != entries_.size()) {
    entries_[i] = entries_.back();
    slot(entries_[i].feature) = static_cast<int32_t>(i);
  }
  entries_.pop_back();
}

void TraceList::replace(const FeatureVec& s, int a) {
  for (int k = 0; k < s.count; ++k) {
    const uint32_t f = s.id[static_cast<size_t>(k)];
    int32_t& idx = slot(f);
    if (idx >= 0) {
      // The feature's other action (if any) loses its trace; the chosen one is set to 1.
      entries_[static_cast<size_t>(idx)] = Entry{f, a, 1.0};
    } else {
      idx = static_cast<int32_t>(entries_.size());
      entries_.push_back(Entry{f, a, 1.0});
    }
  }
}

void TraceList::decay(double factor, double cutoff) {
  for (size_t i = 0; i < entries_.size();) {
    entries_[i].e *= factor;
    if (entries_[i].e < cutoff) {
      remove(i);  // the last entry moves to i: look at i again
    } else {
      ++i;
    }
  }
}

double TraceList::trace(uint32_t f, int a) const {
  const auto& map = slot_[static_cast<size_t>(featureBlock(f))];
  const size_t r = featureRow(f);
  if (r >= map.size() || map[r] < 0) return 0.0;
  const Entry& en = entries_[static_cast<size_t>(map[r])];
  return en.action == a ? en.e : 0.0;
}

double advantageCorrection(const LinearQ& q, const FeatureVec& s, int a, double advantage) {
  if (advantage == 0.0) return 0.0;
  double values[kMaxActions];
  q.values(s, values);
  return advantage * (*std::max_element(values, values + q.numActions()) - values[a]);
}

Learner::Learner(LearnerKind kind, const LearnerParams& params) : kind_(kind), params_(params) {}

double Learner::update(LinearQ& q, const FeatureVec& s, int a, double r, const double* nextQ,
                       int nextAction, int duration) {
  assert(duration >= 1);
  const double gamma = duration == 1 ? params_.gamma : std::pow(params_.gamma, duration);
  if (kind_ == LearnerKind::kQ)
    return qLearningUpdate(q, s, a, r, nextQ, params_.alpha, gamma, params_.rule);
  assert(s.count > 0);
  const int n = q.numActions();
  // Target: r + gamma max_b Q(s', b) (Watkins) or r + gamma Q(s', a') (SARSA); r if terminal.
  double target = r;
  bool keepTraces = nextQ != nullptr;
  if (nextQ) {
    const double best = *std::max_element(nextQ, nextQ + n);
    if (kind_ == LearnerKind::kSarsaLambda) {
      target += gamma * nextQ[nextAction];
    } else {
      target += gamma * best;
      keepTraces = nextQ[nextAction] == best;  // Watkins: cut after an exploratory action
    }
  }
  const UpdateRule& rule = params_.rule;
  const double value = q.value(s, a);
  const double delta = target - value - advantageCorrection(q, s, a, rule.advantage);
  // A-CMAC: target - w_i = delta + (Q - w_i); the traces carry alpha * e * delta (e = 1 on s),
  // and s's own tiles also get alpha (Q - w_i), read before any weight changes.
  std::array<double, kMaxActiveFeatures> pull{};
  if (rule.averager)
    for (int k = 0; k < s.count; ++k)
      pull[static_cast<size_t>(k)] =
          params_.alpha * (value - q.row(s.id[static_cast<size_t>(k)])[a]);
  traces_.replace(s, a);
  const double step = (rule.averager ? params_.alpha : params_.alpha / s.count) * delta;
  // The structure block (TSTC's theta_S) may learn with a smaller step than the task block.
  const double steps[2] = {step, rule.averager ? step : step * rule.structureStep};
  for (const TraceList::Entry& en : traces_.entries())
    q.row(en.feature)[en.action] += steps[featureBlock(en.feature)] * en.e;
  if (rule.averager)
    for (int k = 0; k < s.count; ++k)
      q.row(s.id[static_cast<size_t>(k)])[a] += pull[static_cast<size_t>(k)];
  if (keepTraces) {
    traces_.decay(gamma * params_.lambda, params_.traceCutoff);
  } else {
    traces_.clear();
  }
  return delta;
}

double qLearningUpdate(LinearQ& q, const FeatureVec& s, int a, double r, const double* nextQ,
                       double alpha, double gamma, const UpdateRule& rule) {
  assert(s.count > 0);
  double target = r;
  if (nextQ) target += gamma * *std::max_element(nextQ, nextQ + q.numActions());
  target -= advantageCorrection(q, s, a, rule.advantage);
  const double delta = target - q.value(s, a);
  if (rule.averager) {
    for (int k = 0; k < s.count; ++k) {
      double& w = q.row(s.id[static_cast<size_t>(k)])[a];
      w += alpha * (target - w);
    }
    return delta;
  }
  const double step = alpha / s.count * delta;
  const double steps[2] = {step, step * rule.structureStep};
  for (int k = 0; k < s.count; ++k) {
    const uint32_t f = s.id[static_cast<size_t>(k)];
    q.row(f)[a] += steps[featureBlock(f)];
  }
  return delta;
}

double tdZeroUpdate(LinearQ& v, const FeatureVec& s, double r, const FeatureVec* next, double alpha,
                    double gamma) {
  assert(s.count > 0);
  const double target = r + (next ? gamma * v.value(*next, 0) : 0.0);
  const double delta = target - v.value(s, 0);
  const double step = alpha / s.count * delta;
  for (int k = 0; k < s.count; ++k) v.row(s.id[static_cast<size_t>(k)])[0] += step;
  return delta;
}

}  // namespace rl
