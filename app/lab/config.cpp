// The one description of every configuration field: JSON name, range, and default (the
// defaults live in the config structs themselves).
#include <cmath>
#include <numbers>

#include "app/lab/config.h"

namespace lab {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// Visits a radians field as degrees (files and command lines use degrees).
void degrees(ConfigVisitor& v, const char* name, double& radians, double lo, double hi) {
  double d = radians / kDeg;
  v.number(name, d, lo, hi);
  radians = d * kDeg;
}

// Visits an enum field by the names of its table.
template <class E>
void enumChoice(ConfigVisitor& v, const char* name, E& value, const std::vector<rl::Named<E>>& names) {
  std::string s = rl::nameOf(names, value);
  v.choice(name, s, rl::namesOf(names));
  rl::parseNamed(names, s, value);
}

const std::vector<rl::Named<engine::Visibility>>& visibilityNames() {
  static const std::vector<rl::Named<engine::Visibility>> kNames = {
      {engine::Visibility::kVisible, "visible"}, {engine::Visibility::kAll, "all"}};
  return kNames;
}

const std::vector<rl::Named<engine::SensorSource>>& sourceNames() {
  static const std::vector<rl::Named<engine::SensorSource>> kNames = {
      {engine::SensorSource::kGroundTruth, "ground-truth"}, {engine::SensorSource::kLaser, "laser"}};
  return kNames;
}

}  // namespace

const std::vector<rl::Named<MethodChoice>>& methodChoiceNames() {
  static const std::vector<rl::Named<MethodChoice>> kNames = [] {
    std::vector<rl::Named<MethodChoice>> names = {{std::nullopt, "auto"}};
    for (const rl::Named<rl::Method>& m : rl::methodNames()) names.push_back({m.value, m.name});
    return names;
  }();
  return kNames;
}

