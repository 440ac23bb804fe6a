// Hashed tile coding: determinism, generalisation to nearby points, none to far ones, theta wraps.
#include "rl/tile_coding.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "rl/features.h"

namespace rl {
namespace {

using Tiles = std::array<uint32_t, kMaxActiveFeatures>;

Tiles tilesOf(double x, double y, double theta, const TileConfig& c = {}) {
  Tiles t{};
  const double p[3] = {x, y, theta};
  EXPECT_EQ(tileIndices(c, p, 3, t.data()), c.numTilings);
  return t;
}

// Tiles shared tiling by tiling (tile t of one point against tile t of the other).
int shared(const Tiles& a, const Tiles& b, int n = 10) {
  int s = 0;
  for (int i = 0; i < n; ++i) s += a[static_cast<size_t>(i)] == b[static_cast<size_t>(i)];
  return s;
}

TEST(TileCoding, SameInputSameTiles) { EXPECT_EQ(tilesOf(3.3, 4.7, 1.0), tilesOf(3.3, 4.7, 1.0)); }

TEST(TileCoding, IndicesLieInTheTableAndTilingsDiffer) {
  TileConfig c;
  c.log2Size = 8;
  const Tiles t = tilesOf(1.2, 3.4, 0.5, c);
  for (int i = 0; i < 10; ++i) EXPECT_LT(t[static_cast<size_t>(i)], 256u);
  const Tiles big = tilesOf(1.2, 3.4, 0.5);
  EXPECT_GT(std::count_if(big.begin(), big.begin() + 10, [&](uint32_t v) { return v != big[0]; }),
            7);
}

TEST(TileCoding, NearbyPointsShareTilesFarOnesDoNot) {
  const Tiles a = tilesOf(5.0, 5.0, 0.3);
  EXPECT_GE(shared(a, tilesOf(5.01, 5.01, 0.31)), 8);
  EXPECT_EQ(shared(a, tilesOf(7.0, 5.0, 0.3)), 0);  // 4 tile widths away in x
  EXPECT_EQ(shared(a, tilesOf(5.0, 5.0, 2.0)), 0);  // > 3 tile widths away in theta
}

TEST(TileCoding, HalfATileApartSharesHalfTheTilings) {
  // Each dimension sees all 10 offsets (displacements 1, 3, 7): a shift of 1/2 tile changes
  // exactly the tiles of the 5 tilings whose boundary falls in between.
  EXPECT_EQ(shared(tilesOf(5.01, 5.0, 0.3), tilesOf(5.26, 5.0, 0.3)), 5);
  EXPECT_EQ(shared(tilesOf(5.0, 5.01, 0.3), tilesOf(5.0, 5.26, 0.3)), 5);
}

TEST(TileCoding, ThetaWrapsAround) {
  const double twoPi = 2.0 * std::numbers::pi;
  EXPECT_EQ(tilesOf(1.0, 1.0, 0.4), tilesOf(1.0, 1.0, 0.4 + twoPi));
  EXPECT_EQ(tilesOf(1.0, 1.0, 0.4), tilesOf(1.0, 1.0, 0.4 - twoPi));
  // Just below 2 pi and just above 0 are neighbours.
  EXPECT_GE(shared(tilesOf(1.0, 1.0, twoPi - 0.01), tilesOf(1.0, 1.0, 0.01)), 8);
  TileConfig noWrap;
  noWrap.periods[2] = 0.0;
  EXPECT_EQ(shared(tilesOf(1.0, 1.0, twoPi - 0.01, noWrap), tilesOf(1.0, 1.0, 0.01, noWrap)), 0);
}

TEST(TileCoding, NegativeCoordinatesAreFloored) {
  // -0.01 and +0.01 straddle 0: some tilings put them in different tiles, nearby ones share.
  const int s = shared(tilesOf(-0.01, 1.0, 0.3), tilesOf(0.01, 1.0, 0.3));
  EXPECT_GE(s, 8);
  EXPECT_LT(s, 10);
}

}  // namespace
}  // namespace rl
