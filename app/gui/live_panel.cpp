// The live panel.
#include <algorithm>
#include <iterator>
#include <string>
#include <vector>

#include "app/gui/grid_live.h"
#include "app/gui/panels.h"
#include "app/lab/views/view_common.h"
#include "imgui.h"
#include "rl/observers.h"

namespace gui {

namespace {

// A combo over `items`; true if the choice changed.
bool comboOf(const char* label, std::string& value, const std::vector<std::string>& items) {
  bool changed = false;
  if (ImGui::BeginCombo(label, value.c_str())) {
    for (const std::string& it : items)
      if (ImGui::Selectable(it.c_str(), it == value)) {
        changed = it != value;
        value = it;
      }
    ImGui::EndCombo();
  }
  return changed;
}

// A combo over the names of an enum's table; true if the choice changed.
template <class E>
bool comboOf(const char* label, E& value, const std::vector<rl::Named<E>>& names) {
  bool changed = false;
  if (ImGui::BeginCombo(label, rl::nameOf(names, value))) {
    for (const rl::Named<E>& n : names)
      if (ImGui::Selectable(n.name, n.value == value)) {
        changed = n.value != value;
        value = n.value;
      }
    ImGui::EndCombo();
  }
  return changed;
}

}  // namespace

LivePanel::LivePanel(const LivePlotsConfig& plots) : plots_(plots) {}

void LivePanel::draw(PanelContext& ctx) {
  if (ctx.grid != nullptr && ctx.grid->active()) {
    gridControls(ctx);
    return;
  }
  if (!ctx.live.active()) {
    ImGui::TextWrapped("Train the map in the editor live: the robot learns with the chosen "
                       "representation while you watch, inspect and drive it.");
    if (ImGui::Button("Start live view")) ctx.editor.startLive();
    ctx.items.remember("Start live view");
    return;
  }
  controls(ctx);
  speed(ctx);
  choices(ctx);
  ImGui::Separator();
  statistics(ctx);
  ImGui::Separator();
  std::vector<PlotRun> runs;
  for (const LiveRun& r : ctx.live.runs())
    if (r.active())
      runs.push_back({&r.episodes(), r.snapshot().repr + ", " + r.snapshot().method});
  plots_.show(runs, ImGui::GetContentRegionAvail().x, ctx.pixelScale, ctx.style, ctx.time);
}

void LivePanel::gridControls(PanelContext& ctx) {
  // The grid world: the algorithm, one update or one episode at a time, or playing.
  GridLive& grid = *ctx.grid;
  ImGui::TextWrapped("Grid world (book Example 1.1): the map read as a grid, stepped here.");
  std::string algo = lab::gridAlgoName(grid.algo());
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 10.0f);
  if (comboOf("algorithm", algo, lab::gridAlgoNames())) {
    lab::GridAlgo a = grid.algo();
    if (lab::parseGridAlgo(algo, a)) grid.setAlgo(a);
  }
  const float w = ImGui::GetFontSize() * 5.2f;
  if (ImGui::Button(grid.playing() ? "Pause" : "Play", ImVec2(w, 0)))
    grid.setPlaying(!grid.playing());
  ctx.items.remember("grid:Play");
  ImGui::SameLine();
  if (ImGui::Button("Update", ImVec2(w, 0))) grid.stepUpdate();
  ctx.items.remember("grid:Update");
  ImGui::SameLine();
  if (ImGui::Button("Episode", ImVec2(w, 0))) grid.stepEpisode();
  ctx.items.remember("grid:Episode");
  ImGui::SameLine();
  if (ImGui::Button("Reset", ImVec2(w, 0))) grid.reset();
  int speed = grid.speed();
  if (ImGui::SliderInt("updates / step", &speed, 1, 256, "%d", ImGuiSliderFlags_Logarithmic))
    grid.setSpeed(speed);
  ImGui::TextWrapped("%s", grid.title().c_str());
}

