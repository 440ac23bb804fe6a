// Plot rendering headless (llvmpipe): the confidence band, interval bars and bars land where
// their values say. Pixel probes at screen positions computed from plotFrame, not golden
// images, so fonts and anti-aliasing do not matter: each probe sits well inside a shape or
// well outside every one.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "app/lab/views/plot_view.h"
#include "tests/app/views/view_test_util.h"

namespace lab::views {
namespace {

constexpr int kW = 640, kH = 400;

struct Image {
  std::vector<uint8_t> rgba;
  PlotFrame frame;
  // The pixel covering screen point (x, y) as 0xRRGGBB.
  uint32_t at(double x, double y) const {
    size_t i = (static_cast<size_t>(std::floor(y)) * kW + static_cast<size_t>(std::floor(x))) * 4;
    return (uint32_t(rgba[i]) << 16) | (uint32_t(rgba[i + 1]) << 8) | rgba[i + 2];
  }
};

Image render(const Plot& plot) {
  Image img;
  std::string error;
  Offscreen* screen = test::sharedScreen(kW, kH, error);
  EXPECT_NE(screen, nullptr) << error;
  if (!screen) return img;
  ViewStyle style;
  engine::DrawList list;
  drawPlot(plot, Vec2(0, 0), Vec2(kW, kH), style, list);
  screen->render(list, engine::Camera(Vec2::Zero(), 1.0, kW, kH), style.background);
  screen->read(img.rgba);
  img.frame = plotFrame(plot, Vec2(0, 0), Vec2(kW, kH), style);
  return img;
}

// A colour over white at `alpha`, as 0xRRGGBB, within `tol` per channel of `got`.
bool near(uint32_t got, const Color& c, float alpha, int tol = 6) {
  auto ch = [](uint32_t v, int s) { return static_cast<int>((v >> s) & 0xFF); };
  float comp[3] = {c.r, c.g, c.b};
  for (int k = 0; k < 3; ++k) {
    int want = static_cast<int>(std::lround(255.0 * (alpha * comp[k] + (1.0f - alpha))));
    if (std::abs(ch(got, 16 - 8 * k) - want) > tol) return false;
  }
  return true;
}

constexpr uint32_t kWhite = 0xFFFFFF;

// Background or a faint grid line: every channel light.
bool light(uint32_t v) {
  return ((v >> 16) & 0xFF) > 0xD0 && ((v >> 8) & 0xFF) > 0xD0 && (v & 0xFF) > 0xD0;
}

TEST(PlotRender, BandCoversExactlyTheIntervalAroundTheMean) {
  Plot plot;
  plot.unitRange = true;
  plot.series.push_back(Series{"a", {0, 10}, {0.5, 0.5}, {0.3, 0.3}, {0.7, 0.7}, 3});
  Image img = render(plot);
  ASSERT_TRUE(img.frame.valid);
  double x = img.frame.sx(2.5);  // away from the legend, the grid lines and the x ticks
  // Inside the band above and below the mean line, off the 0.2-step grid: the band colour.
  EXPECT_TRUE(near(img.at(x, img.frame.sy(0.65)), seriesColor(0), 0.2f))
      << std::hex << img.at(x, img.frame.sy(0.65));
  EXPECT_TRUE(near(img.at(x, img.frame.sy(0.35)), seriesColor(0), 0.2f));
  // Outside the band: background.
  EXPECT_EQ(img.at(x, img.frame.sy(0.75)), kWhite);
  EXPECT_EQ(img.at(x, img.frame.sy(0.25)), kWhite);
  // On the mean: the line itself.
  EXPECT_TRUE(near(img.at(x, img.frame.sy(0.5)), seriesColor(0), 1.0f, 10));
}

TEST(PlotRender, BandThatClosesWhereSeedsAgreeFillsOnlyBetween) {
  // The seeds agree from x = 0 to 10 (no width at all) and at x = 30 (a pinch).
  Plot plot;
  plot.unitRange = true;
  plot.series.push_back(Series{"a",
                               {0, 10, 20, 30, 40},
                               {0.2, 0.4, 0.6, 0.5, 0.5},
                               {0.2, 0.4, 0.4, 0.5, 0.3},
                               {0.2, 0.4, 0.8, 0.5, 0.7},
                               2});
  Image img = render(plot);
  const PlotFrame& f = img.frame;
  // Inside the band, off the grid lines: at x = 18 it spans [0.4, 0.72], at 38 [0.34, 0.66].
  for (auto [x, y] : {std::pair{18.0, 0.66}, {18.0, 0.46}, {38.0, 0.62}, {38.0, 0.37}})
    EXPECT_TRUE(near(img.at(f.sx(x), f.sy(y)), seriesColor(0), 0.2f)) << x << ", " << y;
  // Outside it nothing is filled: above the zero-width stretch, below the band at x = 25.
  EXPECT_EQ(img.at(f.sx(5), f.sy(0.45)), kWhite);
  EXPECT_EQ(img.at(f.sx(5), f.sy(0.25)), kWhite);
  EXPECT_EQ(img.at(f.sx(25), f.sy(0.3)), kWhite);
  EXPECT_EQ(img.at(f.sx(25), f.sy(0.77)), kWhite);
}

TEST(PlotRender, PointsCarryIntervalBarsFromLoToHi) {
  Plot plot;
  plot.unitRange = true;
  Series s{"a", {0, 1, 2}, {0.5, 0.5, 0.5}, {0.1, 0.1, 0.1}, {0.9, 0.9, 0.9}, 1};
  s.style = SeriesStyle::kPoints;
  plot.series.push_back(s);
  Image img = render(plot);
  double x = img.frame.sx(1.0);
  EXPECT_TRUE(near(img.at(x, img.frame.sy(0.75)), seriesColor(0), 1.0f, 20));
  EXPECT_TRUE(near(img.at(x, img.frame.sy(0.3)), seriesColor(0), 1.0f, 20));
  // Beyond the ends of the bar (on the x tick's faint grid line) and beside it: background.
  EXPECT_TRUE(light(img.at(x, img.frame.sy(0.95)))) << std::hex << img.at(x, img.frame.sy(0.95));
  EXPECT_EQ(img.at(x + 20, img.frame.sy(0.75)), kWhite);
  // The axis is widened so the end markers sit inside the frame.
  EXPECT_LT(img.frame.axes.xMin, 0.0);
  EXPECT_GT(img.frame.axes.xMax, 2.0);
}

TEST(PlotRender, BarsRiseFromZeroToTheirValue) {
  Plot plot;
  plot.unitRange = true;
  plot.categories = {"office", "real office"};
  Series a{"tstc", {0, 1}, {0.4, 0.8}, {0.35, 0.7}, {0.45, 0.9}, 1};
  Series b{"metric", {0, 1}, {0.2, 0.6}, {}, {}, 1};
  plot.series = {a, b};
  Image img = render(plot);
  const PlotFrame& f = img.frame;
  EXPECT_DOUBLE_EQ(f.axes.xMin, -0.5);
  EXPECT_DOUBLE_EQ(f.axes.xMax, 1.5);
  // Series 0 in category 0 rises to 0.4: coloured at 0.3 (off the whisker), white at 0.5.
  double off = 8.0;  // left of the whisker in the bar's middle
  EXPECT_TRUE(near(img.at(barCenter(plot, f, 0, 0) - off, f.sy(0.3)), seriesColor(0), 0.75f));
  EXPECT_EQ(img.at(barCenter(plot, f, 0, 0) - off, f.sy(0.5)), kWhite);
  // Series 1 in category 1 rises to 0.6 and has no whisker.
  EXPECT_TRUE(near(img.at(barCenter(plot, f, 1, 1), f.sy(0.5)), seriesColor(1), 0.75f));
  EXPECT_EQ(img.at(barCenter(plot, f, 1, 1), f.sy(0.65)), kWhite);
  // The whisker of series 0 in category 1 reaches 0.9 above its bar (0.8): ink there.
  uint32_t w = img.at(barCenter(plot, f, 1, 0), f.sy(0.85));
  EXPECT_LT(w & 0xFF, 0x60u) << std::hex << w;
  EXPECT_EQ(img.at(barCenter(plot, f, 1, 0), f.sy(0.95)), kWhite);
}

// A legend never hides data: with curves through every corner it goes into rows above the
// data area, whose pixels then show no series colour; with a free corner it stays there.
TEST(PlotRender, LegendGoesAboveWhenEveryCornerHidesData) {
  Plot plot;
  plot.unitRange = true;
  plot.series.push_back(Series{"rising, a long label", {0, 10}, {0.0, 1.0}, {}, {}, 3});
  plot.series.push_back(Series{"falling, another long label", {0, 10}, {1.0, 0.0}, {}, {}, 3});
  Image crossed = render(plot);
  ASSERT_TRUE(crossed.frame.valid);
  EXPECT_TRUE(crossed.frame.legendAbove);
  EXPECT_LT(crossed.frame.legendAt.y(), crossed.frame.p0.y());
  // Both lines are drawn whole: at the corners of the data area, the series' colours.
  EXPECT_TRUE(near(crossed.at(crossed.frame.sx(0.3), crossed.frame.sy(0.03)), seriesColor(0),
                   1.0f, 40));
  EXPECT_TRUE(near(crossed.at(crossed.frame.sx(0.3), crossed.frame.sy(0.97)), seriesColor(1),
                   1.0f, 40));

  Plot low;
  low.unitRange = true;
  low.series.push_back(Series{"low", {0, 10}, {0.1, 0.1}, {}, {}, 3});
  Image free = render(low);
  ASSERT_TRUE(free.frame.valid);
  EXPECT_FALSE(free.frame.legendAbove);
  EXPECT_GE(free.frame.legendAt.y(), free.frame.p0.y());
}

// A legend in a corner covers no part of any bar, not only no bar's middle: the zero-shot
// figure of experiments/transfer.json, whose legend in the top-left corner covered the left
// half of the tallest bar at 800 px when only bar middles were checked.
TEST(PlotRender, LegendInACornerCoversNoPartOfABar) {
  Plot plot;
  plot.title = "zero-shot-success";
  plot.yLabel = "final_success (IQM, 95 % CI)";
  plot.xLabel = "";
  plot.categories = {"office-modified", "office-unseen"};
  // Success of each policy on the two maps: value, interval low, interval high.
  plot.series = {
      Series{"untrained agent", {0, 1}, {0.013, 0.023}, {0.013, 0.023}, {0.013, 0.023}, 1},
      Series{"structure part θ_S (TSTC)", {0, 1}, {0.563, 0.127}, {0.384, 0.101}, {0.717, 0.176},
             1},
      Series{"APSST structure policy π_S", {0, 1}, {0.579, 0.123}, {0.369, 0.100}, {0.777, 0.162},
             1},
      Series{"the whole learned policy", {0, 1}, {0.804, 0.143}, {0.718, 0.113}, {0.885, 0.174},
             1}};
  for (double width : {640.0, 800.0, 1000.0}) {
    PlotFrame f = plotFrame(plot, Vec2(0, 0), Vec2(width, 0.625 * width), ViewStyle{});
    ASSERT_TRUE(f.valid);
    if (f.legendAbove) continue;
    const Vec2 a = f.legendAt, b = f.legendAt + f.legendSize;
    ASSERT_GT(f.legendSize.x(), 0.0);
    double half = 0.5 * (f.sx(0.8 / 4.0) - f.sx(0.0));
    for (size_t k = 0; k < plot.series.size(); ++k)
      for (size_t i = 0; i < 2; ++i) {
        double x = barCenter(plot, f, i, k);
        double top = f.sy(plot.series[k].hi[i]);
        bool overlaps = x + half > a.x() && x - half < b.x() && f.sy(0.0) > a.y() && top < b.y();
        EXPECT_FALSE(overlaps) << "width " << width << ": the legend covers bar " << k
                               << " of category " << i;
      }
  }
}

// Long category labels wrap (and shrink if a word would not fit) so that neighbours never run
// into each other: the columns halfway between two categories stay background over the whole
// label band under the data area (the quality-offices figure, five maps with their sizes).
TEST(PlotRender, LongCategoryLabelsDoNotRunIntoEachOther) {
  Plot plot;
  plot.categories = {"office (20 × 12 m)", "office-modified (20 × 12 m)",
                     "office-goal-s1 (20 × 12 m, goal in S1)", "office-unseen (20 × 12 m)",
                     "real-office (48 × 24 m)"};
  plot.series = {Series{"a", {0, 1, 2, 3, 4}, {3, 3.7, 3.9, 3.4, 9.2}, {}, {}, 1}};
  plot.xLabel = "";
  Image img = render(plot);
  const PlotFrame& f = img.frame;
  ASSERT_TRUE(f.valid);
  // The labels take more than one line, so the data area ends higher than with one-word labels.
  Plot shortLabels = plot;
  shortLabels.categories = {"a", "b", "c", "d", "e"};
  EXPECT_LT(f.p1.y(), render(shortLabels).frame.p1.y() - 5.0);
  int ink = 0;
  for (int i = 0; i + 1 < 5; ++i) {
    double mid = 0.5 * (f.sx(i) + f.sx(i + 1));
    for (double y = f.p1.y() + 3.0; y < kH - 2.0; y += 1.0)
      for (double dx : {-1.0, 0.0, 1.0})
        if (img.at(mid + dx, y) != kWhite) ++ink;
  }
  EXPECT_EQ(ink, 0) << "pixels of label ink between two categories";
  // And the labels are there: ink under the first category's bar.
  int under = 0;
  for (double y = f.p1.y() + 3.0; y < f.p1.y() + 30.0; y += 1.0)
    for (double dx = -20.0; dx <= 20.0; dx += 1.0)
      if (img.at(f.sx(0) + dx, y) != kWhite) ++under;
  EXPECT_GT(under, 10);
}

// Category names too long for their bars even at 60 % stand upright, each whole: the data area
// ends higher, the columns between two categories stay background and every bar has ink below.
TEST(PlotRender, CategoryNamesTooWideEvenSmallerStandUpright) {
  Plot plot;
  for (int i = 0; i < 13; ++i) plot.categories.push_back("views-7-round-" + std::to_string(i));
  Series s{"", {}, {}, {}, {}, 1};
  for (int i = 0; i < 13; ++i) {
    s.x.push_back(i);
    s.y.push_back(1.0 + i);
  }
  plot.series = {s};
  plot.xLabel = "ablation";
  Image img = render(plot);
  const PlotFrame& f = img.frame;
  ASSERT_TRUE(f.valid);
  Plot shortNames = plot;
  for (auto& c : shortNames.categories) c = "a";
  EXPECT_LT(f.p1.y(), render(shortNames).frame.p1.y() - 40.0);
  EXPECT_FALSE(f.legendAbove);
  int between = 0;
  for (int i = 0; i + 1 < 13; ++i) {
    double mid = 0.5 * (f.sx(i) + f.sx(i + 1));
    for (double y = f.p1.y() + 3.0; y < f.p1.y() + 60.0; y += 1.0)
      if (img.at(mid, y) != kWhite) ++between;
  }
  EXPECT_EQ(between, 0);
  for (int i = 0; i < 13; ++i) {
    int under = 0;
    for (double y = f.p1.y() + 3.0; y < f.p1.y() + 60.0; y += 1.0)
      for (double dx = -4.0; dx <= 4.0; dx += 1.0)
        if (img.at(f.sx(i) + dx, y) != kWhite) ++under;
    EXPECT_GT(under, 20) << "category " << i;
  }
}

}  // namespace
}  // namespace lab::views
