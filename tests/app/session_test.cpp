#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "app/lab/session.h"
#include "app/lab/trace.h"
#include "app/lab/training.h"
#include "engine/map/free_space.h"
#include "engine/sim/sensors.h"
#include "rl/obs_index.h"
#include "tests/app/stepwise_check.h"

namespace {

engine::Map smallRoom() {
  engine::Map m;
  std::string error;
  EXPECT_TRUE(lab::loadConfigMap("tests/app/data/small_room.json", m, error)) << error;
  return m;
}

lab::TrainConfig smallConfig() {
  lab::TrainConfig c;
  c.map = "tests/app/data/small_room.json";
  c.episodes = 200;
  c.eval.every = 100;
  c.eval.starts = 20;
  c.seed = 5;
  return c;
}

TEST(Session, SameSeedSameCurve) {
  engine::Map map = smallRoom();
  std::string error;
  auto a = lab::startRun(map, smallConfig(), error);
  auto b = lab::startRun(map, smallConfig(), error);
  ASSERT_TRUE(a && b) << error;
  lab::TrainResult ra = lab::train(*a), rb = lab::train(*b);
  ASSERT_EQ(ra.episodes.size(), rb.episodes.size());
  for (size_t i = 0; i < ra.episodes.size(); ++i) {
    EXPECT_EQ(ra.episodes[i].steps, rb.episodes[i].steps) << i;
    EXPECT_EQ(ra.episodes[i].ret, rb.episodes[i].ret) << i;
  }
  ASSERT_EQ(ra.evals.size(), rb.evals.size());
  for (size_t i = 0; i < ra.evals.size(); ++i)
    EXPECT_EQ(ra.evals[i].successRate, rb.evals[i].successRate);
}

TEST(Session, DifferentSeedsDiffer) {
  engine::Map map = smallRoom();
  std::string error;
  lab::TrainConfig c2 = smallConfig();
  c2.seed = 6;
  auto a = lab::startRun(map, smallConfig(), error);
  auto b = lab::startRun(map, c2, error);
  ASSERT_TRUE(a && b) << error;
  lab::TrainResult ra = lab::train(*a), rb = lab::train(*b);
  long sa = 0, sb = 0;
  for (const auto& e : ra.episodes) sa += e.steps;
  for (const auto& e : rb.episodes) sb += e.steps;
  EXPECT_NE(sa, sb);
}

TEST(Session, EvaluationIsRepeatableAndLearnsNothing) {
  engine::Map map = smallRoom();
  std::string error;
  auto s = lab::startRun(map, smallConfig(), error);
  ASSERT_TRUE(s) << error;
  for (int i = 0; i < 50; ++i) s->trainEpisode();
  size_t seen = s->agent().distinctObservations();
  lab::EvalRecord e1 = s->evaluate(s->testStarts());
  lab::EvalRecord e2 = s->evaluate(s->testStarts());
  EXPECT_EQ(e1.successRate, e2.successRate);
  EXPECT_EQ(e1.meanSteps, e2.meanSteps);
  EXPECT_EQ(s->agent().distinctObservations(), seen);
  EXPECT_EQ(s->testStarts().size(), 20u);
}

TEST(Session, StepwiseEpisodeEndsAndCountsEpisodes) {
  engine::Map map = smallRoom();
  std::string error;
  auto s = lab::startRun(map, smallConfig(), error);
  ASSERT_TRUE(s) << error;
  s->beginEpisode(true);
  int steps = 0;
  while (s->inEpisode()) {
    lab::StepInfo info = s->stepEpisode();
    ++steps;
    if (info.done()) {
      EXPECT_FALSE(s->inEpisode());
    }
    ASSERT_LE(steps, 1500);
  }
  EXPECT_EQ(s->episodesDone(), 1);
}

// The GUI and the video drive episodes one step at a time; they must take the same decisions
// as trainEpisode (here with extended actions, whose decisions span several steps).
TEST(Session, StepwiseLearningEqualsWholeEpisodes) {
  engine::Map map = smallRoom();
  lab::TrainConfig c = smallConfig();
  c.extended.enabled = true;
  c.extended.maxRepeat = 4;
  std::string error;
  auto whole = lab::startRun(map, c, error);
  auto stepwise = lab::startRun(map, c, error);
  ASSERT_TRUE(whole && stepwise) << error;
  test::expectStepwiseEqualsWhole(*whole, *stepwise, 30);
  EXPECT_EQ(stepwise->pose().x, whole->pose().x);
}

TEST(Session, RejectsBadCombinations) {
  engine::Map map = smallRoom();
  std::string error;
  lab::TrainConfig c = smallConfig();
  c.repr = rl::ObserverKind::kTaskSpace;
  c.method = rl::Method::kTstc;
  EXPECT_FALSE(lab::startRun(map, c, error));
  EXPECT_NE(error.find("tstc needs both task and structure space"), std::string::npos) << error;
}

// Each observer is sensed only what it reads, and that changes nothing it observes: the
// observation from the trimmed sensing equals the one from full sensing at every sampled pose.
TEST(Session, SensesOnlyWhatTheObserverReads) {
  engine::Map map = smallRoom();
  ASSERT_FALSE(map.landmarks.empty());
  struct Expect {
    rl::ObserverKind repr;
    double segmentRange;
    int colorViews;
    bool landmarks;
  };
  const lab::TrainConfig base = smallConfig();
  const double dRlpr = base.observer.rlpr.dRlpr;
  const int views = base.sensors.numColorRays;
  using rl::ObserverKind;
  for (const Expect& e : {Expect{ObserverKind::kLeRlpr, dRlpr, views, false},
                          Expect{ObserverKind::kRlpr, dRlpr, 0, false},
                          Expect{ObserverKind::kTaskSpace, 0.0, views, false},
                          Expect{ObserverKind::kPointLandmarks, dRlpr, 0, true},
                          Expect{ObserverKind::kMetric, 0.0, 0, false}}) {
    SCOPED_TRACE(rl::observerName(e.repr));
    lab::TrainConfig c = base;
    c.repr = e.repr;
    c.method = e.repr == ObserverKind::kLeRlpr   ? rl::Method::kTstc
               : e.repr == ObserverKind::kMetric ? rl::Method::kTiles
                                                 : rl::Method::kPlain;
    std::string error;
    auto s = lab::startRun(map, c, error);
    ASSERT_TRUE(s) << error;
    EXPECT_DOUBLE_EQ(s->perception().sensing().segmentRange, e.segmentRange);
    EXPECT_EQ(s->perception().sensing().numColorRays, e.colorViews);
    EXPECT_EQ(s->perception().sensing().pointLandmarks, e.landmarks);

    engine::SensorConfig full = c.sensors;
    engine::World world(map, c.motion);
    std::mt19937_64 rng(1);
    engine::Percept trimmed, all;
    rl::Percept rt, ra;
    rl::Observation ot, oa;
    for (const engine::Pose& pose : s->testStarts()) {
      s->perception().observeAt(pose, trimmed, ot);
      engine::senseAt(world, pose, full, rng, all);
      lab::toRlPercept(all, pose, ra);
      s->observer().observe(ra, oa);
      ASSERT_TRUE(rl::sameDiscrete(ot, oa));
      for (int k = 0; k < oa.nc; ++k) EXPECT_EQ(ot.c[k], oa.c[k]);
    }
  }
}

TEST(Session, PerceptConversionKeepsEverything) {
  engine::Percept p;
  p.segments.push_back({engine::Vec2(1, 2), engine::Vec2(3, 4), 2, 5});
  p.colors = {0, 1, 2};
  p.landmarks.push_back({7, 3, 0.5, 2.0});
  rl::Percept r;
  lab::toRlPercept(p, engine::Pose{1.0, 2.0, 0.3}, r);
  ASSERT_EQ(r.segments.size(), 1u);
  EXPECT_EQ(r.segments[0].b, rl::Vec2(3, 4));
  EXPECT_EQ(r.colors, (std::vector<int>{0, 1, 2}));
  ASSERT_EQ(r.landmarks.size(), 1u);
  EXPECT_EQ(r.landmarks[0].id, 7);
  EXPECT_DOUBLE_EQ(r.theta, 0.3);
}

// startRun is the one builder: a given table becomes the run's agent as it is, a table that
// cannot act for the observer is refused with the reason.
TEST(StartRun, TakesTheGivenTable) {
  engine::Map map = smallRoom();
  std::string error;
  auto trained = lab::startRun(map, smallConfig(), error);
  ASSERT_TRUE(trained) << error;
  lab::train(*trained);
  const size_t seen = trained->agent().distinctObservations();
  ASSERT_GT(seen, 0u);
  auto table = std::make_unique<rl::Agent>(trained->agent());
  const rl::Agent* given = table.get();
  auto warm = lab::startRun(map, smallConfig(), error, std::move(table));
  ASSERT_TRUE(warm) << error;
  EXPECT_EQ(&warm->agent(), given);
  EXPECT_EQ(warm->agent().distinctObservations(), seen);
  EXPECT_EQ(warm->evaluate(warm->testStarts()).successRate,
            trained->evaluate(trained->testStarts()).successRate);
}

TEST(StartRun, RefusesATableOfAnotherSchema) {
  engine::Map map = smallRoom();
  std::string error;
  lab::TrainConfig metric = smallConfig();
  metric.repr = rl::ObserverKind::kMetric;
  auto other = lab::startRun(map, metric, error);
  ASSERT_TRUE(other) << error;
  auto table = std::make_unique<rl::Agent>(other->agent());
  EXPECT_FALSE(lab::startRun(map, smallConfig(), error, std::move(table)));
  EXPECT_NE(error.find("the table's observation schema differs"), std::string::npos) << error;
}

}  // namespace

