// rlpr-lab demo: the headless main job. Trains le-RLPR (TSTC) on a map and writes the learning
// curves, pictures of the representation and the learned Q field, and a video of greedy
// episodes; each step runs the same subcommand a user would type.
#include <cstdio>
#include <filesystem>
#include <memory>

#include "app/cli/commands.h"
#include "app/cli/common.h"
#include "app/lab/open_run.h"

namespace fs = std::filesystem;

namespace cli {
namespace {

// Longest demo video, seconds: long episodes play faster to fit, none is cut.
constexpr double kDemoVideoSeconds = 60.0;

// Runs one subcommand line through a fresh parser with every command registered.
void runLine(const std::vector<std::string>& args) {
  CLI::App app{"rlpr-lab"};
  app.require_subcommand(1);
  addCommands(app);
  std::vector<std::string> reversed(args.rbegin(), args.rend());
  std::string line;
  for (const auto& a : args) line += " " + a;
  std::printf("\n$ rlpr-lab%s\n", line.c_str());
  std::fflush(stdout);
  try {
    app.parse(reversed);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() != 0) fail("demo step failed:" + line + ": " + e.what());
  }
}

struct DemoFlags {
  std::string map;
  std::string out = "runs/demo";
  int episodes = -1;
  int videoEpisodes = 3;
  long long seed = 1;
};

}  // namespace

void runDemo(const std::string& mapPath, const std::string& out, int episodes, long long seed,
             int videoEpisodes) {
  std::string map = mapPath.empty() ? defaultMapPath() : mapPath;
  fs::path dir(out);
  std::string run = (dir / "le-rlpr-tstc").string();
  std::printf("rlpr-lab demo: le-RLPR with TSTC learns %s; outputs go to %s/\n", map.c_str(),
              out.c_str());
  std::vector<std::string> train = {"train", "--map",   map,      "--out",
                                    run,     "--force", "--seed", std::to_string(seed)};
  if (episodes >= 0) {
    train.push_back("--episodes");
    train.push_back(std::to_string(episodes));
  }
  runLine(train);
  for (const char* metric : {"success", "steps", "collision"})
    runLine({"plot", "--run", run, "--metric", metric, "--out",
             (dir / (std::string("curve-") + metric + ".png")).string()});

  // A pose to explain le-RLPR at: the first test start of the run.
  std::string error;
  auto session = lab::openRun(run, {}, error);
  if (!session) fail(error);
  const engine::Pose& p = session->testStarts().front();
  char pose[96];
  std::snprintf(pose, sizeof pose, "%.3f,%.3f,%.1f", p.x, p.y, engine::radToDeg(p.theta));
  runLine({"render", "--run", run, "--pose", pose, "--views", "map,robot,perception,rlpr", "--out",
           (dir / "le-rlpr-explained.png").string()});
  runLine({"render", "--run", run, "--views", "map,q", "--out", (dir / "q-field.png").string()});
  runLine({"render", "--run", run, "--views", "map,decision", "--out",
           (dir / "decision-states.png").string()});
  // The video shows whole episodes that reach the goal: the first test starts whose evaluated
  // greedy episode does (the video command prints which), played faster when they would not
  // fit into kDemoVideoSeconds.
  char seconds[32];
  std::snprintf(seconds, sizeof seconds, "%g", kDemoVideoSeconds);
  std::vector<std::string> video = {
      "video",       "--run", run,     "--episodes", std::to_string(videoEpisodes),
      "--goal-only", "--fit", seconds, "--out",      (dir / "greedy-episodes.mp4").string()};
  runLine(video);
  std::printf(
      "\ndemo done. In %s/:\n"
      "  le-rlpr-tstc/          run folder (config.json, episodes.csv, eval.csv, agent.bin, ...)\n"
      "  curve-*.png            learning curves (greedy success, steps to goal, collisions)\n"
      "  le-rlpr-explained.png  the RLPR regions and colour views at one pose\n"
      "  q-field.png            the learned Q-values projected onto the map\n"
      "  decision-states.png    decision / non-decision states\n"
      "  greedy-episodes.mp4    %d greedy episode%s that reach%s the goal (at most 60 s; the\n"
      "                         test starts shown are printed above)\n",
      out.c_str(), videoEpisodes, videoEpisodes == 1 ? "" : "s", videoEpisodes == 1 ? "es" : "");
}

void addDemoCommand(CLI::App& app) {
  auto f = std::make_shared<DemoFlags>();
  CLI::App* cmd = app.add_subcommand(
      "demo", "train le-RLPR on a map and write curves, pictures and a video (headless)");
  cmd->add_option("map", f->map, "map file (default maps/office.json)");
  cmd->add_option("--out", f->out, "output folder (default runs/demo)");
  cmd->add_option("--episodes", f->episodes, "training episodes (default: the config default)");
  cmd->add_option("--video-episodes", f->videoEpisodes, "greedy episodes in the video")
      ->check(CLI::Range(1, 100));
  cmd->add_option("--seed", f->seed, "seed of the training run");
  cmd->callback([f] { runDemo(f->map, f->out, f->episodes, f->seed, f->videoEpisodes); });
}

}  // namespace cli
