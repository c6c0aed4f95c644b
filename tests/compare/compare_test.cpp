// The tiers of the golden comparison.
#include <gtest/gtest.h>

#include "golden/compare.h"

namespace geofig::golden {
namespace {

Pixels blank(int w, int h) {
  Pixels p;
  p.width = w;
  p.height = h;
  p.rgba.assign(size_t(w) * size_t(h) * 4, 255);
  return p;
}
void set(Pixels& p, int x, int y, uint8_t v) {
  uint8_t* q = &p.rgba[(size_t(y) * size_t(p.width) + size_t(x)) * 4];
  q[0] = q[1] = q[2] = v;
}

TEST(Compare, IdenticalIsSame) {
  const Pixels a = blank(8, 8);
  const Comparison c = compare(a, a);
  EXPECT_EQ(c.noise + c.shift + c.real, 0);
  EXPECT_EQ(digest(a), digest(a));
}

TEST(Compare, SmallDeltasAreNoise) {
  Pixels a = blank(8, 8), b = blank(8, 8);
  set(b, 3, 3, 253);
  const Comparison c = compare(a, b);
  EXPECT_EQ(c.noise, 1);
  EXPECT_EQ(c.real, 0);
  EXPECT_NE(digest(a), digest(b));
}

TEST(Compare, OnePixelMoveIsShift) {
  Pixels a = blank(16, 16), b = blank(16, 16);
  for (int y = 2; y < 14; ++y) {
    set(a, 5, y, 0);
    set(b, 6, y, 0);
  }
  const Comparison c = compare(a, b);
  EXPECT_EQ(c.real, 0);
  EXPECT_GT(c.shift, 0);
}

TEST(Compare, VanishedLineIsReal) {
  Pixels a = blank(16, 16), b = blank(16, 16);
  for (int y = 2; y < 14; ++y) set(b, 6, y, 0);
  const Comparison c = compare(a, b);
  EXPECT_EQ(c.real, 12);
  EXPECT_FALSE(c.passes(Thresholds{}, 256));
}

TEST(Compare, SizeMismatchFails) {
  const Comparison c = compare(blank(4, 4), blank(4, 5));
  EXPECT_FALSE(c.size_matches);
  EXPECT_FALSE(c.passes(Thresholds{}, 16));
}

}  // namespace
}  // namespace geofig::golden