// Solution quality (book §7.2.3): driving straight at the goal from a start facing it travels the
// shortest path (up to the overshoot of the last step into the disc), so the ratio is ~1; from
// behind the partition wall the yardstick itself goes around the wall.
TEST(Session, PathRatioIsOneOnTheStraightPathAndTheYardstickGoesAroundWalls) {
  engine::Map map = smallRoom();
  std::string error;
  auto s = lab::startRun(map, smallConfig(), error);
  ASSERT_TRUE(s) << error;
  // From (4.0, 2.4) the goal disc (5, 1, r 0.6) lies straight ahead at -54.5 degrees.
  const engine::Pose start{4.0, 2.4, std::atan2(1.0 - 2.4, 5.0 - 4.0)};
  const double shortest = s->evaluator().shortestPathToGoal(start);
  EXPECT_NEAR(shortest, std::hypot(1.0, 1.4) - 0.6, 0.02);
  lab::EvalRecord straight =
      s->evaluate({start}, [](const rl::Observation&, std::mt19937_64&) { return 0; });
  ASSERT_EQ(straight.successRate, 1.0);
  ASSERT_TRUE(straight.meanPathRatio.has_value());
  EXPECT_GE(*straight.meanPathRatio, 0.98);
  EXPECT_LE(*straight.meanPathRatio, 1.0 + 0.275 / shortest);
  // A start behind the partition wall: the shortest path goes around its end at (3, 1.8).
  const engine::Pose behind{1.0, 0.6, 0.0};
  EXPECT_GT(s->evaluator().shortestPathToGoal(behind), std::hypot(4.0, 0.4) - 0.6 + 0.5);
  // Ratio of a trained agent: a valid ratio (>= 1 up to the 2 % bound) whenever it succeeds.
  lab::train(*s);
  lab::EvalRecord e = s->evaluate(s->testStarts());
  EXPECT_EQ(e.successes > 0, e.meanPathRatio.has_value());
  if (e.meanPathRatio) {
    EXPECT_GE(*e.meanPathRatio, 0.98);
  }
}