void LivePanel::controls(PanelContext& ctx) {
  LiveRuns& live = ctx.live;
  const float w = ImGui::GetFontSize() * 5.2f;
  if (ImGui::Button(live.running() ? "Pause" : "Train", ImVec2(w, 0)))
    live.setRunning(!live.running());
  ctx.items.remember("Train");
  ImGui::SameLine();
  if (ImGui::Button("Step", ImVec2(w, 0))) live.step(1);
  ctx.items.remember("Step");
  ImGui::SameLine();
  if (ImGui::Button("Reset", ImVec2(w, 0))) live.reset();
  ctx.items.remember("Reset");
}

void LivePanel::speed(PanelContext& ctx) {
  LiveRuns& live = ctx.live;
  bool fast = live.speed() == 0;
  if (ImGui::Checkbox("as fast as possible", &fast)) live.setSpeed(fast ? 0 : 1);
  ctx.items.remember("fast");
  if (fast) return;
  int sp = live.speed();
  if (ImGui::SliderInt("actions / frame", &sp, 1, 2000, "%d", ImGuiSliderFlags_Logarithmic))
    live.setSpeed(std::max(1, sp));
}

void LivePanel::choices(PanelContext& ctx) {
  // Representation and learner of each run; a change restarts that run.
  auto choose = [&](int i) {
    RunChoice c = ctx.live.choice(i);
    const std::string id = "##" + std::to_string(i);
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 8.0f);
    bool changed = comboOf(("repr" + id).c_str(), c.repr, rl::observerKindNames());
    ImGui::SameLine();
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 5.0f);
    changed |= comboOf(("method" + id).c_str(), c.method, lab::methodChoiceNames());
    if (changed) ctx.live.choose(i, c, ctx.doc);
  };
  choose(0);
  bool compare = ctx.live.comparing();
  if (ImGui::Checkbox("compare with", &compare)) ctx.editor.setCompare(compare);
  ctx.items.remember("compare with");
  if (ctx.live.comparing()) choose(1);
}

void LivePanel::statistics(PanelContext& ctx) {
  for (int i = 0; i < 2; ++i) {
    const LiveRun& run = ctx.live.run(i);
    if (!run.active()) continue;
    const LiveSnapshot& r = run.snapshot();
    ImGui::PushID(i);
    const engine::Color col = lab::views::seriesColor(i);
    ImGui::TextColored(ImVec4(col.r, col.g, col.b, 1.0f), "■");
    ImGui::SameLine();
    ImGui::Text("%s · %s%s", r.repr.c_str(), r.method.c_str(), r.busy ? " · recording video" : "");
    if (!r.ready && !r.error.empty()) {
      ImGui::PushTextWrapPos(0.0f);
      ImGui::TextColored(ImVec4(0.8f, 0.1f, 0.1f, 1.0f), "cannot train: %s", r.error.c_str());
      ImGui::PopTextWrapPos();
    } else {
      // Wrapped: at large UI scales the panel is narrower than these lines.
      ImGui::TextWrapped("episode %d · %.0f actions/s", r.episodes, r.actionsPerSecond);
      ImGui::TextWrapped("success (last 100 episodes) %.0f %%",
                         100.0 * recentSuccess(run.episodes(), 100));
      ImGui::TextWrapped("%zu observations · ε %.3f", r.statesSeen, r.epsilon);
      ImGui::TextWrapped("this episode: %d steps, return %.0f", r.episodeSteps, r.episodeReturn);
    }
    ImGui::PopID();
  }
  ImGui::Text("window %.0f frames/s", static_cast<double>(ImGui::GetIO().Framerate));
  if (ImGui::Button("Record video of a greedy episode")) ctx.editor.recordVideo();
  ctx.items.remember("Record video");
  const LiveSnapshot& s = ctx.live.run(0).snapshot();
  if (!s.videoPath.empty()) ImGui::TextDisabled("last video: %s", s.videoPath.c_str());
}

}  // namespace gui
