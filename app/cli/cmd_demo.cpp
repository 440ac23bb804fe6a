// rlpr-lab demo: the headless main job. Trains le-RLPR (TSTC) on a map and writes the learning
// curves, pictures of the representation and the learned Q field, and a video of greedy
// episodes; each step calls the function of the subcommand a user would type (and prints that
// command line).
#include <cstdio>
#include <filesystem>
#include <memory>

#include "app/cli/commands.h"
#include "app/cli/common.h"
#include "app/cli/requests.h"
#include "app/lab/open_run.h"

namespace fs = std::filesystem;

namespace cli {
namespace {

// Longest demo video, seconds: long episodes play faster to fit, none is cut.
constexpr double kDemoVideoSeconds = 60.0;

// Prints the command line a user would type for the step that follows.
void announce(const std::string& line) {
  std::printf("\n$ rlpr-lab %s\n", line.c_str());
  std::fflush(stdout);
}

// A picture request writing `out` with the default size.
PictureRequest picture(const fs::path& out) {
  PictureRequest p;
  p.out = out.string();
  return p;
}

// Trains the demo's run into `run`.
void trainStep(const DemoRequest& d, const std::string& map, const std::string& run) {
  TrainRequest train;
  train.config.map = map;
  train.config.seed = d.seed;
  train.config.episodes = d.episodes;
  train.out = run;
  train.force = true;
  const std::string episodes =
      d.episodes >= 0 ? " --episodes " + std::to_string(d.episodes) : std::string();
  announce("train --map " + map + " --out " + run + " --force --seed " + std::to_string(d.seed) +
           episodes);
  runTrain(train);
}

// The three learning curves of the run.
void plotSteps(const fs::path& dir, const std::string& run) {
  for (const char* metric : {"success", "steps", "collision"}) {
    PlotRequest plot;
    plot.picture = picture(dir / (std::string("curve-") + metric + ".png"));
    plot.runs = {run};
    plot.metric = metric;
    announce("plot --run " + run + " --metric " + metric + " --out " + plot.picture.out);
    runPlot(plot);
  }
}

// One picture of views `views` of the run (at `pose` when not empty).
void renderStep(const std::string& run, const std::string& views, const std::string& pose,
                const fs::path& out) {
  RenderRequest render;
  render.picture = picture(out);
  render.run = run;
  render.views = views;
  render.pose = pose;
  announce("render --run " + run + (pose.empty() ? "" : " --pose " + pose) + " --views " + views +
           " --out " + render.picture.out);
  runRender(render);
}

}  // namespace

void runDemo(const DemoRequest& d) {
  const std::string map = d.map.empty() ? defaultMapPath() : d.map;
  const fs::path dir(d.out);
  const std::string run = (dir / "le-rlpr-tstc").string();
  std::printf("rlpr-lab demo: le-RLPR with TSTC learns %s; outputs go to %s/\n", map.c_str(),
              d.out.c_str());
  trainStep(d, map, run);
  plotSteps(dir, run);

  // A pose to explain le-RLPR at: the first test start of the run.
  std::string error;
  auto session = lab::openRun(run, {}, error);
  if (!session) fail(error);
  const engine::Pose& p = session->testStarts().front();
  char pose[96];
  std::snprintf(pose, sizeof pose, "%.3f,%.3f,%.1f", p.x, p.y, engine::radToDeg(p.theta));
  renderStep(run, "map,robot,perception,rlpr", pose, dir / "le-rlpr-explained.png");
  renderStep(run, "map,q", "", dir / "q-field.png");
  renderStep(run, "map,decision", "", dir / "decision-states.png");
  // The video shows whole episodes that reach the goal: the first test starts whose evaluated
  // greedy episode does (the video command prints which), played faster when they would not
  // fit into kDemoVideoSeconds.
  VideoRequest video;
  video.picture = picture(dir / "greedy-episodes.mp4");
  video.run = run;
  video.episodes = d.videoEpisodes;
  video.episodesGiven = true;
  video.goalOnly = true;
  video.fit = kDemoVideoSeconds;
  char seconds[32];
  std::snprintf(seconds, sizeof seconds, "%g", kDemoVideoSeconds);
  announce("video --run " + run + " --episodes " + std::to_string(d.videoEpisodes) +
           " --goal-only --fit " + seconds + " --out " + video.picture.out);
  runVideo(video);
  const int n = d.videoEpisodes;
  std::printf(
      "\ndemo done. In %s/:\n"
      "  le-rlpr-tstc/          run folder (config.json, episodes.csv, eval.csv, agent.bin, ...)\n"
      "  curve-*.png            learning curves (greedy success, steps to goal, collisions)\n"
      "  le-rlpr-explained.png  the RLPR regions and colour views at one pose\n"
      "  q-field.png            the learned Q-values projected onto the map\n"
      "  decision-states.png    decision / non-decision states\n"
      "  greedy-episodes.mp4    %d greedy episode%s that reach%s the goal (at most 60 s; the\n"
      "                         test starts shown are printed above)\n",
      d.out.c_str(), n, n == 1 ? "" : "s", n == 1 ? "es" : "");
}

void addDemoCommand(CLI::App& app) {
  auto f = std::make_shared<DemoRequest>();
  CLI::App* cmd = app.add_subcommand(
      "demo", "train le-RLPR on a map and write curves, pictures and a video (headless)");
  cmd->add_option("map", f->map, "map file (default maps/office.json)");
  cmd->add_option("--out", f->out, "output folder (default runs/demo)");
  cmd->add_option("--episodes", f->episodes, "training episodes (default: the config default)");
  cmd->add_option("--video-episodes", f->videoEpisodes, "greedy episodes in the video")
      ->check(CLI::Range(1, 100));
  cmd->add_option("--seed", f->seed, "seed of the training run");
  cmd->callback([f] { runDemo(*f); });
}

}  // namespace cli
