#include "app/gui/lecture.h"

#include <algorithm>
#include <cmath>

#include "app/gui/grid_live.h"
#include "app/gui/input_state.h"
#include "app/gui/map_files.h"
#include "app/gui/panels.h"
#include "app/gui/presets.h"
#include "app/lab/views/view_common.h"
#include "imgui.h"

namespace gui {

const std::vector<LectureSpeed>& lectureSpeeds() {
  static const std::vector<LectureSpeed> ladder = {
      {"slow motion", true, 0},
      {"1 action / frame", false, 1},
      {"10 actions / frame", false, 10},
      {"100 actions / frame", false, 100},
      {"1000 actions / frame", false, 1000},
      {"as fast as possible", false, 0},
  };
  return ladder;
}

int lectureSpeedIndex(const LiveRuns& live) {
  const std::vector<LectureSpeed>& ladder = lectureSpeeds();
  if (live.slowMotion()) return 0;
  const int last = static_cast<int>(ladder.size()) - 1;
  if (live.speed() == 0) return last;
  for (int i = 1; i < last; ++i)
    if (ladder[static_cast<size_t>(i)].actionsPerFrame >= live.speed()) return i;
  return last;
}

void setLectureSpeed(LiveRuns& live, int index) {
  const std::vector<LectureSpeed>& ladder = lectureSpeeds();
  const LectureSpeed& s =
      ladder[static_cast<size_t>(std::clamp(index, 0, static_cast<int>(ladder.size()) - 1))];
  if (!s.slow) live.setSpeed(s.actionsPerFrame);
  live.setSlowMotion(s.slow);
}

const char* lectureKeyHelp() {
  return "Space  pause / go on     →  one action     + −  speed     1–9  presets     Esc  leave";
}

namespace {

// The grid world's keys: space plays, → one update (Shift: one episode), + − the play speed.
void gridKeys(GridLive& grid, bool faster, bool slower) {
  auto pressed = [](int key) { return ImGui::IsKeyPressed(key, false); };
  if (pressed(keys::kSpace)) grid.setPlaying(!grid.playing());
  if (ImGui::IsKeyPressed(keys::kRight, true)) {
    grid.setPlaying(false);
    if (ImGui::GetIO().KeyShift)
      grid.stepEpisode();
    else
      grid.stepUpdate();
  }
  if (faster && !slower) grid.setSpeed(2 * grid.speed());
  if (slower && !faster) grid.setSpeed(grid.speed() / 2);
}

}  // namespace

void lectureKeys(PanelContext& ctx, const std::vector<unsigned>& typed) {
  const ImGuiIO& io = ImGui::GetIO();
  if (io.WantTextInput || ctx.files.modal()) return;
  auto pressed = [](int key) { return ImGui::IsKeyPressed(key, false); };
  auto typedChar = [&typed](unsigned c) {
    return std::find(typed.begin(), typed.end(), c) != typed.end();
  };
  if (pressed(keys::kEscape)) {
    ctx.editor.setLecture(false);
    return;
  }
  const std::vector<Preset>& list = presets();
  for (size_t i = 0; i < 9 && i < list.size(); ++i)
    if (pressed(keys::k1 + static_cast<int>(i)) || pressed(keys::kKeypad1 + static_cast<int>(i)))
      ctx.files.guard(Pending::kPreset, list[i].name);
  const bool faster = pressed(keys::kEqual) || pressed(keys::kKeypadAdd) || typedChar('+');
  const bool slower = pressed(keys::kMinus) || pressed(keys::kKeypadSubtract) || typedChar('-');
  if (ctx.grid != nullptr && ctx.grid->active()) {
    gridKeys(*ctx.grid, faster, slower);
    return;
  }
  LiveRuns& live = ctx.live;
  if (faster != slower) setLectureSpeed(live, lectureSpeedIndex(live) + (faster ? 1 : -1));
  if (pressed(keys::kSpace)) {
    ctx.editor.startLive();
    live.setRunning(!live.running());
  }
  if (ImGui::IsKeyPressed(keys::kRight, true)) {
    // One action, explained: training pauses first (in slow motion too).
    ctx.editor.startLive();
    live.setRunning(false);
    live.step(1);
  }
}

bool showsDecision(const LiveRun& run) {
  const LiveSnapshot& s = run.snapshot();
  return run.shown() && s.decision.valid && s.decision.serial == s.actions && !s.probe;
}

LecturePanel::LecturePanel(const LivePlotsConfig& plots) : plots_(plots) {}

namespace {

void heading(const char* text, ImFont* bold) {
  if (bold) ImGui::PushFont(bold);
  ImGui::TextWrapped("%s", text);
  if (bold) ImGui::PopFont();
}

}  // namespace

void LecturePanel::draw(PanelContext& ctx, const std::string& title, ImFont* bold) {
  heading(title.empty() ? "rlpr-lab" : title.c_str(), bold);
  if (ctx.grid != nullptr && ctx.grid->active()) {
    grid(*ctx.grid);
    return;
  }
  const LiveRuns& live = ctx.live;
  const LectureSpeed& speed = lectureSpeeds()[static_cast<size_t>(lectureSpeedIndex(live))];
  if (!live.active()) {
    ImGui::TextWrapped("Space starts learning; 1–9 load the presets.");
    return;
  }
  ImGui::Text("%s · %s", live.running() ? "▶ learning" : "paused", speed.name);
  runs(ctx);
  ImGui::Separator();
  const LiveRun& first = live.run(0);
  if (showsDecision(first)) {
    decision(ctx, first.snapshot());
  } else if (first.shown() && first.snapshot().probe) {
    explainObservation(first.snapshot(), ctx.doc.map(), ctx.style, true);
  } else {
    std::vector<PlotRun> curves;
    for (const LiveRun& r : live.runs())
      if (r.active())
        curves.push_back({&r.episodes(), r.snapshot().repr + ", " + r.snapshot().method});
    plots_.show(curves, ImGui::GetContentRegionAvail().x, ctx.pixelScale, ctx.style, ctx.time);
  }
}

void LecturePanel::grid(const GridLive& g) {
  const lab::GridSnapshot& s = g.snapshot();
  ImGui::Text("%s · %d update%s / step", g.playing() ? "▶ playing" : "paused", g.speed(),
              g.speed() == 1 ? "" : "s");
  ImGui::Separator();
  ImGui::TextWrapped("%s", g.title().c_str());
  if (s.learner && s.lastAction >= 0) {
    const char* moves[] = {"up", "right", "down", "left"};
    const ImVec4 explore(0.75f, 0.0f, 0.0f, 1.0f), greedy(0.0f, 0.25f, 0.7f, 1.0f);
    ImGui::TextColored(s.lastExploratory ? explore : greedy, "last move: %s (%s)",
                       moves[s.lastAction & 3],
                       s.lastExploratory ? "exploring: the traces are cut" : "greedy");
  }
  ImGui::Spacing();
  ImGui::TextWrapped("→ one %s, Shift+→ one episode, Space plays, + − play faster or slower.",
                     s.learner ? "move" : "sweep");
}

void LecturePanel::runs(PanelContext& ctx) {
  for (int i = 0; i < 2; ++i) {
    const LiveRun& run = ctx.live.run(i);
    if (!run.active()) continue;
    const LiveSnapshot& r = run.snapshot();
    const engine::Color col = lab::views::seriesColor(i);
    ImGui::TextColored(ImVec4(col.r, col.g, col.b, 1.0f), "■");
    ImGui::SameLine();
    ImGui::Text("%s · %s", r.repr.c_str(), r.method.c_str());
    if (!r.ready && !r.error.empty()) {
      ImGui::TextWrapped("cannot train: %s", r.error.c_str());
      continue;
    }
    ImGui::Text("episode %d · success %.0f %%", r.episodes,
                100.0 * recentSuccess(run.episodes(), 100));
  }
}

void LecturePanel::decision(PanelContext& ctx, const LiveSnapshot& s) {
  // The observation where the last action was chosen, as the map shows it now.
  const LiveDecision& d = s.decision;
  LiveSnapshot at = s;
  at.scene = d.scene;
  at.q = d.q;
  at.known = d.known;
  at.greedyAction = d.greedy;
  at.lastAction = d.action;
  const engine::Pose& p = d.scene.pose;
  ImGui::Text("action %ld at x %.1f, y %.1f, θ %.0f°", d.serial, p.x, p.y,
              engine::radToDeg(p.theta));
  ImGui::TextUnformatted("it observed:");
  explainObservation(at, ctx.doc.map(), ctx.style, true);
  ImGui::Separator();
  const ImVec4 explore(0.75f, 0.0f, 0.0f, 1.0f), greedy(0.0f, 0.25f, 0.7f, 1.0f);
  // Greedy moves tied for the largest Q: the agent picked one of them.
  int tied = 0;
  for (double q : d.q) tied += q == d.q[static_cast<size_t>(d.greedy)] ? 1 : 0;
  const char* why = d.explored ? "exploring: a random action"
                    : tied > 1 ? "greedy: one of the largest, equal Q"
                               : "greedy: the largest Q";
  ImGui::TextColored(d.explored ? explore : greedy, "→ %s (%s)", actionName(d.action), why);
  const char* outcome = d.goal ? " · goal reached" : d.collision ? " · hit a wall" : "";
  ImGui::Text("reward %.0f%s", d.reward, outcome);
}

}  // namespace gui
