#include "rl/apsst.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "base/random.h"
#include "rl/policy.h"

namespace rl {

bool normalizeByMaxAbs(double* q, int n) {
  double m = 0.0;
  for (int a = 0; a < n; ++a) m = std::max(m, std::abs(q[a]));
  if (m == 0.0) return false;
  for (int a = 0; a < n; ++a) q[a] /= m;
  return true;
}

const StructureStats* ApsstResult::find(const Observation& structure) const {
  const int32_t id = index.find(structure);
  return id < 0 ? nullptr : &structures[static_cast<size_t>(id)];
}

const StructureStats* ApsstResult::lookup(const Observation& o) const {
  return find(projectDims(o, structureDims));
}

ApsstResult computeApsst(const Agent& agent, uint64_t minVisits) {
  ApsstResult r;
  r.structureDims = agent.schema().structureDims;
  const int n = agent.numActions();
  r.numActions = n;
  // Pass 1: sum the normalised Q of every omega into its structure's Q_S.
  std::vector<int32_t> classOf(agent.learnedCount(), -1);
  double q[kMaxActions];
  for (size_t i = 0; i < agent.learnedCount(); ++i) {
    if (agent.learnedVisits(i) < minVisits) {
      ++r.rare;
      continue;
    }
    agent.learnedQValues(i, q);
    if (!normalizeByMaxAbs(q, n)) {
      ++r.skipped;
      continue;
    }
    bool isNew = false;
    const int32_t id =
        r.index.insert(projectDims(agent.learnedObservation(i), r.structureDims), &isNew);
    if (isNew) {
      r.structures.emplace_back();
      r.structures.back().structure = r.index.at(static_cast<size_t>(id));
    }
    StructureStats& s = r.structures[static_cast<size_t>(id)];
    for (int a = 0; a < n; ++a) s.qs[static_cast<size_t>(a)] += q[a];
    ++s.samples;
    s.visits += agent.learnedVisits(i);
    classOf[i] = id;
  }
  // Means and pi_S (lowest action on ties, so the result does not depend on a generator).
  for (StructureStats& s : r.structures) {
    for (int a = 0; a < n; ++a) s.qs[static_cast<size_t>(a)] /= static_cast<double>(s.samples);
    s.action = static_cast<int>(std::max_element(s.qs.begin(), s.qs.begin() + n) - s.qs.begin());
  }
  // Pass 2: conf = share of samples for which pi_S is one of their greedy actions.
  for (size_t i = 0; i < classOf.size(); ++i) {
    if (classOf[i] < 0) continue;
    StructureStats& s = r.structures[static_cast<size_t>(classOf[i])];
    agent.learnedQValues(i, q);
    if (isGreedy(q, n, s.action)) s.conf += 1.0;
  }
  double weighted = 0.0;
  double total = 0.0;
  for (StructureStats& s : r.structures) {
    s.conf /= static_cast<double>(s.samples);
    weighted += s.conf * static_cast<double>(s.visits);
    total += static_cast<double>(s.visits);
  }
  r.conf = total > 0.0 ? weighted / total : 0.0;
  return r;
}

bool initFromStructure(Agent& agent, const ApsstResult& result, const ApsstConfig& config) {
  if (metricMethod(agent.method()) || agent.schema().structureDims != result.structureDims ||
      agent.numActions() != result.numActions)
    return false;
  double v[kMaxActions];
  for (const StructureStats& s : result.structures) {
    for (int a = 0; a < result.numActions; ++a)
      v[a] = config.seedScale * s.qs[static_cast<size_t>(a)];
    agent.seedStructure(s.structure, v);
  }
  return true;
}

StructurePolicy::StructurePolicy(ApsstResult result, const ApsstConfig& config)
    : result_(std::move(result)), config_(config) {
  assert(config_.fallback == "random" || config_.fallback == "nearest");
}

const StructureStats* StructurePolicy::nearest(const Observation& structure) const {
  const StructureStats* best = nullptr;
  int bestDistance = kMaxDims + 1;
  for (const StructureStats& s : result_.structures) {
    int d = 0;
    for (int i = 0; i < structure.n; ++i)
      d += s.structure.v[static_cast<size_t>(i)] != structure.v[static_cast<size_t>(i)];
    if (d < bestDistance || (d == bestDistance && s.visits > best->visits)) {
      best = &s;
      bestDistance = d;
    }
  }
  return best;
}

int StructurePolicy::act(const Observation& o, std::mt19937_64& rng) const {
  const Observation structure = projectDims(o, result_.structureDims);
  const StructureStats* s = result_.find(structure);
  if (!s && config_.fallback == "nearest") s = nearest(structure);
  if (!s)
    return static_cast<int>(base::uniformIndex(rng, static_cast<uint64_t>(result_.numActions)));
  return greedyAction(s->qs.data(), result_.numActions, rng);
}

HierarchicalQ::HierarchicalQ(const Agent& task, const ApsstResult& structure, double mu)
    : task_(&task), structure_(&structure), mu_(mu) {
  assert(task.numActions() == structure.numActions && mu >= 0.0 && mu <= 1.0);
}

void HierarchicalQ::qValues(const Observation& o, double* out) const {
  const int n = task_->numActions();
  task_->qValues(o, out);
  normalizeByMaxAbs(out, n);
  const StructureStats* s = structure_->lookup(o);
  for (int a = 0; a < n; ++a)
    out[a] = mu_ * out[a] + (1.0 - mu_) * (s ? s->qs[static_cast<size_t>(a)] : 0.0);
}

int HierarchicalQ::greedyAction(const Observation& o, std::mt19937_64& rng) const {
  double q[kMaxActions];
  qValues(o, q);
  return rl::greedyAction(q, task_->numActions(), rng);
}

}  // namespace rl
