// The abstraction framework of book ch. 4 (4.2.2-4.2.4) as composable operators κ on
// observations: aspectualization, coarsening, conceptual classification, and their composition.
// Each operator is built for one input schema and knows the schema of its output. apply() is
// allocation-free, so abstractions may run per step. The quota q_π* of an abstraction is in
// rl/quota.h (apply κ, then piStarQuota).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "rl/observation.h"

namespace rl {

/// An abstraction κ: O -> O' on observations of one input schema.
class Abstraction {
 public:
  virtual ~Abstraction();
  /// Writes κ(in) into out; `in` must follow the input schema. Allocation-free.
  virtual void apply(const Observation& in, Observation& out) const = 0;
  /// Schema of the output observations.
  virtual const Schema& schema() const = 0;
  /// Number of discrete dimensions of the input this abstraction was built for.
  virtual int inputDims() const = 0;
};

/// Aspectualization (4.2.2): keeps the features of an index set I^κ, in the given order.
/// Continuous values pass through unchanged. Task / structure dims follow their features.
class Aspectualization : public Abstraction {
 public:
  /// keep: indices into the input's discrete dims (each in range, no repeats).
  Aspectualization(const Schema& input, std::vector<int> keep);
  void apply(const Observation& in, Observation& out) const override;
  const Schema& schema() const override { return schema_; }
  int inputDims() const override { return inputDims_; }
  /// The index set I^κ.
  const std::vector<int>& indices() const { return keep_; }

 private:
  std::vector<int> keep_;
  Schema schema_;
  int inputDims_ = 0;
};

/// tsd: the aspectualization to the task-space dims of a schema (book 5.2).
Aspectualization tsd(const Schema& schema);
/// ssd: the aspectualization to the structure-space dims of a schema (book 5.2).
Aspectualization ssd(const Schema& schema);

/// One per-feature many-to-one map of a coarsening: table[value] is the coarse value.
struct FeatureMap {
  int dim = 0;                 ///< input dimension the map applies to
  std::vector<int16_t> table;  ///< one entry per value 0..maxValues[dim], each >= 0
};

/// Coarsening (4.2.3): replaces the values of some features by coarser ones through per-feature
/// maps; other features are unchanged. ⊥ (kBottom) stays ⊥. The output keeps the dims, names
/// and task / structure sets; maxValues become the largest mapped value.
class Coarsening : public Abstraction {
 public:
  /// maps: at most one per dim, each table covering 0..input.maxValues[dim].
  Coarsening(const Schema& input, std::vector<FeatureMap> maps);
  void apply(const Observation& in, Observation& out) const override;
  const Schema& schema() const override { return schema_; }
  int inputDims() const override { return static_cast<int>(schema_.names.size()); }

  /// Table of the map value -> min(value, cap) for values 0..maxValue.
  static std::vector<int16_t> capTable(int maxValue, int cap);
  /// Table of the map value -> value / width (integer bins) for values 0..maxValue.
  static std::vector<int16_t> binTable(int maxValue, int width);

 private:
  std::vector<std::vector<int16_t>> tables_;  // per dim; empty = identity
  Schema schema_;
};

/// A new feature of a conceptual classification, computed from a group of input features.
struct Concept {
  std::string name;         ///< name of the new feature
  std::vector<int> inputs;  ///< the input dims it is computed from
  int maxValue = 1;         ///< its p^max: the function returns 0..maxValue (or ⊥)
  /// The classifier: input values (in `inputs` order) -> new value. Must not allocate.
  std::function<int16_t(std::span<const int16_t>)> classify;
};

/// A concept that looks its value up in a table indexed by the input values in mixed radix
/// (first input most significant, radix maxValues[i] + 1). An input ⊥ gives ⊥.
Concept lookupConcept(const Schema& input, std::string name, std::vector<int> inputs,
                      std::vector<int16_t> table);

/// Conceptual classification (4.2.4): the output features are the given concepts, in order.
/// A concept is task (structure) space iff all its inputs are. Continuous values pass through.
class ConceptualClassification : public Abstraction {
 public:
  ConceptualClassification(const Schema& input, std::vector<Concept> concepts);
  void apply(const Observation& in, Observation& out) const override;
  const Schema& schema() const override { return schema_; }
  int inputDims() const override { return inputDims_; }

 private:
  std::vector<Concept> concepts_;
  Schema schema_;
  int inputDims_ = 0;
};

/// Composition κ_k ∘ … ∘ κ_1: applies the stages in order; each stage must have been built for
/// its predecessor's output schema.
class ComposedAbstraction : public Abstraction {
 public:
  /// stages: at least one, stages[i + 1] built on stages[i]->schema().
  explicit ComposedAbstraction(std::vector<std::unique_ptr<Abstraction>> stages);
  void apply(const Observation& in, Observation& out) const override;
  const Schema& schema() const override { return stages_.back()->schema(); }
  int inputDims() const override { return stages_.front()->inputDims(); }

 private:
  std::vector<std::unique_ptr<Abstraction>> stages_;
};

}  // namespace rl