// An evaluation in which no episode succeeds has no mean steps and no path ratio (not 0), and
// counts its starts and successes.
TEST(Session, NoSuccessMeansNoStepsAndNoPathRatio) {
  engine::Map map = smallRoom();
  std::string error;
  lab::TrainConfig c = smallConfig();
  c.episode.maxSteps = 1;  // one step of at most 0.1 m
  auto s = lab::startRun(map, c, error);
  ASSERT_TRUE(s) << error;
  // From starts more than 0.3 m from the goal one step cannot reach it.
  std::vector<engine::Pose> far;
  for (const engine::Pose& p : s->testStarts())
    if (s->evaluator().shortestPathToGoal(p) > 0.3) far.push_back(p);
  ASSERT_GE(far.size(), 10u);
  lab::EvalRecord none = s->evaluate(far, [](const rl::Observation&, std::mt19937_64&) {
    return engine::kActionLeft;
  });
  EXPECT_EQ(none.starts, static_cast<int>(far.size()));
  EXPECT_EQ(none.successes, 0);
  EXPECT_EQ(none.successRate, 0.0);
  EXPECT_FALSE(none.meanSteps.has_value());
  EXPECT_FALSE(none.meanPathRatio.has_value());
  // Mean steps and path ratio average the successful episodes only: one straight success among
  // a turning start counts once.
  auto full = lab::startRun(map, smallConfig(), error);
  ASSERT_TRUE(full) << error;
  const engine::Pose straight{4.0, 2.4, std::atan2(1.0 - 2.4, 5.0 - 4.0)};
  auto forward = [](const rl::Observation&, std::mt19937_64&) { return engine::kActionForward; };
  lab::EvalRecord one = full->evaluate({straight, far[0]}, forward);
  EXPECT_EQ(one.starts, 2);
  ASSERT_GE(one.successes, 1);
  ASSERT_TRUE(one.meanSteps && one.meanPathRatio);
  lab::EvalRecord alone = full->evaluate({straight}, forward);
  if (one.successes == 1) {
    EXPECT_EQ(*one.meanSteps, *alone.meanSteps);
    EXPECT_EQ(*one.meanPathRatio, *alone.meanPathRatio);
  }
}