void visitConfig(TrainConfig& c, ConfigVisitor& v) {
  v.choice("map", c.map, {});  // any path: checked when loaded
  enumChoice(v, "repr", c.repr, rl::observerKindNames());
  enumChoice(v, "method", c.method, methodChoiceNames());
  v.seed("seed", c.seed);
  v.integer("episodes", c.episodes, 0, 100000000);
  v.section("eval", [&] {
    v.integer("every", c.eval.every, 0, 100000000);
    v.integer("starts", c.eval.starts, 1, 1000000);
    v.seed("seed", c.eval.seed);
    v.number("holdout_radius", c.eval.holdoutRadius, 0.0, 100.0);
  });
  v.section("extended_actions", [&] {
    v.flag("enabled", c.extended.enabled);
    v.integer("max_repeat", c.extended.maxRepeat, 1, 1000);
  });
  v.section("motion", [&] {
    v.number("forward", c.motion.forward, 0.001, 5.0);
    v.number("turn_deg", c.motion.turnDeg, 0.0, 180.0);
    v.number("turn_forward", c.motion.turnForward, 0.0, 5.0);
    v.number("zeta", c.motion.zeta, 0.0, 0.99);
    v.number("dt", c.motion.dt, 1e-3, 10.0);
  });
  v.section("episode", [&] {
    v.integer("max_steps", c.episode.maxSteps, 1, 100000000);
    v.number("reward_goal", c.episode.rewardGoal, -1e9, 1e9);
    v.number("reward_collision", c.episode.rewardCollision, -1e9, 1e9);
    v.number("reward_step", c.episode.rewardStep, -1e9, 1e9);
    v.flag("collision_terminal", c.episode.collisionTerminal);
  });
  v.section("sensors", [&] {
    v.number("range", c.sensors.range, 0.01, 1000.0);
    v.number("segment_range", c.sensors.segmentRange, 0.0, 1000.0);
    enumChoice(v, "visibility", c.sensors.visibility, visibilityNames());
    enumChoice(v, "source", c.sensors.source, sourceNames());
    v.integer("color_views", c.sensors.numColorRays, 0, rl::kMaxDims - 13);
    v.number("color_first_deg", c.sensors.firstColorDeg, -360.0, 360.0);
    v.number("color_step_deg", c.sensors.colorStepDeg, 0.0, 360.0);
    v.flag("color_all_round", c.sensors.colorAllRound);
    v.integer("laser_beams", c.sensors.laserBeams, 8, 100000);
    v.number("laser_range_noise", c.sensors.laserRangeNoise, 0.0, 10.0);
    v.number("sigma", c.sensors.sigma, 0.0, 1.0);
    v.number("rho", c.sensors.rho, 0.0, 1.0);
    v.number("rho_split", c.sensors.rhoSplit, 0.0, 100.0);
    v.section("lines", [&] {
      engine::LineExtractionConfig& l = c.sensors.lines;
      v.number("split_threshold", l.splitThreshold, 1e-4, 10.0);
      v.integer("min_points", l.minPoints, 2, 100000);
      v.number("min_length", l.minLength, 0.0, 100.0);
      v.number("merge_tolerance", l.mergeTolerance, 0.0, 10.0);
      v.number("break_angle_deg", l.breakAngleDeg, 0.1, 89.0);
      v.number("break_noise_factor", l.breakNoiseFactor, 0.0, 100.0);
      v.number("corner_join", l.cornerJoin, 0.0, 10.0);
      v.number("corner_min_angle_deg", l.cornerMinAngleDeg, 0.0, 90.0);
    });
  });
  v.section("rlpr", [&] {
    rl::RlprConfig& r = c.observer.rlpr;
    v.number("b", r.b, 0.0, 10.0);
    v.number("d_near", r.dNear, 1e-3, 10.0);
    v.number("d_rlpr", r.dRlpr, 0.01, 1000.0);
    v.flag("far_only", r.farOnly);
    v.flag("no_back", r.noBack);
    v.flag("counts", r.counts);
  });
  v.section("landmarks", [&] {
    v.integer("sectors", c.observer.sectors, 1, 16);
    v.integer("l_max", c.observer.lMax, 1, 4);
  });
  v.section("agent", [&] {
    rl::AgentConfig& a = c.agent;
    enumChoice(v, "learner", a.learner, rl::learnerNames());
    v.number("alpha", a.alpha, 1e-9, 1.0);
    v.number("gamma", a.gamma, 0.0, 1.0);
    v.number("lambda", a.lambda, 0.0, 1.0);
    v.number("epsilon", a.epsilon, 0.0, 1.0);
    v.number("q0", a.q0, -1e9, 1e9);
    v.number("trace_cutoff", a.traceCutoff, rl::kMinTraceCutoff, rl::kMaxTraceCutoff);
    v.number("advantage", a.advantage, 0.0, 0.999);
    v.number("structure_step", a.structureStep, 1e-6, 1.0);
    v.section("epsilon_schedule", [&] {
      enumChoice(v, "kind", a.epsilonSchedule.kind, rl::epsilonKindNames());
      v.number("floor", a.epsilonSchedule.floor, 0.0, 1.0);
      v.integer("episodes", a.epsilonSchedule.episodes, 1, 100000000);
      v.number("rate", a.epsilonSchedule.rate, 1e-9, 1.0);
    });
    v.section("tiles", [&] {
      v.integer("tilings", a.tiles.numTilings, 1, rl::kMaxActiveFeatures);
      v.number("width_x", a.tiles.widths[0], 1e-3, 100.0);
      v.number("width_y", a.tiles.widths[1], 1e-3, 100.0);
      degrees(v, "width_theta_deg", a.tiles.widths[2], 0.1, 360.0);
      v.integer("log2_size", a.tiles.log2Size, rl::kMinLog2Size, rl::kMaxLog2Size);
    });
  });
  v.section("sitsa", [&] {
    v.number("cert_threshold", c.sitsa.certThreshold, 0.0, 1.0);
    v.integer("min_samples", c.sitsa.minSamples, 1, 1000000);
    v.integer("min_visits", c.sitsa.minVisits, 1, 1000000000);
    v.flag("structure_acts", c.sitsa.structureActs);
    v.integer("max_structure_steps", c.sitsa.maxStructureSteps, 0, 100000000);
  });
}

bool resolveConfig(TrainConfig& c, std::string& error) {
  const bool metric = c.repr == rl::ObserverKind::kMetric;
  const bool hasStructure =
      c.repr == rl::ObserverKind::kLeRlpr || c.repr == rl::ObserverKind::kPointLandmarks;
  const rl::Method m = c.method.value_or(
      metric ? rl::Method::kTiles : (hasStructure ? rl::Method::kTstc : rl::Method::kPlain));
  const std::string method = rl::methodName(m);
  const std::string repr = rl::observerName(c.repr);
  const bool metricMethod = rl::metricMethod(m);
  if (metric && !metricMethod) {
    error = "method " + method +
            " does not fit repr metric (continuous x, y, θ): use tiles, acmac or grid";
    return false;
  }
  if (!metric && metricMethod) {
    error = "method " + method + " needs the continuous repr metric, not " + repr;
    return false;
  }
  if (m == rl::Method::kTstc && !hasStructure) {
    error = "method tstc needs both task and structure space; repr " + repr +
            " has only one of them: use --method plain";
    return false;
  }
  c.agent.method = m;
  c.observer.views = c.sensors.numColorRays;
  c.observer.viewFirst = c.sensors.firstColorDeg * kDeg;
  c.observer.viewStep = c.sensors.colorAllRound && c.sensors.numColorRays > 0
                            ? 360.0 / c.sensors.numColorRays * kDeg
                            : c.sensors.colorStepDeg * kDeg;
  return true;
}

}  // namespace lab
