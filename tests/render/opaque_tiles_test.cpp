#include "render/opaque_tiles.h"

#include <gtest/gtest.h>

#include <vector>

namespace geofig::render {
namespace {

constexpr int T = OpaqueTiles::kTile;

int area(const std::vector<PixelRect>& rs) {
  int a = 0;
  for (const PixelRect& r : rs) a += (r.x1 - r.x0) * (r.y1 - r.y0);
  return a;
}

bool covered(const std::vector<PixelRect>& rs, int x, int y) {
  int n = 0;
  for (const PixelRect& r : rs) n += x >= r.x0 && x < r.x1 && y >= r.y0 && y < r.y1;
  return n == 1;  // in exactly one: the rectangles do not overlap
}

TEST(OpaqueTiles, NothingMarkedGivesNoRectangle) {
  EXPECT_TRUE(OpaqueTiles(draw::Viewport{0, 0, 640, 480}).rectangles().empty());
}

// A thin diagonal (a cone arrow across the figure) covers a band of tiles, far
// less than its bounding rectangle, and every pixel it touches is in exactly
// one rectangle.
TEST(OpaqueTiles, ADiagonalKeepsItsBandOfTilesOnly) {
  const draw::Viewport vp{0, 0, 1600, 1200};
  OpaqueTiles tiles(vp);
  std::vector<PixelRect> marks;
  for (int i = 0; i < 100; ++i) marks.push_back(PixelRect{10 + 15 * i, 10 + 11 * i, 26 + 15 * i, 24 + 11 * i});
  for (const PixelRect& m : marks) tiles.add(m);
  const std::vector<PixelRect> rs = tiles.rectangles();
  for (const PixelRect& m : marks) {
    for (int y = m.y0; y < m.y1; ++y) {
      for (int x = m.x0; x < m.x1; ++x) ASSERT_TRUE(covered(rs, x, y)) << x << ", " << y;
    }
  }
  EXPECT_LT(area(rs), 1500 * 1100 / 10);
}

// Tiles that span the same columns row after row are one rectangle; a tile at
// the viewport's edge is cut at it.
TEST(OpaqueTiles, RowsOfTheSameColumnsJoinAndEdgesAreCut) {
  const draw::Viewport vp{100, 50, 3 * T + 5, 4 * T};
  OpaqueTiles tiles(vp);
  tiles.add(PixelRect{100 + T + 1, 50 + 1, 100 + 3 * T + 2, 50 + 3 * T - 1});  // columns 1..3, rows 0..2
  const std::vector<PixelRect> rs = tiles.rectangles();
  ASSERT_EQ(rs.size(), 1u);
  EXPECT_EQ(rs[0].x0, 100 + T);
  EXPECT_EQ(rs[0].x1, 100 + 3 * T + 5);  // the last column is cut at the viewport
  EXPECT_EQ(rs[0].y0, 50);
  EXPECT_EQ(rs[0].y1, 50 + 3 * T);
}

TEST(OpaqueTiles, MarksOutsideTheViewportAreIgnored) {
  OpaqueTiles tiles(draw::Viewport{0, 0, 100, 100});
  tiles.add(PixelRect{-50, -50, -1, -1});
  tiles.add(PixelRect{200, 0, 300, 50});
  EXPECT_TRUE(tiles.rectangles().empty());
}

}  // namespace
}  // namespace geofig::render
