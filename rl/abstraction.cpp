// Abstraction operators of book ch. 4.
#include "rl/abstraction.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <utility>

namespace rl {
namespace {

bool contains(const std::vector<int>& set, int i) {
  return std::find(set.begin(), set.end(), i) != set.end();
}

// Index of i within keep, or -1.
int positionOf(const std::vector<int>& keep, int i) {
  auto it = std::find(keep.begin(), keep.end(), i);
  return it == keep.end() ? -1 : static_cast<int>(it - keep.begin());
}

void copyContinuous(const Observation& in, Observation& out) {
  out.nc = in.nc;
  for (int i = 0; i < in.nc; ++i) out.c[static_cast<size_t>(i)] = in.c[static_cast<size_t>(i)];
}

}  // namespace

Abstraction::~Abstraction() = default;

// ---- Aspectualization --------------------------------------------------------------------

Aspectualization::Aspectualization(const Schema& input, std::vector<int> keep)
    : keep_(std::move(keep)), inputDims_(static_cast<int>(input.names.size())) {
  assert(static_cast<int>(keep_.size()) <= kMaxDims);
  for (int k : keep_) {
    assert(k >= 0 && k < inputDims_);
    schema_.names.push_back(input.names[static_cast<size_t>(k)]);
    schema_.maxValues.push_back(input.maxValues[static_cast<size_t>(k)]);
  }
  // Task / structure dims keep their role at their new position, in input order.
  for (int t : input.taskDims)
    if (int p = positionOf(keep_, t); p >= 0) schema_.taskDims.push_back(p);
  for (int s : input.structureDims)
    if (int p = positionOf(keep_, s); p >= 0) schema_.structureDims.push_back(p);
  schema_.continuousNames = input.continuousNames;
}

void Aspectualization::apply(const Observation& in, Observation& out) const {
  assert(in.n == inputDims_);
  const int n = static_cast<int>(keep_.size());
  for (int i = 0; i < n; ++i)
    out.v[static_cast<size_t>(i)] = in.v[static_cast<size_t>(keep_[static_cast<size_t>(i)])];
  out.n = n;
  copyContinuous(in, out);
}

Aspectualization tsd(const Schema& schema) { return Aspectualization(schema, schema.taskDims); }

Aspectualization ssd(const Schema& schema) {
  return Aspectualization(schema, schema.structureDims);
}

// ---- Coarsening ----------------------------------------------------------------------------

Coarsening::Coarsening(const Schema& input, std::vector<FeatureMap> maps)
    : tables_(input.names.size()), schema_(input) {
  for (FeatureMap& m : maps) {
    const auto dim = static_cast<size_t>(m.dim);
    assert(m.dim >= 0 && dim < tables_.size() && tables_[dim].empty());
    assert(static_cast<int>(m.table.size()) == input.maxValues[dim] + 1);
    assert(std::all_of(m.table.begin(), m.table.end(), [](int16_t v) { return v >= 0; }));
    schema_.maxValues[dim] = *std::max_element(m.table.begin(), m.table.end());
    tables_[dim] = std::move(m.table);
  }
}

void Coarsening::apply(const Observation& in, Observation& out) const {
  assert(in.n == static_cast<int>(tables_.size()));
  for (size_t i = 0; i < tables_.size(); ++i) {
    const int16_t v = in.v[i];
    const auto& t = tables_[i];
    assert(v == kBottom || t.empty() || (v >= 0 && static_cast<size_t>(v) < t.size()));
    out.v[i] = (t.empty() || v == kBottom) ? v : t[static_cast<size_t>(v)];
  }
  out.n = in.n;
  copyContinuous(in, out);
}

std::vector<int16_t> Coarsening::capTable(int maxValue, int cap) {
  std::vector<int16_t> t;
  for (int v = 0; v <= maxValue; ++v) t.push_back(static_cast<int16_t>(std::min(v, cap)));
  return t;
}

std::vector<int16_t> Coarsening::binTable(int maxValue, int width) {
  assert(width >= 1);
  std::vector<int16_t> t;
  for (int v = 0; v <= maxValue; ++v) t.push_back(static_cast<int16_t>(v / width));
  return t;
}

// ---- Conceptual classification --------------------------------------------------------------

Concept lookupConcept(const Schema& input, std::string name, std::vector<int> inputs,
                      std::vector<int16_t> table) {
  std::vector<int> radix;
  size_t size = 1;
  for (int i : inputs) {
    radix.push_back(input.maxValues[static_cast<size_t>(i)] + 1);
    size *= static_cast<size_t>(radix.back());
  }
  assert(table.size() == size);
  (void)size;
  const int16_t maxValue = table.empty() ? 0 : *std::max_element(table.begin(), table.end());
  Concept c;
  c.name = std::move(name);
  c.inputs = std::move(inputs);
  c.maxValue = maxValue;
  c.classify = [radix = std::move(radix), table = std::move(table)](std::span<const int16_t> v) {
    size_t index = 0;
    for (size_t i = 0; i < v.size(); ++i) {
      if (v[i] == kBottom) return kBottom;
      index = index * static_cast<size_t>(radix[i]) + static_cast<size_t>(v[i]);
    }
    return table[index];
  };
  return c;
}

ConceptualClassification::ConceptualClassification(const Schema& input,
                                                   std::vector<Concept> concepts)
    : concepts_(std::move(concepts)), inputDims_(static_cast<int>(input.names.size())) {
  assert(static_cast<int>(concepts_.size()) <= kMaxDims);
  for (size_t k = 0; k < concepts_.size(); ++k) {
    const Concept& c = concepts_[k];
    assert(c.classify && !c.inputs.empty() && static_cast<int>(c.inputs.size()) <= kMaxDims);
    bool task = true, structure = true;
    for (int i : c.inputs) {
      assert(i >= 0 && i < inputDims_);
      task = task && contains(input.taskDims, i);
      structure = structure && contains(input.structureDims, i);
    }
    schema_.names.push_back(c.name);
    schema_.maxValues.push_back(c.maxValue);
    if (task) schema_.taskDims.push_back(static_cast<int>(k));
    if (structure) schema_.structureDims.push_back(static_cast<int>(k));
  }
  schema_.continuousNames = input.continuousNames;
}

void ConceptualClassification::apply(const Observation& in, Observation& out) const {
  assert(in.n == inputDims_);
  std::array<int16_t, kMaxDims> group{};
  const int n = static_cast<int>(concepts_.size());
  for (int k = 0; k < n; ++k) {
    const Concept& c = concepts_[static_cast<size_t>(k)];
    for (size_t i = 0; i < c.inputs.size(); ++i) group[i] = in.v[static_cast<size_t>(c.inputs[i])];
    out.v[static_cast<size_t>(k)] =
        c.classify(std::span<const int16_t>(group.data(), c.inputs.size()));
  }
  out.n = n;
  copyContinuous(in, out);
}

// ---- Composition ----------------------------------------------------------------------------

ComposedAbstraction::ComposedAbstraction(std::vector<std::unique_ptr<Abstraction>> stages)
    : stages_(std::move(stages)) {
  assert(!stages_.empty());
  for (size_t i = 1; i < stages_.size(); ++i)
    assert(stages_[i]->inputDims() == static_cast<int>(stages_[i - 1]->schema().names.size()));
}

void ComposedAbstraction::apply(const Observation& in, Observation& out) const {
  // Ping-pong between two stack buffers; the last stage writes into out.
  std::array<Observation, 2> tmp;
  const Observation* src = &in;
  for (size_t i = 0; i < stages_.size(); ++i) {
    Observation* dst = (i + 1 == stages_.size()) ? &out : &tmp[i % 2];
    stages_[i]->apply(*src, *dst);
    src = dst;
  }
}

}  // namespace rl