// Held-out test starts: over many training starts none lies within eval.holdout_radius of a
// test start's position; the test set depends on eval.* only (not on the training episodes or
// the hold-out), and a larger radius removes more of the free space.
TEST(Session, TrainingNeverStartsNearATestStart) {
  engine::Map map = smallRoom();
  std::string error;
  lab::TrainConfig c = smallConfig();
  c.eval.holdoutRadius = 0.3;
  auto s = lab::startRun(map, c, error);
  ASSERT_TRUE(s) << error;
  const auto& test = s->testStarts();
  double nearest = 1e9;
  for (int i = 0; i < 5000; ++i) {
    s->beginEpisode(true);
    const engine::Pose p = s->pose();
    EXPECT_TRUE(s->trainingMayStartAt(p));
    for (const engine::Pose& t : test) nearest = std::min(nearest, std::hypot(p.x - t.x, p.y - t.y));
  }
  EXPECT_GE(nearest, 0.3);
  EXPECT_LT(nearest, 0.4);  // the discs are small: training starts come close to them
  for (const engine::Pose& t : test) EXPECT_FALSE(s->trainingMayStartAt(t));

  lab::TrainConfig other = c;
  other.episodes = 5000;
  other.seed = 99;
  other.eval.holdoutRadius = 0.0;
  auto o = lab::startRun(map, other, error);
  ASSERT_TRUE(o) << error;
  ASSERT_EQ(o->testStarts().size(), test.size());
  for (size_t i = 0; i < test.size(); ++i) {
    EXPECT_EQ(o->testStarts()[i].x, test[i].x);
    EXPECT_EQ(o->testStarts()[i].y, test[i].y);
    EXPECT_EQ(o->testStarts()[i].theta, test[i].theta);
  }
  EXPECT_EQ(o->heldOutShare(), 0.0);
  EXPECT_TRUE(o->trainingMayStartAt(test[0]));
  const double share = s->heldOutShare();
  EXPECT_GT(share, 0.0);
  // 20 discs of 0.3 m in the small room's free space (at most 20 * 0.283 m^2 of it).
  engine::FreeSpace free(map, 0.05, map.robot.radius);
  EXPECT_LE(share, 20 * engine::kPi * 0.09 / free.area() + 0.02);
  other.eval.holdoutRadius = 0.6;
  auto wide = lab::startRun(map, other, error);
  ASSERT_TRUE(wide) << error;
  EXPECT_GT(wide->heldOutShare(), share);
}

