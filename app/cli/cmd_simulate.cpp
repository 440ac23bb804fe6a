// rlpr-lab simulate: runs episodes with a random or scripted policy (no learning) and writes one
// CSV row per action: pose after it, action, reward, collision, goal, colour views, segments.
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <memory>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "app/cli/commands.h"
#include "app/cli/common.h"
#include "app/lab/data_dir.h"
#include "base/random.h"
#include "engine/io/atomic_file.h"
#include "engine/map/map_io.h"
#include "engine/sim/episode.h"
#include "engine/sim/sensors.h"
#include "engine/sim/world.h"

namespace cli {
namespace {

struct SimulateFlags {
  std::string map;
  int episodes = 1;
  long long seed = 1;
  std::string policy = "random";
  std::string visibility = "visible";
  bool laser = false;
  int maxSteps = engine::EpisodeConfig{}.maxSteps;
  std::string start;
  std::string out;
  bool quiet = false;
};

// One action token: forward, left, right or 0, 1, 2; -1 if it is none of them.
int parseAction(const std::string& token) {
  if (token == "forward" || token == "0") return engine::kActionForward;
  if (token == "left" || token == "1") return engine::kActionLeft;
  if (token == "right" || token == "2") return engine::kActionRight;
  return -1;
}

std::string trim(const std::string& s) {
  size_t a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  size_t b = s.find_last_not_of(" \t\r");
  return s.substr(a, b - a + 1);
}

// Reads a script: actions one per line or comma-separated; '#' starts a comment.
std::vector<int> readScript(const std::string& path) {
  std::ifstream in(path);
  if (!in) fail(path + ": cannot open the script");
  std::vector<int> actions;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    line = line.substr(0, line.find('#'));
    std::stringstream ss(line);
    std::string token;
    while (std::getline(ss, token, ',')) {
      token = trim(token);
      if (token.empty()) continue;
      int a = parseAction(token);
      if (a < 0)
        fail(path + ":" + std::to_string(number) + ": '" + token +
             "' is not an action (forward, left, right or 0, 1, 2)");
      actions.push_back(a);
    }
  }
  if (actions.empty()) fail(path + ": the script holds no actions");
  return actions;
}

void runSimulate(const SimulateFlags& f) {
  // The policy: random, or a script replayed from its start in every episode.
  std::vector<int> script;
  if (f.policy.rfind("script:", 0) == 0)
    script = readScript(f.policy.substr(7));
  else if (f.policy != "random")
    fail("--policy: expected random or script:FILE, got '" + f.policy + "'");

  const std::string mapPath = f.map.empty() ? defaultMapPath() : lab::resolveDataPath(f.map);
  std::string error;
  auto map = engine::loadMap(mapPath, error);
  if (!map) fail(error + lab::dataPathNote(mapPath));
  engine::World world(*map, engine::MotionConfig{});
  engine::EpisodeConfig episodeConfig;
  episodeConfig.maxSteps = f.maxSteps;
  engine::SensorConfig sensing;
  sensing.visibility =
      f.visibility == "all" ? engine::Visibility::kAll : engine::Visibility::kVisible;
  if (f.laser) sensing.source = engine::SensorSource::kLaser;

  // Starts: a fixed pose, or random ones.
  std::optional<engine::StartSampler> sampler;
  engine::Pose fixedStart;
  if (!f.start.empty()) {
    double x = 0, y = 0, thetaDeg = 0;
    parsePose(f.start, "--start", x, y, thetaDeg);
    fixedStart = {x, y, engine::degToRad(thetaDeg)};
    if (world.poseCollides(fixedStart)) fail("--start: the robot there overlaps a wall");
  } else {
    sampler = engine::StartSampler::create(*map, error);
    if (!sampler) fail(mapPath + ": " + error);
  }

  // Streamed into engine/io's temporary file: the CSV appears whole at the end or not at all.
  engine::AtomicFile file(f.out);
  std::FILE* out = std::fopen(file.tempPath().c_str(), "w");
  if (!out) fail(f.out + ": cannot write: " + std::strerror(errno));
  std::fprintf(out, "episode,step,x,y,theta_deg,action,reward,collision,goal");
  for (int i = 1; i <= sensing.numColorRays; ++i) std::fprintf(out, ",c%d", i);
  std::fprintf(out, ",segments\n");

  std::mt19937_64 rng(static_cast<uint64_t>(f.seed));
  engine::Episode episode(world, episodeConfig);
  engine::Percept percept;
  long long rows = 0;
  for (int e = 0; e < f.episodes; ++e) {
    episode.begin(sampler ? sampler->sample(rng) : fixedStart);
    for (size_t k = 0; !episode.done(); ++k) {
      if (!script.empty() && k == script.size()) break;  // the script ran out
      const int action =
          script.empty() ? base::uniformInt(rng, 0, engine::kNumActions - 1) : script[k];
      const engine::EpisodeStep s = episode.step(action, rng);
      engine::sense(world, sensing, rng, percept);
      const engine::Pose& p = s.move.after;
      std::fprintf(out, "%d,%d,%.6f,%.6f,%.4f,%d,%g,%d,%d", e, episode.steps(), p.x, p.y,
                   engine::radToDeg(p.theta), action, s.reward, s.collision ? 1 : 0,
                   s.goal ? 1 : 0);
      for (int c : percept.colors) std::fprintf(out, ",%d", c);
      std::fprintf(out, ",%zu\n", percept.segments.size());
      ++rows;
    }
  }
  if (std::fclose(out) != 0) fail(f.out + ": write failed: " + std::strerror(errno));
  if (!file.commit(error)) fail(error);
  if (!f.quiet)
    std::printf("wrote %lld steps of %d episodes to %s\n", rows, f.episodes, f.out.c_str());
}

}  // namespace

void addSimulateCommand(CLI::App& app) {
  auto f = std::make_shared<SimulateFlags>();
  CLI::App* cmd = app.add_subcommand(
      "simulate", "run episodes with a random or scripted policy and write a per-step CSV");
  cmd->add_option("--map", f->map, "map file (default maps/office.json)");
  cmd->add_option("--episodes", f->episodes, "number of episodes (default 1)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--seed", f->seed, "seed of starts, policy and noise (default 1)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--policy", f->policy,
                  "random, or script:FILE (forward/left/right or 0/1/2, one per line or "
                  "comma-separated; replayed from the start in each episode, which ends when "
                  "the script does)");
  cmd->add_option("--visibility", f->visibility, "visible or all (default visible)")
      ->check(CLI::IsMember({"visible", "all"}));
  cmd->add_flag("--laser", f->laser, "segments from the simulated laser scan");
  cmd->add_option("--max-steps", f->maxSteps, "step cap per episode (default 1500)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--start", f->start, "X,Y,THETA start pose (metres, degrees; default random)");
  cmd->add_option("--out", f->out, "CSV file to write")->required();
  cmd->add_flag("--quiet", f->quiet, "print nothing on success");
  cmd->callback([f] { runSimulate(*f); });
}

}  // namespace cli
