// The per-step hot path does not allocate once every observation of the stream has been seen:
// agent steps, episode boundaries, greedy evaluation, structure policy and Theta.
#include <gtest/gtest.h>

#include <atomic>
#include <memory>
#include <vector>

#include "rl/agent.h"
#include "rl/apsst.h"
#include "rl/sitsa.h"
#include "tests/rl/rl_test_util.h"

namespace rl::test {
extern std::atomic<long> learnAllocations;
}  // namespace rl::test

namespace rl {
namespace {

Schema schema() { return test::makeSchema({"c", "w", "u"}, {3, 1, 1}, {0}, {1, 2}, {"x", "y", "theta"}); }

std::vector<Observation> stream() {
  std::vector<Observation> s;
  for (int i = 0; i < 64; ++i) {
    Observation o;
    o.n = 3;
    o.v = {static_cast<int16_t>(i % 4), static_cast<int16_t>((i / 4) % 2),
           static_cast<int16_t>((i / 8) % 2)};
    o.nc = 3;
    o.c = {0.3 * (i % 16), 0.2 * (i % 5), 0.1 * i, 0.0};
    s.push_back(o);
  }
  return s;
}

// Runs `steps` agent steps over the stream with an episode boundary every 50 steps.
void run(Agent& agent, const std::vector<Observation>& s, int steps, std::mt19937_64& rng) {
  agent.beginEpisode(s[0], rng);
  for (int t = 1; t <= steps; ++t) {
    const bool terminal = t % 50 == 0;
    agent.step(terminal ? -1.0 : 0.1, s[static_cast<size_t>(t * 7) % s.size()], terminal, rng);
    if (terminal) {
      agent.endEpisode();
      agent.beginEpisode(s[static_cast<size_t>(t) % s.size()], rng);
    }
  }
}

TEST(HotPath, CounterSeesAllocations) {
  const long before = test::learnAllocations.load();
  auto p = std::make_unique<std::vector<int>>(10);
  EXPECT_EQ(test::learnAllocations.load() - before, 2);
}

TEST(HotPath, AgentStepsDoNotAllocateInSteadyState) {
  const std::vector<Observation> s = stream();
  for (const char* method : {"plain", "tstc", "tiles", "acmac", "grid"}) {
    for (const char* learner : {"q-lambda", "q", "sarsa-lambda"}) {
      AgentConfig c;
      ASSERT_TRUE(parseNamed(methodNames(), std::string(method), c.method));
      ASSERT_TRUE(parseNamed(learnerNames(), std::string(learner), c.learner));
      c.tiles.log2Size = 12;
      Agent agent(schema(), 3, c);
      std::mt19937_64 rng(1);
      run(agent, s, 5000, rng);  // every observation and trace length seen
      const long before = test::learnAllocations.load();
      run(agent, s, 5000, rng);
      for (const Observation& o : s) {
        double q[3];
        agent.qValues(o, q);
        agent.greedyAction(o, rng);
      }
      EXPECT_EQ(test::learnAllocations.load() - before, 0) << method << " " << learner;
    }
  }
}

TEST(HotPath, StructurePolicyAndThetaDoNotAllocate) {
  const std::vector<Observation> s = stream();
  Agent agent(schema(), 3, {});
  std::mt19937_64 rng(2);
  run(agent, s, 3000, rng);
  const ApsstResult apsst = computeApsst(agent);
  const StructurePolicy policy(apsst);
  SitsaConfig loose;
  loose.minSamples = 1;
  loose.certThreshold = 0.0;
  const SitsaTransform theta(schema(), apsst, loose);
  ASSERT_GT(theta.nonDecision().size(), 0u);
  const long before = test::learnAllocations.load();
  int sum = 0;
  for (const Observation& o : s) {
    sum += policy.act(o, rng);
    sum += theta.apply(o).v[0];
  }
  EXPECT_EQ(test::learnAllocations.load() - before, 0);
  EXPECT_NE(sum, 12345678);
}

}  // namespace
}  // namespace rl