// Curve measures: the first single crossing, the first sustained one (a crossing whose window
// of consecutive evaluations also averages the level) and the mean success, on a hand-made
// curve with one lucky spike and a window (0.5, 0.65, 0.8 ...) that averages high only later.
TEST(Training, EpisodesToAndMeanSuccessOnAHandMadeCurve) {
  std::vector<lab::EvalRecord> curve;
  const double success[] = {0.1, 0.85, 0.5, 0.65, 0.8, 0.9, 0.75, 0.95};
  for (int i = 0; i < 8; ++i) {
    lab::EvalRecord e;
    e.episode = 100 * i;
    e.successRate = success[i];
    curve.push_back(e);
  }
  EXPECT_EQ(lab::episodesTo(curve, 0.8), 100);     // the spike
  EXPECT_EQ(lab::episodesTo(curve, 0.8, 3), 400);   // (0.8 + 0.9 + 0.75) / 3 = 0.817
  EXPECT_EQ(lab::episodesTo(curve, 0.85, 3), 500);  // (0.9 + 0.75 + 0.95) / 3 = 0.867
  EXPECT_EQ(lab::episodesTo(curve, 0.9, 3), -1);
  EXPECT_EQ(lab::episodesTo(curve, 0.7, 3), 400);   // 0.65 at 300 is below the level itself
  EXPECT_EQ(lab::episodesTo(curve, 0.99), -1);
  EXPECT_EQ(lab::episodesTo({}, 0.5, 3), -1);
  EXPECT_NEAR(lab::meanSuccess(curve), 5.5 / 8.0, 1e-12);
  EXPECT_EQ(lab::meanSuccess({}), 0.0);
}

// The census is deterministic, and 24 headings on the same cells (a superset of the 12) see at
// least as many observations.
TEST(Session, ObservationCensusIsRepeatableAndGrowsWithHeadings) {
  engine::Map map = smallRoom();
  std::string error;
  auto s = lab::startRun(map, smallConfig(), error);
  ASSERT_TRUE(s) << error;
  lab::ObservationCensus a, b, c;
  ASSERT_TRUE(lab::observationCensus(s->perception(), 0.25, 12, a, error)) << error;
  ASSERT_TRUE(lab::observationCensus(s->perception(), 0.25, 12, b, error)) << error;
  ASSERT_TRUE(lab::observationCensus(s->perception(), 0.25, 24, c, error)) << error;  // a superset of headings
  EXPECT_EQ(a.poses, b.poses);
  EXPECT_EQ(a.distinct, b.distinct);
  EXPECT_EQ(a.singletons, b.singletons);
  EXPECT_EQ(c.poses, 2 * a.poses);
  EXPECT_GE(c.distinct, a.distinct);
  EXPECT_GE(c.distinctTask, a.distinctTask);
  EXPECT_FALSE(lab::observationCensus(s->perception(), 0.0, 12, a, error));
  EXPECT_EQ(error, "census: cell must be > 0 m and headings >= 1");
}

