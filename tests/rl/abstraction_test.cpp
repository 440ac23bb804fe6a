// Abstraction operators of book ch. 4: aspectualization (tsd / ssd), coarsening, conceptual
// classification and composition.
#include "rl/abstraction.h"

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

namespace rl {
namespace {

// A small le-RLPR-like schema: colours c1..c3 (0..7, task space), bits R1..R4 (structure).
Schema smallSchema() {
  Schema s;
  s.names = {"c1", "c2", "c3", "R1", "R2", "R3", "R4"};
  s.maxValues = {7, 7, 7, 1, 1, 1, 1};
  s.taskDims = {0, 1, 2};
  s.structureDims = {3, 4, 5, 6};
  return s;
}

Observation obs(std::vector<int16_t> values) {
  Observation o;
  o.n = static_cast<int>(values.size());
  for (size_t i = 0; i < values.size(); ++i) o.v[i] = values[i];
  return o;
}

std::vector<int16_t> values(const Observation& o) {
  return std::vector<int16_t>(o.v.begin(), o.v.begin() + o.n);
}

TEST(Aspectualization, KeepsIndexSetInOrderWithNamesAndRoles) {
  const Aspectualization a(smallSchema(), {4, 0, 6});
  EXPECT_EQ(a.indices(), (std::vector<int>{4, 0, 6}));
  EXPECT_EQ(a.inputDims(), 7);
  EXPECT_EQ(a.schema().names, (std::vector<std::string>{"R2", "c1", "R4"}));
  EXPECT_EQ(a.schema().maxValues, (std::vector<int>{1, 7, 1}));
  EXPECT_EQ(a.schema().taskDims, (std::vector<int>{1}));
  EXPECT_EQ(a.schema().structureDims, (std::vector<int>{0, 2}));
  Observation in = obs({5, 6, 7, 0, 1, 0, 1});
  in.nc = 1;
  in.c[0] = 2.5;
  Observation out;
  a.apply(in, out);
  EXPECT_EQ(values(out), (std::vector<int16_t>{1, 5, 1}));
  EXPECT_EQ(out.nc, 1);
  EXPECT_EQ(out.c[0], 2.5);
}

TEST(Aspectualization, TsdAndSsdSplitTaskAndStructure) {
  const Schema s = smallSchema();
  const Aspectualization t = tsd(s);
  const Aspectualization st = ssd(s);
  EXPECT_EQ(t.schema().names, (std::vector<std::string>{"c1", "c2", "c3"}));
  EXPECT_EQ(t.schema().taskDims, (std::vector<int>{0, 1, 2}));
  EXPECT_TRUE(t.schema().structureDims.empty());
  EXPECT_EQ(st.schema().names, (std::vector<std::string>{"R1", "R2", "R3", "R4"}));
  EXPECT_EQ(st.schema().structureDims, (std::vector<int>{0, 1, 2, 3}));
  EXPECT_TRUE(st.schema().taskDims.empty());
  const Observation in = obs({3, 0, 2, 1, 1, 0, 1});
  Observation o1, o2;
  t.apply(in, o1);
  st.apply(in, o2);
  EXPECT_EQ(values(o1), (std::vector<int16_t>{3, 0, 2}));
  EXPECT_EQ(values(o2), (std::vector<int16_t>{1, 1, 0, 1}));
  // Observations differing only in task space share their structure class.
  Observation o3;
  st.apply(obs({7, 7, 7, 1, 1, 0, 1}), o3);
  EXPECT_EQ(o2, o3);
  EXPECT_EQ(o2.key(), o3.key());
}

TEST(Coarsening, TablesOfCapAndBins) {
  EXPECT_EQ(Coarsening::capTable(7, 3), (std::vector<int16_t>{0, 1, 2, 3, 3, 3, 3, 3}));
  EXPECT_EQ(Coarsening::binTable(7, 2), (std::vector<int16_t>{0, 0, 1, 1, 2, 2, 3, 3}));
  EXPECT_EQ(Coarsening::binTable(2, 5), (std::vector<int16_t>{0, 0, 0}));
}

TEST(Coarsening, MapsSomeFeaturesManyToOne) {
  const Schema s = smallSchema();
  // c1: colours {1,2,3} -> "warm" 1, {4..7} -> "cold" 2, 0 stays 0; c3 binned by 4.
  const std::vector<int16_t> warmCold = {0, 1, 1, 1, 2, 2, 2, 2};
  const Coarsening k(s, {{0, warmCold}, {2, Coarsening::binTable(7, 4)}});
  EXPECT_EQ(k.schema().names, s.names);
  EXPECT_EQ(k.schema().maxValues, (std::vector<int>{2, 7, 1, 1, 1, 1, 1}));
  EXPECT_EQ(k.schema().taskDims, s.taskDims);
  EXPECT_EQ(k.schema().structureDims, s.structureDims);
  Observation out;
  k.apply(obs({5, 5, 5, 1, 0, 1, 0}), out);
  EXPECT_EQ(values(out), (std::vector<int16_t>{2, 5, 1, 1, 0, 1, 0}));
  k.apply(obs({3, 0, 3, 0, 0, 0, 0}), out);
  EXPECT_EQ(values(out), (std::vector<int16_t>{1, 0, 0, 0, 0, 0, 0}));
  // ⊥ stays ⊥.
  k.apply(obs({kBottom, kBottom, kBottom, 1, 1, 1, 1}), out);
  EXPECT_EQ(values(out), (std::vector<int16_t>{kBottom, kBottom, kBottom, 1, 1, 1, 1}));
}

TEST(ConceptualClassification, FunctionAndLookupConcepts) {
  const Schema s = smallSchema();
  Concept anyWall{"anyWall", {3, 4, 5, 6}, 1, [](std::span<const int16_t> v) {
                    int16_t any = 0;
                    for (int16_t x : v) any = static_cast<int16_t>(any | x);
                    return any;
                  }};
  // XOR of R1 and R2 by a mixed-radix table (R1 most significant): 00 01 10 11.
  Concept x = lookupConcept(s, "R1xorR2", {3, 4}, {0, 1, 1, 0});
  EXPECT_EQ(x.maxValue, 1);
  // "Same colour ahead and left" from two colour dims (8 x 8 table).
  std::vector<int16_t> same(64);
  for (int a = 0; a < 8; ++a) same[static_cast<size_t>(a * 8 + a)] = 1;
  Concept eq = lookupConcept(s, "c1==c2", {0, 1}, same);
  Concept mixed = lookupConcept(s, "c1R1", {0, 3}, std::vector<int16_t>(16, 0));
  const ConceptualClassification k(s, {anyWall, x, eq, mixed});
  EXPECT_EQ(k.schema().names, (std::vector<std::string>{"anyWall", "R1xorR2", "c1==c2", "c1R1"}));
  EXPECT_EQ(k.schema().maxValues, (std::vector<int>{1, 1, 1, 0}));
  EXPECT_EQ(k.schema().taskDims, (std::vector<int>{2}));
  EXPECT_EQ(k.schema().structureDims, (std::vector<int>{0, 1}));
  Observation out;
  k.apply(obs({4, 4, 0, 0, 1, 0, 0}), out);
  EXPECT_EQ(values(out), (std::vector<int16_t>{1, 1, 1, 0}));
  k.apply(obs({4, 5, 0, 1, 1, 0, 0}), out);
  EXPECT_EQ(values(out), (std::vector<int16_t>{1, 0, 0, 0}));
  k.apply(obs({0, 0, 0, 0, 0, 0, 0}), out);
  EXPECT_EQ(values(out), (std::vector<int16_t>{0, 0, 1, 0}));
  // A lookup on ⊥ gives ⊥.
  k.apply(obs({kBottom, 2, 0, 0, 0, 0, 0}), out);
  EXPECT_EQ(out.v[2], kBottom);
}

TEST(ComposedAbstraction, AppliesStagesInOrder) {
  const Schema s = smallSchema();
  // κ = classify ∘ coarsen ∘ ssd: structure bits, then "front" = R1 | R2 and "side" = R3 | R4.
  auto st = std::make_unique<Aspectualization>(ssd(s));
  auto coarse =
      std::make_unique<Coarsening>(st->schema(), std::vector<FeatureMap>{{0, {0, 1}}, {3, {0, 0}}});
  auto orPair = [](std::span<const int16_t> v) { return static_cast<int16_t>(v[0] | v[1]); };
  auto classify = std::make_unique<ConceptualClassification>(
      coarse->schema(),
      std::vector<Concept>{{"front", {0, 1}, 1, orPair}, {"side", {2, 3}, 1, orPair}});
  const Aspectualization stCopy = ssd(s);
  std::vector<std::unique_ptr<Abstraction>> stages;
  stages.push_back(std::move(st));
  stages.push_back(std::move(coarse));
  stages.push_back(std::move(classify));
  const ComposedAbstraction k(std::move(stages));
  EXPECT_EQ(k.inputDims(), 7);
  EXPECT_EQ(k.schema().names, (std::vector<std::string>{"front", "side"}));
  EXPECT_EQ(k.schema().structureDims, (std::vector<int>{0, 1}));
  Observation out;
  k.apply(obs({1, 2, 3, 0, 1, 0, 1}), out);  // R4 erased by the coarsening
  EXPECT_EQ(values(out), (std::vector<int16_t>{1, 0}));
  k.apply(obs({1, 2, 3, 0, 0, 1, 0}), out);
  EXPECT_EQ(values(out), (std::vector<int16_t>{0, 1}));
  // A single stage composes to itself.
  std::vector<std::unique_ptr<Abstraction>> one;
  one.push_back(std::make_unique<Aspectualization>(ssd(s)));
  const ComposedAbstraction k1(std::move(one));
  Observation a, b;
  k1.apply(obs({1, 2, 3, 0, 1, 1, 0}), a);
  stCopy.apply(obs({1, 2, 3, 0, 1, 1, 0}), b);
  EXPECT_EQ(a, b);
}

}  // namespace
}  // namespace rl
