// rlpr-lab observe: what the robot perceives and observes at one pose ("what does it see").
#include <cmath>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>

#include "app/cli/commands.h"
#include "app/cli/common.h"
#include "app/lab/ablations.h"
#include "app/lab/agreement.h"
#include "app/lab/aliasing.h"
#include "app/lab/evaluator.h"
#include "app/lab/perception.h"
#include "app/lab/training.h"
#include "rl/rlpr.h"

namespace cli {
namespace {

struct ObserveFlags {
  std::string map;
  std::string pose;
  std::string repr;  // empty: le-rlpr, or what an ablation chose
  std::vector<std::string> ablations;
  std::vector<std::string> sets;
  std::string visibility = "visible";
  bool laser = false;
  bool json = false;
  bool census = false;
  bool agreement = false;
  bool aliasing = false;
  int starts = 300;
  lab::AliasingConfig aliasingConfig;
  double cell = 0.05;
  int headings = 72;
  bool cellGiven = false, headingsGiven = false;
  double laserNoise = 0.0;
  long long seed = 1;
};

// --agreement: RLPR bits from the laser scan against the ground truth over a grid of poses.
void runAgreement(const ObserveFlags& f, lab::TrainConfig c, const engine::Map& map) {
  c.sensors.laserRangeNoise = f.laserNoise;
  // Each pose casts a whole laser scan: a coarser grid than the census by default.
  const double cell = f.cellGiven ? f.cell : 0.25;
  const int headings = f.headingsGiven ? f.headings : 16;
  lab::AgreementResult a;
  std::string error;
  if (!lab::rlprAgreement(map, c, cell, headings, static_cast<uint64_t>(f.seed), a, error))
    fail(error);
  if (f.json) {
    nlohmann::ordered_json j;
    j["map"] = c.map;
    j["cell"] = cell;
    j["headings"] = headings;
    j["laser_beams"] = c.sensors.laserBeams;
    j["laser_range_noise"] = c.sensors.laserRangeNoise;
    j["seed"] = f.seed;
    j["poses"] = a.poses;
    j["all_equal"] = a.allEqual;
    j["all_equal_share"] = a.allEqualShare;
    nlohmann::ordered_json bits = nlohmann::ordered_json::array();
    for (size_t i = 0; i < a.names.size(); ++i)
      bits.push_back({{"region", a.names[i]},
                      {"equal_share", a.bitShare[i]},
                      {"laser_only", a.laserOnly[i]},
                      {"truth_only", a.truthOnly[i]}});
    j["bits"] = bits;
    std::printf("%s\n", j.dump(2).c_str());
    return;
  }
  std::printf(
      "RLPR from the laser (%d beams, range noise %.3g m) against ground truth on %s, "
      "%zu poses (%.3g m cells x %d headings): all bits equal at %.1f %%\n",
      c.sensors.laserBeams, c.sensors.laserRangeNoise, c.map.c_str(), a.poses, cell, headings,
      100.0 * a.allEqualShare);
  std::printf("%-6s %8s %11s %11s\n", "region", "equal", "laser only", "truth only");
  for (size_t i = 0; i < a.names.size(); ++i)
    std::printf("%-6s %7.1f%% %11zu %11zu\n", a.names[i].c_str(), 100.0 * a.bitShare[i],
                a.laserOnly[i], a.truthOnly[i]);
}

// --census: how finely the representation partitions the map (distinct observations on a grid
// of poses), the number behind "how much does this abstraction generalise here".
void runCensus(const ObserveFlags& f, const lab::TrainConfig& c, const lab::Perception& perception) {
  lab::ObservationCensus census;
  std::string error;
  if (!lab::observationCensus(perception, f.cell, f.headings, census, error)) fail(error);
  const double perObs =
      census.distinct > 0 ? static_cast<double>(census.poses) / static_cast<double>(census.distinct)
                          : 0.0;
  if (f.json) {
    nlohmann::ordered_json j;
    j["map"] = c.map;
    j["repr"] = rl::observerName(c.repr);
    j["cell"] = f.cell;
    j["headings"] = f.headings;
    j["poses"] = census.poses;
    j["distinct"] = census.distinct;
    j["singletons"] = census.singletons;
    j["distinct_task"] = census.distinctTask;
    j["distinct_structure"] = census.distinctStructure;
    j["poses_per_observation"] = perObs;
    std::printf("%s\n", j.dump(2).c_str());
    return;
  }
  std::printf(
      "%s on %s, %zu poses (%.3g m cells x %d headings): %zu distinct observations "
      "(%.1f poses each, %zu seen at one pose only), %zu task-space parts, %zu "
      "structure-space parts\n",
      rl::observerName(c.repr), c.map.c_str(), census.poses, f.cell, f.headings, census.distinct,
      perObs, census.singletons, census.distinctTask, census.distinctStructure);
}

// --aliasing: how short greedy paths on this representation can be at all: a shortest-path
// oracle on the true pose, and the oracle imitated on the observations alone (lab::aliasingBound).
void runAliasing(const ObserveFlags& f, const lab::TrainConfig& c, const lab::Evaluator& evaluator) {
  lab::AliasingConfig config = f.aliasingConfig;
  config.seed = static_cast<uint64_t>(f.seed);
  lab::AliasingBound b;
  std::string error;
  if (!lab::aliasingBound(evaluator, config, b, error)) fail(error);
  auto ratio = [](const lab::EvalRecord& e) {
    return e.meanPathRatio ? nlohmann::ordered_json(*e.meanPathRatio) : nlohmann::ordered_json();
  };
  if (f.json) {
    nlohmann::ordered_json j;
    j["map"] = c.map;
    j["repr"] = rl::observerName(c.repr);
    j["rounds"] = f.aliasingConfig.rounds;
    j["round_starts"] = f.aliasingConfig.starts;
    j["clearance"] = f.aliasingConfig.clearance;
    j["seed"] = f.seed;
    j["labels"] = b.labels;
    j["distinct"] = b.distinct;
    j["agreement"] = b.agreement;
    j["starts"] = b.oracle.starts;
    j["oracle"] = {{"success", b.oracle.successRate},
                   {"collisions", b.oracle.collisionRate},
                   {"path_ratio", ratio(b.oracle)}};
    j["imitation"] = {{"success", b.imitation.successRate},
                      {"collisions", b.imitation.collisionRate},
                      {"path_ratio", ratio(b.imitation)},
                      {"unseen_decisions", b.unseen}};
    std::printf("%s\n", j.dump(2).c_str());
    return;
  }
  std::printf(
      "%s on %s: %d rounds x %d starts, %zu oracle labels in %zu distinct "
      "observations, %.1f %% of them equal to their observation's majority\n",
      rl::observerName(c.repr), c.map.c_str(), f.aliasingConfig.rounds, f.aliasingConfig.starts,
      b.labels, b.distinct, 100.0 * b.agreement);
  std::printf("from %d test starts   success  collisions  path ratio\n", b.oracle.starts);
  auto row = [](const char* name, const lab::EvalRecord& e) {
    std::printf("%-20s %7.1f %%  %8.1f %%  %10.2f\n", name, 100.0 * e.successRate,
                100.0 * e.collisionRate, e.meanPathRatio.value_or(NAN));
  };
  row("oracle on the pose", b.oracle);
  row("oracle imitated", b.imitation);
  std::printf(
      "(%zu of the imitation's test decisions in observations never labelled: the "
      "majority of their structure part)\n",
      b.unseen);
}

void runObserve(const ObserveFlags& f) {
  lab::TrainConfig c;
  std::string error;
  // defaults < --ablation < flags < --set
  for (const std::string& a : f.ablations)
    if (!lab::applyAblation(c, a, error)) fail("--ablation: " + error);
  if (!f.map.empty()) c.map = f.map;
  if (!f.repr.empty() && !lab::setConfigValue(c, "repr", f.repr, error)) fail(error);
  if (f.aliasing) c.eval.starts = f.starts;
  c.sensors.visibility =
      f.visibility == "all" ? engine::Visibility::kAll : engine::Visibility::kVisible;
  if (f.laser) c.sensors.source = engine::SensorSource::kLaser;
  for (const std::string& s : f.sets)
    if (!lab::setConfigField(c, s, error)) fail(error);
  if ((f.census ? 1 : 0) + (f.agreement ? 1 : 0) + (f.aliasing ? 1 : 0) +
          (f.pose.empty() ? 0 : 1) !=
      1)
    fail("observe: give exactly one of --pose, --census, --agreement and --aliasing");
  engine::Map map;
  if (!lab::loadConfigMap(c.map, map, error)) fail(error);
  if (f.agreement) return runAgreement(f, c, map);
  std::shared_ptr<const lab::Perception> perception = lab::Perception::create(map, c, error);
  if (!perception) fail(error);
  if (f.census) return runCensus(f, c, *perception);
  if (f.aliasing) {
    auto evaluator = lab::Evaluator::create(perception, error);
    if (!evaluator) fail(error);
    return runAliasing(f, c, *evaluator);
  }
  double x, y, thetaDeg;
  parsePose(f.pose, "--pose", x, y, thetaDeg);
  engine::Pose pose{x, y, engine::degToRad(thetaDeg)};
  engine::Percept percept;
  rl::Observation obs;
  perception->observeAt(pose, percept, obs);
  // The RLPR bits are shown for every representation (the structure the robot is in).
  rl::Percept rp;
  lab::toRlPercept(percept, pose, rp);
  rl::Observation bits;
  rl::computeRlpr(c.observer.rlpr, rp.segments, bits);
  const rl::Schema& schema = perception->observer().schema();

  nlohmann::ordered_json j;
  j["map"] = c.map;
  j["pose"] = {x, y, thetaDeg};
  j["repr"] = rl::observerName(c.repr);
  j["colors"] = percept.colors;
  std::vector<int> r(bits.v.begin(), bits.v.begin() + bits.n);
  j["rlpr"] = r;
  std::vector<int> o(obs.v.begin(), obs.v.begin() + obs.n);
  j["observation"] = o;
  j["names"] = schema.names;
  if (obs.nc > 0) j["continuous"] = std::vector<double>(obs.c.begin(), obs.c.begin() + obs.nc);
  j["state_id"] = obs.key();
  nlohmann::ordered_json segs = nlohmann::ordered_json::array();
  for (const auto& s : percept.segments)
    segs.push_back({{"a", {s.a.x(), s.a.y()}},
                    {"b", {s.b.x(), s.b.y()}},
                    {"color", s.color},
                    {"wall", s.wall}});
  j["segments"] = segs;
  nlohmann::ordered_json lms = nlohmann::ordered_json::array();
  for (const auto& l : percept.landmarks)
    lms.push_back({{"id", l.id},
                   {"color", l.color},
                   {"bearing_deg", engine::radToDeg(l.bearing)},
                   {"distance", l.distance}});
  j["landmarks"] = lms;
  if (f.json) {
    std::printf("%s\n", j.dump(2).c_str());
    return;
  }
  std::printf("pose (%.2f, %.2f, %.1f°) on %s, %s\n", x, y, thetaDeg, c.map.c_str(),
              rl::observerName(c.repr));
  std::printf("colour views c1..c%zu (right to left): ", percept.colors.size());
  for (int v : percept.colors) std::printf("%d ", v);
  std::printf("\nRLPR R1..R13: ");
  for (int v : r) std::printf("%d", v);
  std::printf("\nobservation: ");
  for (size_t i = 0; i < o.size(); ++i) std::printf("%s=%d ", schema.names[i].c_str(), o[i]);
  std::printf("\nstate id: %llu\n%zu wall segments, %zu landmarks seen\n",
              static_cast<unsigned long long>(obs.key()), percept.segments.size(),
              percept.landmarks.size());
}

}  // namespace

void addObserveCommand(CLI::App& app) {
  auto f = std::make_shared<ObserveFlags>();
  CLI::App* cmd = app.add_subcommand(
      "observe", "print what the robot observes at one pose, or --census over the whole map");
  cmd->add_option("--map", f->map, "map file (default maps/office.json)");
  cmd->add_option("--pose", f->pose, "X,Y,THETA (metres, metres, degrees)");
  cmd->add_flag("--census", f->census,
                "count distinct observations over the map's free space instead of one pose");
  cmd->add_flag("--agreement", f->agreement,
                "share of poses whose RLPR bits from the laser scan equal the ground truth's");
  cmd->add_flag("--aliasing", f->aliasing,
                "how short paths on this representation can be: a shortest-path oracle on the "
                "true pose, and the oracle imitated on the observations alone");
  cmd->add_option("--starts", f->starts, "aliasing: test starts evaluated (default 300)")
      ->check(CLI::Range(1, 100000));
  cmd->add_option("--rounds", f->aliasingConfig.rounds,
                  "aliasing: imitation rounds, the first following the oracle (default 6)")
      ->check(CLI::Range(1, 1000));
  cmd->add_option("--round-starts", f->aliasingConfig.starts,
                  "aliasing: random training starts per round (default 300)")
      ->check(CLI::Range(1, 1000000));
  cmd->add_option("--clearance", f->aliasingConfig.clearance,
                  "aliasing: metres the oracle keeps from walls beyond the radius (default 0.1)")
      ->check(CLI::Range(0.0, 10.0));
  auto* cell = cmd->add_option("--cell", f->cell,
                               "census / agreement grid cell, metres (default 0.05 / 0.25)")
                   ->check(CLI::PositiveNumber);
  auto* headings = cmd->add_option("--headings", f->headings,
                                   "census / agreement headings per cell (default 72 / 16)")
                       ->check(CLI::Range(1, 3600));
  cmd->add_option("--laser-noise", f->laserNoise,
                  "agreement: laser range noise std dev, metres (default 0)")
      ->check(CLI::Range(0.0, 10.0));
  cmd->add_option(
         "--seed", f->seed,
         "agreement: seed of the laser noise; aliasing: of the training starts (default 1)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--repr", f->repr, "representation (default le-rlpr)")
      ->check(CLI::IsMember(rl::observerNames()));
  cmd->add_option("--visibility", f->visibility, "visible or all")
      ->check(CLI::IsMember({"visible", "all"}));
  cmd->add_flag("--laser", f->laser, "segments from the simulated laser scan");
  cmd->add_flag("--json", f->json, "print JSON");
  cmd->add_option("--ablation", f->ablations, lab::ablationHelp());
  cmd->add_option("--set", f->sets, "PATH=VALUE: set any configuration field (repeatable)");
  cmd->callback([f, cell, headings] {
    f->cellGiven = cell->count() > 0;
    f->headingsGiven = headings->count() > 0;
    runObserve(*f);
  });
}

}  // namespace cli
