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

// The vector tier: a bar of object 1 (columns 4 to 7 in `ink`) whose right
// edge the PNG anti-aliases into column 8 and another rasterizer does not.
struct EdgeCase {
  Pixels png = blank(16, 16), vector = blank(16, 16);
  std::vector<uint32_t> ids = std::vector<uint32_t>(16 * 16, 0);
  EdgeCase(const uint8_t ink[3], const uint8_t edge[3], const uint8_t vector_edge[3]) {
    for (int y = 2; y < 14; ++y) {
      for (int x = 4; x <= 8; ++x) {
        uint8_t* p = &png.rgba[(size_t(y) * 16 + size_t(x)) * 4];
        uint8_t* v = &vector.rgba[(size_t(y) * 16 + size_t(x)) * 4];
        for (int c = 0; c < 3; ++c) {
          p[c] = x < 8 ? ink[c] : edge[c];
          v[c] = x < 8 ? ink[c] : vector_edge[c];
        }
        ids[size_t(y) * 16 + size_t(x)] = 1;
      }
    }
  }
};
constexpr uint8_t kBlack[3] = {0, 0, 0}, kGrey[3] = {128, 128, 128}, kWhite[3] = {255, 255, 255};
constexpr uint8_t kBlue[3] = {0, 0, 255}, kPaleBlue[3] = {128, 128, 255}, kRed[3] = {255, 0, 0};

TEST(CompareVector, AnEdgeAFractionOfAPixelElsewhereIsAShift) {
  const EdgeCase e(kBlack, kGrey, kWhite);
  const Thresholds t = vector_thresholds({});
  // Too sharp for the shift test: no neighbour is within noise_delta.
  EXPECT_EQ(compare(e.vector, e.png, t).real, 12);
  const Comparison c = compare_vector(e.vector, e.png, e.ids, {}, t);
  EXPECT_EQ(c.real, 0);
  EXPECT_EQ(c.shift, 12);
  // The golden's own object map is enough as well.
  EXPECT_EQ(compare_vector(e.vector, e.png, {}, e.ids, t).real, 0);
}

TEST(CompareVector, WithoutAnObjectMapTheEdgeStaysReal) {
  const EdgeCase e(kBlack, kGrey, kWhite);
  EXPECT_EQ(compare_vector(e.vector, e.png, {}, {}, vector_thresholds({})).real, 12);
}

TEST(CompareVector, AnotherColourOnTheEdgeIsReal) {
  // Neither the blue bar nor the paper has red's blue channel of 0.
  const EdgeCase e(kBlue, kPaleBlue, kRed);
  EXPECT_EQ(compare_vector(e.vector, e.png, e.ids, {}, vector_thresholds({})).real, 12);
}

TEST(CompareVector, AChangeInsideAnObjectIsReal) {
  EdgeCase e(kBlack, kGrey, kWhite);
  Pixels vector = e.png;
  set(vector, 10, 8, 0);  // a black dot on the paper, far from any edge
  const Comparison c = compare_vector(vector, e.png, e.ids, e.ids, vector_thresholds({}));
  EXPECT_EQ(c.real, 1);
}

}  // namespace
}  // namespace geofig::golden
