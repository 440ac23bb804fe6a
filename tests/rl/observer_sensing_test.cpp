// Observers on percepts built as the ground-truth sensor would ('all' visibility): le-RLPR is
// invariant under translation along a straight corridor, and observe() does not allocate.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "rl/observers.h"
#include "tests/rl/alloc_counter.h"

namespace rl {
namespace {

constexpr double kPi = std::numbers::pi;

std::vector<int16_t> values(const Observation& o) {
  return std::vector<int16_t>(o.v.begin(), o.v.begin() + o.n);
}

// ---- A minimal ground-truth sensor ('all' visibility), as the engine would build percepts ----

struct WorldWall {
  Vec2 a, b;
  int color = 0;
};

// Percept of a robot at (x, y, θ): walls in the robot frame clipped to dMax, colour views β_i.
Percept sense(const std::vector<WorldWall>& walls, double x, double y, double theta,
              const ObserverConfig& config, double dMax = 10.0) {
  Percept p;
  p.x = x;
  p.y = y;
  p.theta = theta;
  const double c = std::cos(theta), s = std::sin(theta);
  auto toRobot = [&](const Vec2& w) {
    const Vec2 d(w.x() - x, w.y() - y);
    return Vec2(c * d.x() + s * d.y(), -s * d.x() + c * d.y());
  };
  RlprConfig range;
  range.dRlpr = dMax;
  std::vector<Segment> local;
  for (const WorldWall& w : walls) {
    Segment l{toRobot(w.a), toRobot(w.b)}, clipped;
    local.push_back(l);
    if (clipToRlprRange(range, l, clipped)) p.segments.push_back(clipped);
  }
  for (int i = 0; i < config.views; ++i) {
    const double beta = config.viewFirst + config.viewStep * i;
    const Vec2 dir(std::cos(beta), std::sin(beta));
    double best = dMax;
    int color = 0;
    for (size_t k = 0; k < walls.size(); ++k) {
      // Ray t·dir against segment a + u (b − a).
      const Vec2 a = local[k].a, e = local[k].b - local[k].a;
      const double den = dir.x() * e.y() - dir.y() * e.x();
      if (std::abs(den) < 1e-12) continue;
      const double t = (a.x() * e.y() - a.y() * e.x()) / den;
      const double u = (a.x() * dir.y() - a.y() * dir.x()) / den;
      if (t >= 0.0 && t <= best && u >= 0.0 && u <= 1.0) {
        best = t;
        color = walls[k].color;
      }
    }
    p.colors.push_back(color);
  }
  return p;
}

// A long straight corridor (walls y = ±1, left wall colour 2, right wall colour 3) with a
// colour-5 end wall at x = 20.
std::vector<WorldWall> corridor() {
  return {{Vec2(-100, 1), Vec2(20, 1), 2},
          {Vec2(-100, -1), Vec2(20, -1), 3},
          {Vec2(20, -1), Vec2(20, 1), 5}};
}

TEST(LeRlpr, InvariantUnderTranslationAlongCorridor) {
  const ObserverConfig c;
  const LeRlprObserver le{c};
  const auto walls = corridor();
  // Right views see colour 3, left views colour 2, ahead nothing within 10 m; walls on both sides.
  const std::vector<int16_t> expected = {3, 3, 3, 0, 2, 2, 2, 1, 0, 1,
                                         1, 1, 0, 1, 1, 0, 0, 0, 0, 0};
  for (double x = -30.0; x < 9.9; x += 0.37) {
    Observation o;
    le.observe(sense(walls, x, 0.0, 0.0, c), o);
    EXPECT_EQ(values(o), expected) << "x = " << x;
  }
  // Heading back: left and right swap.
  Observation back;
  le.observe(sense(walls, 0.0, 0.0, kPi, c), back);
  EXPECT_EQ(values(back),
            (std::vector<int16_t>{2, 2, 2, 0, 3, 3, 3, 1, 0, 1, 1, 1, 0, 1, 1, 0, 0, 0, 0, 0}));
  // Where the corridor changes the observation changes: the end wall within 10 m, then within
  // the RLPR range, and a lateral shift next to the left wall.
  Observation o;
  le.observe(sense(walls, 12.0, 0.0, 0.0, c), o);
  EXPECT_EQ(o.v[3], 5);
  EXPECT_EQ(o.v[7 + 1], 0);
  le.observe(sense(walls, 18.0, 0.0, 0.0, c), o);
  EXPECT_EQ(o.v[7 + 1], 1);
  le.observe(sense(walls, 0.0, 0.5, 0.0, c), o);
  EXPECT_EQ(o.v[7 + 8], 1);   // R9 near left
  EXPECT_EQ(o.v[7 + 12], 0);  // R13 near right still free
}

// ---- Hot path -----------------------------------------------------------------------------------

TEST(Observers, ObserveDoesNotAllocate) {
  const ObserverConfig c;
  std::vector<std::unique_ptr<Observer>> observers;
  for (const std::string& n : observerNames()) {
    std::string error;
    observers.push_back(makeObserver(n, c, error));
  }
  Percept p = sense(corridor(), 15.0, 0.3, 0.2, c);
  p.landmarks = {{1, 4, 0.1, 3.0}, {2, 6, -0.2, 1.0}, {4, 3, 1.6, 4.0}};
  Observation out;
  test::startCountingAllocations();
  for (const auto& o : observers) o->observe(p, out);
  EXPECT_EQ(test::stopCountingAllocations(), 0);
  // The counter works: geometry() allocates.
  ObserverGeometry g;
  test::startCountingAllocations();
  observers[0]->geometry(p, g);
  EXPECT_GT(test::stopCountingAllocations(), 0);
}

}  // namespace
}  // namespace rl
