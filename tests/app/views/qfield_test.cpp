// The Q-field sampler: collision cells blocked (and drawn blank), never-visited observations
// marked unknown, the greedy action equal to agent.greedyAction, the best heading's max Q,
// APSST certainty per cell, and the cache resampling only when something changed.
#include <gtest/gtest.h>

#include <array>
#include <random>

#include "app/lab/views/qfield.h"
#include "app/lab/views/qfield_view.h"
#include "engine/sim/world.h"
#include "rl/apsst.h"
#include "tests/app/views/view_test_util.h"

namespace lab::views {
namespace {

TEST(QField, CollisionCellsAreBlockedExactlyWhereTheRobotWouldCollide) {
  auto session = test::makeSession();
  QFieldConfig config;
  config.bestHeading = false;
  QField field;
  sampleQField(*session, config, field);
  ASSERT_EQ(field.cols, 32);  // 8 m / 0.25 m
  ASSERT_EQ(field.rows, 20);  // 5 m / 0.25 m
  engine::World world(session->map(), session->config().motion);
  int blocked = 0, free = 0;
  for (int j = 0; j < field.rows; ++j)
    for (int i = 0; i < field.cols; ++i) {
      Vec2 p = field.center(i, j);
      bool collides = world.poseCollides(engine::Pose{p.x(), p.y(), 0.0});
      EXPECT_EQ(field.at(i, j).kind == CellKind::kBlocked, collides) << i << "," << j;
      blocked += collides ? 1 : 0;
      free += collides ? 0 : 1;
    }
  EXPECT_GT(blocked, 50);  // the walls' bands
  EXPECT_GT(free, 400);
}

TEST(QField, AnEmptyAgentLeavesEveryFreeCellUnknown) {
  auto session = test::makeSession();
  QField field;
  sampleQField(*session, QFieldConfig{}, field);
  EXPECT_EQ(field.known, 0);
  EXPECT_GT(field.unknown, 400);
  EXPECT_FALSE(field.hasStructure);
  for (const QCell& c : field.cells) {
    EXPECT_NE(c.kind, CellKind::kKnown);
    EXPECT_FALSE(c.structureKnown);
  }
}

TEST(QField, OneVisitedObservationMakesItsCellKnown) {
  auto session = test::makeSession();
  QFieldConfig config;
  config.bestHeading = false;
  config.headingDeg = 90.0;
  QField before;
  sampleQField(*session, config, before);
  // The cell at (2.125, 1.125), facing north.
  engine::Pose pose{2.125, 1.125, engine::degToRad(90.0)};
  engine::Percept percept;
  rl::Observation obs;
  session->perception().observeAt(pose, percept, obs);
  const double q[3] = {1.0, 4.0, -2.0};
  ASSERT_TRUE(session->agent().setQValues(obs, q, 3));
  QField field;
  sampleQField(*session, config, field);
  const QCell& c = field.at(8, 4);
  EXPECT_EQ(c.kind, CellKind::kKnown);
  EXPECT_DOUBLE_EQ(c.maxQ, 4.0);
  EXPECT_EQ(c.action, engine::kActionLeft);
  EXPECT_FALSE(c.tie);
  EXPECT_NEAR(c.heading, engine::kPi / 2.0, 1e-12);
  EXPECT_NEAR(actionDirection(field, c), engine::degToRad(120.0), 1e-12);
  // Every cell with the same observation became known; no others.
  int known = 0;
  for (int j = 0; j < field.rows; ++j)
    for (int i = 0; i < field.cols; ++i) {
      if (field.at(i, j).kind != CellKind::kKnown) continue;
      ++known;
      Vec2 p = field.center(i, j);
      rl::Observation o;
      session->perception().observeAt(engine::Pose{p.x(), p.y(), pose.theta}, percept, o);
      EXPECT_EQ(o, obs) << i << "," << j;
    }
  EXPECT_EQ(known, field.known);
  EXPECT_EQ(field.known + field.unknown, before.unknown);
  EXPECT_DOUBLE_EQ(field.qMin, 4.0);
  EXPECT_DOUBLE_EQ(field.qMax, 4.0);
}

TEST(QField, GreedyActionAndMaxQMatchTheAgentAtTheBestHeading) {
  auto session = test::makeSession();
  test::fillAgentByHand(*session);
  QFieldConfig config;  // best of 12 headings
  QField field;
  sampleQField(*session, config, field);
  ASSERT_GT(field.known, 300);
  const rl::Agent& agent = session->agent();
  std::mt19937_64 rng(3);
  engine::Percept percept;
  rl::Observation obs;
  std::array<double, 3> q{};
  int checked = 0;
  for (int j = 0; j < field.rows; ++j)
    for (int i = 0; i < field.cols; ++i) {
      const QCell& c = field.at(i, j);
      if (c.kind != CellKind::kKnown) continue;
      Vec2 p = field.center(i, j);
      session->perception().observeAt(engine::Pose{p.x(), p.y(), c.heading}, percept, obs);
      ASSERT_TRUE(agent.known(obs));
      agent.qValues(obs, q.data());
      EXPECT_DOUBLE_EQ(c.maxQ, std::max({q[0], q[1], q[2]}));
      if (!c.tie) {
        EXPECT_EQ(c.action, agent.greedyAction(obs, rng)) << i << "," << j;
        ++checked;
      }
      // No other known heading has a higher max Q.
      for (int h = 0; h < 12; ++h) {
        rl::Observation o;
        session->perception().observeAt(engine::Pose{p.x(), p.y(), 2.0 * engine::kPi * h / 12}, percept, o);
        if (!agent.known(o)) continue;
        agent.qValues(o, q.data());
        EXPECT_LE(std::max({q[0], q[1], q[2]}), c.maxQ);
      }
    }
  EXPECT_GT(checked, 300);
}

TEST(QField, CellsCarryTheApsstCertaintyOfTheirStructure) {
  auto session = test::makeSession();
  test::fillAgentByHand(*session);
  QFieldConfig config;
  config.bestHeading = false;
  // The small office has few samples per structure: a lower bar than SITSA's defaults.
  config.sitsa = rl::SitsaConfig{};
  config.sitsa->certThreshold = 0.75;
  config.sitsa->minSamples = 3;
  QField field;
  sampleQField(*session, config, field);
  ASSERT_TRUE(field.hasStructure);
  rl::ApsstResult apsst = rl::sitsaStatistics(session->agent(), *config.sitsa);
  engine::Percept percept;
  rl::Observation obs;
  int decision = 0, nonDecision = 0;
  for (int j = 0; j < field.rows; ++j)
    for (int i = 0; i < field.cols; ++i) {
      const QCell& c = field.at(i, j);
      if (c.kind != CellKind::kKnown && c.kind != CellKind::kUnknown) continue;
      Vec2 p = field.center(i, j);
      session->perception().observeAt(engine::Pose{p.x(), p.y(), 0.0}, percept, obs);
      const rl::StructureStats* s = apsst.lookup(obs);
      ASSERT_EQ(c.structureKnown, s != nullptr);
      if (!s) continue;
      EXPECT_DOUBLE_EQ(c.conf, s->conf);
      EXPECT_EQ(c.samples, s->samples);
      EXPECT_DOUBLE_EQ(c.cert, rl::certainty(*s, *config.sitsa));
      (c.cert < config.sitsa->certThreshold ? decision : nonDecision) += 1;
    }
  // The hand-filled values point at the goal: the same structure wants different actions in
  // different places (decision states), and corridors of one structure agree (non-decision).
  EXPECT_GT(decision, 20);
  EXPECT_GT(nonDecision, 20);
}

TEST(QField, BlockedCellsStayBlankInTheDrawing) {
  auto session = test::makeSession();
  test::fillAgentByHand(*session);
  QField field;
  sampleQField(*session, QFieldConfig{}, field);
  engine::Camera cam(Vec2(4, 2.5), 40.0, 340, 220);
  engine::DrawList list;
  ViewStyle style;
  drawQField(field, cam, style, QFieldViewConfig{}, list);
  drawDecision(field, cam, style, false, list);
  // The heat map and the decision view are one image each, a texel per cell over the field:
  // blocked and unreachable cells are transparent, every sampled one is coloured.
  int images = 0;
  for (const auto& cmd : list.commands()) {
    ASSERT_NE(cmd.kind, engine::DrawList::Kind::kTile);
    if (cmd.kind != engine::DrawList::Kind::kImage) continue;
    ++images;
    ASSERT_EQ(cmd.imageWidth, static_cast<uint32_t>(field.cols));
    ASSERT_EQ(cmd.imageHeight, static_cast<uint32_t>(field.rows));
    EXPECT_EQ(list.points()[cmd.first], field.origin);
    for (int j = 0; j < field.rows; ++j)
      for (int i = 0; i < field.cols; ++i) {
        CellKind k = field.at(i, j).kind;
        bool sampled = k == CellKind::kKnown || k == CellKind::kUnknown;
        uint32_t texel = list.texels()[cmd.textFirst + static_cast<uint32_t>(i + j * field.cols)];
        EXPECT_EQ(texel != 0u, sampled) << i << "," << j;
      }
  }
  EXPECT_EQ(images, 2);
  std::string error;
  Offscreen* screen = test::sharedScreen(340, 220, error);
  ASSERT_NE(screen, nullptr) << error;
  screen->render(list, cam, style.background);
  std::vector<uint8_t> rgba;
  screen->read(rgba);
  // The pixel at the centre of a wall's band (on the dividing wall x = 4, y = 1) is background.
  Vec2 s = cam.worldToScreen(Vec2(4.0, 1.0));
  size_t px = (static_cast<size_t>(s.y()) * 340 + static_cast<size_t>(s.x())) * 4;
  EXPECT_EQ(rgba[px], 255);
  EXPECT_EQ(rgba[px + 1], 255);
  EXPECT_EQ(rgba[px + 2], 255);
}

// Unless the view is given thresholds, the decision states follow the run's own sitsa config.
TEST(QField, DecisionThresholdsAreTheSessionsUnlessGiven) {
  TrainConfig tc = test::testConfig();
  tc.sitsa.certThreshold = 0.75;
  tc.sitsa.minSamples = 3;
  auto session = test::makeSession(tc);
  test::fillAgentByHand(*session);
  QField fromRun;
  sampleQField(*session, QFieldConfig{}, fromRun);
  ASSERT_TRUE(fromRun.config.sitsa.has_value());
  EXPECT_TRUE(*fromRun.config.sitsa == tc.sitsa);
  QFieldConfig given;
  given.sitsa = rl::SitsaConfig{};
  QField explicitField;
  sampleQField(*session, given, explicitField);
  EXPECT_TRUE(*explicitField.config.sitsa == rl::SitsaConfig{});
  // With the run's lower bar more structures have a certainty (n_min 3 instead of 5).
  size_t certainRun = 0, certainDefault = 0;
  for (const QCell& c : fromRun.cells) certainRun += c.cert > 0.0 ? 1 : 0;
  for (const QCell& c : explicitField.cells) certainDefault += c.cert > 0.0 ? 1 : 0;
  EXPECT_GT(certainRun, certainDefault);
  // The cache re-samples when the resolved thresholds change, not when they stay the same.
  QFieldCache cache;
  cache.get(*session, QFieldConfig{});
  cache.get(*session, QFieldConfig{});
  QFieldConfig same;
  same.sitsa = tc.sitsa;
  cache.get(*session, same);
  EXPECT_EQ(cache.samplings(), 1);
  cache.get(*session, given);
  EXPECT_EQ(cache.samplings(), 2);
}

TEST(QField, DecisionAreasOverTheHeatMapAreOutlinedAlongTheirBorders) {
  auto session = test::makeSession();
  test::fillAgentByHand(*session);
  QField field;
  sampleQField(*session, QFieldConfig{}, field);
  // A camera that sees the whole field, so every border is drawn.
  engine::Camera cam(Vec2(4, 2.5), 40.0, 400, 260);
  engine::DrawList list;
  drawDecision(field, cam, ViewStyle{}, true, list);
  double theta = field.config.sitsa->certThreshold;
  auto decision = [&](int i, int j) {
    if (i < 0 || j < 0 || i >= field.cols || j >= field.rows) return false;
    const QCell& c = field.at(i, j);
    return (c.kind == CellKind::kKnown || c.kind == CellKind::kUnknown) && c.structureKnown &&
           c.cert < theta;
  };
  // Cell edges with a decision state on exactly one side.
  int edges = 0;
  for (int j = 0; j <= field.rows; ++j)
    for (int i = 0; i <= field.cols; ++i) {
      if (i < field.cols && decision(i, j - 1) != decision(i, j)) ++edges;
      if (j < field.rows && decision(i - 1, j) != decision(i, j)) ++edges;
    }
  ASSERT_GT(edges, 0);
  double length = 0.0;
  for (const auto& cmd : list.commands()) {
    ASSERT_EQ(cmd.kind, engine::DrawList::Kind::kLine);
    length += (list.points()[cmd.first + 1] - list.points()[cmd.first]).norm();
  }
  EXPECT_NEAR(length, edges * field.config.cell, 1e-9);
  // Runs along one grid line are joined: fewer lines than edges.
  EXPECT_LT(list.commands().size(), static_cast<size_t>(edges));
}

TEST(QFieldCache, ResamplesOnlyWhenSomethingChanged) {
  auto session = test::makeSession();
  QFieldCache cache;
  QFieldConfig config;
  config.cell = 0.5;
  config.headings = 4;
  const QField* a = &cache.get(*session, config);
  const QField* b = &cache.get(*session, config);
  EXPECT_EQ(a, b);
  EXPECT_EQ(cache.samplings(), 1);
  config.headingDeg = 45.0;
  cache.get(*session, config);
  EXPECT_EQ(cache.samplings(), 2);
  // Learning one episode changes the agent: the field is stale.
  session->trainEpisode();
  cache.get(*session, config);
  EXPECT_EQ(cache.samplings(), 3);
  cache.get(*session, config);
  EXPECT_EQ(cache.samplings(), 3);
  cache.invalidate();
  cache.get(*session, config);
  EXPECT_EQ(cache.samplings(), 4);
}

}  // namespace
}  // namespace lab::views
