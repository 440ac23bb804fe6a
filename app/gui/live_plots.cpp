#include "app/gui/live_plots.h"

#include <algorithm>
#include <cmath>

#include "app/lab/views/plot_view.h"
#include "imgui.h"

namespace gui {

namespace {

// Plot text never larger than fits the panel's width: at a large UI scale the panel is capped at
// a third of the window, so the text scale follows the width (about 440 px per unit of scale).
constexpr float kPlotPixelsPerScale = 440.0f;

// A moving average of value(record) over `window` episodes, at most maxPoints points.
lab::views::Series movingAverage(const std::vector<lab::EpisodeRecord>& eps, const std::string& label,
                                 int window, int maxPoints,
                                 double (*value)(const lab::EpisodeRecord&)) {
  lab::views::Series s;
  s.label = label;
  const size_t n = eps.size();
  if (n == 0) return s;
  std::vector<double> prefix(n + 1, 0.0);
  for (size_t i = 0; i < n; ++i) prefix[i + 1] = prefix[i] + value(eps[i]);
  size_t step = std::max<size_t>(1, (n + static_cast<size_t>(maxPoints) - 1) /
                                        static_cast<size_t>(maxPoints));
  for (size_t end = std::min(n, step); ; end = std::min(n, end + step)) {
    size_t w = std::min(end, static_cast<size_t>(std::max(1, window)));
    s.x.push_back(eps[end - 1].episode);
    s.y.push_back((prefix[end] - prefix[end - w]) / static_cast<double>(w));
    if (end == n) break;
  }
  return s;
}

}  // namespace

double recentSuccess(const std::vector<lab::EpisodeRecord>& h, size_t n) {
  if (h.empty()) return 0.0;
  const size_t k = std::min(n, h.size());
  size_t s = 0;
  for (size_t i = h.size() - k; i < h.size(); ++i) s += h[i].success ? 1 : 0;
  return static_cast<double>(s) / static_cast<double>(k);
}

std::vector<lab::views::Plot> livePlots(const std::vector<PlotRun>& runs,
                                        const LivePlotsConfig& config) {
  struct Metric {
    const char* title;
    const char* yLabel;
    bool rate;
    double (*value)(const lab::EpisodeRecord&);
  };
  const Metric metrics[] = {
      {"success (moving average)", "success rate", true,
       [](const lab::EpisodeRecord& r) { return r.success ? 1.0 : 0.0; }},
      {"steps per episode", "steps", false,
       [](const lab::EpisodeRecord& r) { return static_cast<double>(r.steps); }},
      {"return per episode", "return", false, [](const lab::EpisodeRecord& r) { return r.ret; }},
      {"distinct observations", "observations", false,
       [](const lab::EpisodeRecord& r) { return static_cast<double>(r.statesSeen); }},
  };
  std::vector<lab::views::Plot> plots;
  for (const Metric& m : metrics) {
    lab::views::Plot p;
    p.title = m.title;
    p.yLabel = m.yLabel;
    p.unitRange = m.rate;
    // Observations seen is a running count: no averaging.
    int window = std::string(m.yLabel) == "observations" ? 1 : config.window;
    for (const PlotRun& r : runs)
      if (r.episodes != nullptr && !r.episodes->empty())
        p.series.push_back(movingAverage(*r.episodes, r.label, window, config.maxPoints, m.value));
    plots.push_back(std::move(p));
  }
  return plots;
}

LivePlots::LivePlots(const LivePlotsConfig& config) : config_(config) {}
LivePlots::~LivePlots() = default;

bool LivePlots::init(std::string& error) {
  engine::RendererConfig rc;
  rc.samples = 0;
  renderer_ = std::make_unique<engine::Renderer>(rc);
  return renderer_->init(error);
}

void LivePlots::show(const std::vector<PlotRun>& runs, float width, float pixelScale,
                     const lab::views::ViewStyle& style, double now) {
  size_t total = 0;
  for (const PlotRun& r : runs)
    if (r.episodes) total += r.episodes->size();
  if (total == 0) {
    ImGui::TextDisabled("No finished episodes yet.");
    return;
  }
  const int w = std::max(1, static_cast<int>(std::lround(width * pixelScale)));
  const int plotH = static_cast<int>(std::lround(static_cast<double>(config_.aspect) * w));
  const int shown = std::clamp(config_.curves, 1, 4);
  const int h = shown * plotH;
  bool stale = total != drawnEpisodes_ || w != drawnWidth_;
  if (stale && (now - drawnAt_ >= config_.refreshSeconds || w != drawnWidth_)) {
    lab::views::ViewStyle s = style;
    s.scale =
        std::min(style.scale * config_.textScale, static_cast<float>(w) / kPlotPixelsPerScale);
    engine::DrawList list;
    list.setSpace(engine::Space::kScreen);
    std::vector<lab::views::Plot> plots = livePlots(runs, config_);
    plots.resize(static_cast<size_t>(shown));
    for (size_t i = 0; i < plots.size(); ++i) {
      engine::Vec2 a(0.0, static_cast<double>(plotH) * static_cast<double>(i));
      lab::views::drawPlot(plots[i], a, a + engine::Vec2(w, plotH), s, list);
    }
    renderer_->resize(w, h);
    engine::Camera cam(engine::Vec2::Zero(), 1.0, w, h);
    renderer_->render(list, cam, s.background);
    drawnEpisodes_ = total;
    drawnWidth_ = w;
    drawnAt_ = now;
    height_ = static_cast<float>(h) / pixelScale;
  }
  // Room in the layout; blit() copies the picture there.
  ImGui::Dummy(ImVec2(width, height_));
  const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  const ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImVec2 ca = dl->GetClipRectMin(), cb = dl->GetClipRectMax();
  rect_[0] = a.x;
  rect_[1] = a.y;
  rect_[2] = b.x;
  rect_[3] = b.y;
  clip_[0] = std::max(ca.x, a.x);
  clip_[1] = std::max(ca.y, a.y);
  clip_[2] = std::min(cb.x, b.x);
  clip_[3] = std::min(cb.y, b.y);
  pixelScale_ = pixelScale;
  placed_ = true;
}

void LivePlots::blit(const engine::RenderTarget& target) {
  if (!placed_) return;
  placed_ = false;
  auto px = [this](float v) { return static_cast<int>(std::lround(v * pixelScale_)); };
  // Only the visible part (the panel scrolls).
  const engine::PixelRect clip{px(clip_[0]), px(clip_[1]), px(clip_[2]), px(clip_[3])};
  if (clip.empty()) return;
  target.blit(renderer_->framebuffer(), renderer_->width(), renderer_->height(), px(rect_[0]),
              px(rect_[1]), clip);
}

}  // namespace gui
