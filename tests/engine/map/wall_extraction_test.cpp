#include "engine/map/wall_extraction.h"

#include <gtest/gtest.h>

namespace engine {
namespace {

BinaryImage blank(int w, int h) {
  BinaryImage im;
  im.width = w;
  im.height = h;
  im.cells.assign(static_cast<size_t>(w * h), 0);
  return im;
}

void fill(BinaryImage& im, int c0, int r0, int c1, int r1) {
  for (int r = r0; r <= r1; ++r)
    for (int c = c0; c <= c1; ++c) im.cells[c + r * im.width] = 1;
}

int countSet(const BinaryImage& im) {
  int n = 0;
  for (uint8_t v : im.cells) n += v ? 1 : 0;
  return n;
}

// Distance from p to the nearest segment.
double nearest(const std::vector<CellSegment>& segs, const Vec2& p) {
  double best = 1e9;
  for (const auto& s : segs) best = std::min(best, distancePointSegment(p, s.first, s.second));
  return best;
}

TEST(WallExtraction, ThinsABarToOneCell) {
  BinaryImage im = blank(30, 9);
  fill(im, 2, 2, 27, 5);  // 4 cells thick
  thinZhangSuen(im);
  for (int c = 6; c <= 23; ++c) {
    int column = 0;
    for (int r = 0; r < 9; ++r) column += im.at(c, r) ? 1 : 0;
    EXPECT_EQ(column, 1) << "column " << c;
  }
}

TEST(WallExtraction, StraightThickWallIsOneSegment) {
  BinaryImage im = blank(60, 8);
  fill(im, 3, 3, 56, 4);  // two cells thick, like an exported wall on a cell boundary
  const std::vector<CellSegment> segs = extractWallSegments(im);
  ASSERT_EQ(segs.size(), 1u);
  // Cell centres 3..56: the ends thinning ate are restored.
  EXPECT_NEAR(std::abs(segs[0].first.x() - segs[0].second.x()), 53.0, 0.5);
  EXPECT_NEAR(segs[0].first.y(), 3.5, 0.51);
  EXPECT_NEAR(segs[0].second.y(), 3.5, 0.51);
}

TEST(WallExtraction, DiagonalStaircaseIsOneSegment) {
  BinaryImage im = blank(50, 50);
  for (int k = 2; k < 47; ++k) im.cells[k + k * 50] = 1;
  const std::vector<CellSegment> segs = extractWallSegments(im);
  ASSERT_EQ(segs.size(), 1u);
  EXPECT_NEAR((segs[0].second - segs[0].first).norm(), 44 * std::sqrt(2.0), 1.5);
}

TEST(WallExtraction, ClosedRectangleGivesFourSides) {
  BinaryImage im = blank(40, 30);
  fill(im, 5, 5, 34, 5);
  fill(im, 5, 24, 34, 24);
  fill(im, 5, 5, 5, 24);
  fill(im, 34, 5, 34, 24);
  const std::vector<CellSegment> segs = extractWallSegments(im);
  EXPECT_EQ(segs.size(), 4u);
  for (int k = 5; k <= 34; ++k) {
    EXPECT_LE(nearest(segs, Vec2(k, 5)), 1.0);
    EXPECT_LE(nearest(segs, Vec2(k, 24)), 1.0);
  }
}

TEST(WallExtraction, TJunctionKeepsTheThroughWallWhole) {
  BinaryImage im = blank(60, 40);
  fill(im, 5, 5, 54, 6);    // long wall, 2 thick
  fill(im, 29, 7, 30, 34);  // stem, 2 thick
  const std::vector<CellSegment> segs = extractWallSegments(im);
  ASSERT_EQ(segs.size(), 2u);
  for (int k = 5; k <= 54; ++k) EXPECT_LE(nearest(segs, Vec2(k, 5.5)), 1.5) << k;
  for (int k = 7; k <= 34; ++k) EXPECT_LE(nearest(segs, Vec2(29.5, k)), 1.5) << k;
}

TEST(WallExtraction, ShortBlobsAndSpursAreDropped) {
  BinaryImage im = blank(40, 20);
  fill(im, 3, 10, 36, 10);   // a wall
  fill(im, 20, 11, 20, 12);  // a 2-cell spur off it
  im.cells[5 + 2 * 40] = 1;  // a speck
  const std::vector<CellSegment> segs = extractWallSegments(im);
  EXPECT_EQ(segs.size(), 1u);
}

TEST(WallExtraction, TraceSplitsAtJunctions) {
  BinaryImage im = blank(21, 21);
  fill(im, 2, 10, 18, 10);
  fill(im, 10, 2, 10, 18);
  const std::vector<std::vector<int>> lines = traceSkeleton(im);
  EXPECT_EQ(lines.size(), 4u);  // a plus sign: four arms from the centre
  int cells = 0;
  for (const auto& l : lines) cells += static_cast<int>(l.size());
  EXPECT_EQ(cells, countSet(im) + 3);  // the centre appears in all four arms
}

TEST(WallExtraction, DouglasPeucker) {
  const std::vector<Vec2> pts = {Vec2(0, 0), Vec2(1, 0.1), Vec2(2, -0.1),
                                 Vec2(3, 5), Vec2(4, 6),   Vec2(5, 7)};
  EXPECT_EQ(simplifyPolyline(pts, 0.5), (std::vector<size_t>{0, 2, 3, 5}));
  EXPECT_EQ(simplifyPolyline(pts, 100.0), (std::vector<size_t>{0, 5}));
  EXPECT_EQ(simplifyPolyline({Vec2(0, 0)}, 1.0), (std::vector<size_t>{0}));
}

TEST(WallExtraction, EmptyImage) {
  EXPECT_TRUE(extractWallSegments(blank(10, 10)).empty());
  EXPECT_TRUE(extractWallSegments(blank(0, 0)).empty());
}

}  // namespace
}  // namespace engine