TEST(Session, EvalStepsSeeEveryDecisionAndChangeNothing) {
  engine::Map map = smallRoom();
  std::string error;
  auto s = lab::startRun(map, smallConfig(), error);
  ASSERT_TRUE(s) << error;
  for (int i = 0; i < 60; ++i) s->trainEpisode();
  const lab::EvalRecord plain = s->evaluate(s->testStarts());
  std::vector<lab::EvalStep> steps;
  std::vector<rl::Observation> seen;
  const lab::EvalRecord traced = s->evaluate(s->testStarts(), {}, [&](const lab::EvalStep& st) {
    steps.push_back(st);
    seen.push_back(*st.observation);
  });
  EXPECT_EQ(traced.successRate, plain.successRate);
  EXPECT_EQ(traced.meanSteps, plain.meanSteps);
  EXPECT_EQ(traced.meanPathRatio, plain.meanPathRatio);
  // Per start: the decisions follow each other (step counts, poses) and exactly the last one
  // ends the episode; the ends add up to the record's rates.
  int goals = 0, collisions = 0, ends = 0;
  for (size_t k = 0; k < steps.size(); ++k) {
    const lab::EvalStep& st = steps[k];
    const bool end = st.goal || st.collision || st.timeout;
    ends += end;
    goals += st.goal;
    collisions += st.collision;
    if (st.step == 0) {
      EXPECT_EQ(st.before.x, s->testStarts()[st.start].x);
      EXPECT_EQ(seen[k].n, s->agent().schema().names.size());
    }
    if (!end) {
      ASSERT_LT(k + 1, steps.size());
      EXPECT_EQ(steps[k + 1].start, st.start);
      EXPECT_EQ(steps[k + 1].step, st.step + st.duration);
      EXPECT_EQ(steps[k + 1].before.x, st.after.x);
    } else if (k + 1 < steps.size()) {
      EXPECT_EQ(steps[k + 1].start, st.start + 1);
      EXPECT_EQ(steps[k + 1].step, 0);
    }
  }
  const double n = static_cast<double>(s->testStarts().size());
  EXPECT_EQ(ends, static_cast<int>(n));
  EXPECT_EQ(goals, static_cast<int>(std::lround(plain.successRate * n)));
  EXPECT_EQ(collisions, static_cast<int>(std::lround(plain.collisionRate * n)));
}

TEST(Tracer, CountsAndRowsMatchTheEvaluation) {
  engine::Map map = smallRoom();
  std::string error;
  auto s = lab::startRun(map, smallConfig(), error);
  ASSERT_TRUE(s) << error;
  for (int i = 0; i < 60; ++i) s->trainEpisode();
  std::ostringstream csv;
  lab::Tracer tracer(*s, &csv);
  const lab::EvalRecord e = s->evaluate(s->testStarts(), {}, tracer.callback());
  const lab::TraceSummary& t = tracer.summary();
  EXPECT_EQ(t.episodes, static_cast<int>(s->testStarts().size()));
  EXPECT_EQ(t.successes, static_cast<int>(std::lround(e.successRate * t.episodes)));
  // One row per decision after the header; the action column agrees with the turn count.
  std::istringstream in(csv.str());
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line.rfind("start,step,x,y,theta_deg,action,", 0), 0u);
  long rows = 0, turns = 0, unseen = 0;
  while (std::getline(in, line)) {
    ++rows;
    std::vector<std::string> f;
    std::stringstream ls(line);
    for (std::string x; std::getline(ls, x, ',');) f.push_back(x);
    ASSERT_GE(f.size(), 18u) << line;
    turns += f[5] != "0";
    unseen += f[14] == "0";
  }
  EXPECT_EQ(rows, t.all.decisions);
  EXPECT_EQ(turns, t.all.turns);
  EXPECT_EQ(unseen, t.all.unseen);
  EXPECT_GT(t.all.decisions, t.all.turns);
  EXPECT_LE(t.successful.decisions, t.all.decisions);
  EXPECT_LE(t.all.openTurns, t.all.open);
  // Revisits: a decision in a cell already used in the episode; the first decision never is.
  EXPECT_LT(t.all.revisits, t.all.decisions - t.episodes + 1);
  // The per-episode ratios are the ones the record averages.
  ASSERT_FALSE(t.pathRatios.empty());
  double sum = 0.0;
  for (double r : t.pathRatios) sum += r;
  ASSERT_TRUE(e.meanPathRatio.has_value());
  EXPECT_NEAR(sum / static_cast<double>(t.pathRatios.size()), *e.meanPathRatio, 1e-9);
}

TEST(Tracer, QuantileInterpolatesBetweenOrderStatistics) {
  EXPECT_EQ(lab::quantile({}, 0.5), 0.0);
  EXPECT_EQ(lab::quantile({3.0, 1.0, 2.0}, 0.5), 2.0);
  EXPECT_EQ(lab::quantile({2.0, 1.0}, 0.25), 1.25);
  EXPECT_EQ(lab::quantile({2.0, 1.0}, 1.0), 2.0);
}
