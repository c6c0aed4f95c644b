// Per-object findings: which object a changed pixel is blamed on, and the
// order they are reported in.
#include <gtest/gtest.h>

#include "golden/objects.h"

namespace geofig::golden {
namespace {

// An image of `n` pixels in which object `id` covers `count` pixels from
// `from`, and the pixels `changed` of them are classed `k`.
struct Scene {
  explicit Scene(size_t n) : ids(n, 0) { c.classes.assign(n, PixelClass::same); }
  void cover(uint32_t id, size_t from, size_t count, size_t changed, PixelClass k) {
    for (size_t i = from; i < from + count; ++i) ids[i] = id;
    for (size_t i = from; i < from + changed; ++i) c.classes[i] = k;
  }
  std::vector<uint32_t> ids;
  Comparison c;
};

// Ten objects moved a little (a view re-framed), one a lot: the one the edit
// was about comes first, whatever its id; the unchanged come last.
TEST(Objects, FindingsComeLargestFirst) {
  Scene s(1000);
  std::map<int, std::string> names;
  for (uint32_t id = 1; id <= 10; ++id) {
    names[int(id)] = "arrow #" + std::to_string(id);
    s.cover(id, 40 * id, 40, id == 7 ? 30 : 2 * id, PixelClass::shift);
  }
  names[11] = "point #1";
  s.cover(11, 600, 40, 0, PixelClass::shift);
  names[12] = "label x";
  s.cover(12, 700, 100, 9, PixelClass::real);
  const auto found = find_objects(s.c, s.ids, names, s.ids, names);
  ASSERT_EQ(found.size(), 12u);
  EXPECT_EQ(found[0].name, "arrow #7");
  for (size_t i = 1; i < found.size(); ++i) {
    const bool before = found[i - 1].verdict != Verdict::unchanged, now = found[i].verdict != Verdict::unchanged;
    EXPECT_TRUE(before >= now) << "a passing object before a failing one: " << found[i].name;
    if (before == now) {
      EXPECT_GE(found[i - 1].size(), found[i].size()) << found[i].name;
    }
  }
  EXPECT_EQ(found.back().name, "point #1");
  EXPECT_EQ(found.back().verdict, Verdict::unchanged);
}

// A missing object is as large as it was in the golden, a new one as it is now.
TEST(Objects, AMissingOrNewObjectIsAsLargeAsItsCoverage) {
  Scene actual(100), expected(100);
  expected.cover(1, 0, 20, 0, PixelClass::same);
  actual.cover(2, 50, 5, 0, PixelClass::same);
  Comparison c;
  c.classes.assign(100, PixelClass::same);
  for (size_t i = 0; i < 20; ++i) c.classes[i] = PixelClass::real;
  for (size_t i = 50; i < 55; ++i) c.classes[i] = PixelClass::real;
  const auto found = find_objects(c, actual.ids, {{2, "point #1"}}, expected.ids, {{1, "segment #1"}});
  ASSERT_EQ(found.size(), 2u);
  EXPECT_EQ(found[0].name, "segment #1");
  EXPECT_EQ(found[0].verdict, Verdict::missing);
  EXPECT_EQ(found[0].size(), 20);
  EXPECT_EQ(found[1].verdict, Verdict::added);
  EXPECT_EQ(found[1].size(), 5);
}

// An edit that re-frames the view: squares 1 to 4 are where the view, 10 %
// larger and shifted, puts them; square 5, the edit, is elsewhere; square 6
// did not change. Squares 1 to 4 are one finding, after the edit.
TEST(Objects, ObjectsMovedWithTheViewAreOneFinding) {
  constexpr int kW = 200, kH = 200;
  std::vector<uint32_t> golden(kW * kH, 0), render(kW * kH, 0);
  const auto square = [](std::vector<uint32_t>& ids, uint32_t id, int x, int y) {
    for (int v = y; v < y + 6; ++v) {
      for (int u = x; u < x + 6; ++u) ids[size_t(v) * kW + size_t(u)] = id;
    }
  };
  const int at[4][2] = {{20, 20}, {120, 30}, {40, 140}, {150, 150}};
  for (uint32_t id = 1; id <= 4; ++id) {
    square(golden, id, at[id - 1][0], at[id - 1][1]);
    square(render, id, int(1.1 * at[id - 1][0]) + 5, int(1.1 * at[id - 1][1]) + 3);
  }
  square(golden, 5, 90, 90);
  square(render, 5, 60, 100);
  square(golden, 6, 5, 180);
  square(render, 6, 5, 180);
  Comparison c;
  c.width = kW;
  c.classes.assign(size_t(kW) * kH, PixelClass::same);
  for (size_t i = 0; i < c.classes.size(); ++i) {
    if (golden[i] != render[i]) c.classes[i] = PixelClass::real;
  }
  std::map<int, std::string> names;
  for (int id = 1; id <= 6; ++id) names[id] = "point #" + std::to_string(id) + " (point at x.yaml:" + std::to_string(id) + ":5)";
  const auto found = find_objects(c, render, names, golden, names);
  const std::vector<std::string> s = finding_sentences(found);
  ASSERT_EQ(s.size(), 2u) << ::testing::PrintToString(s);
  EXPECT_EQ(s[0].rfind("point #5 (", 0), 0u) << s[0];
  EXPECT_EQ(s[1].rfind("the view changed: 4 objects moved with it (point #", 0), 0u) << s[1];
  // Without the view moving, each change is its own finding.
  std::vector<uint32_t> edited = golden;
  for (uint32_t& id : edited) id = id == 5 ? 0 : id;
  square(edited, 5, 60, 100);
  Comparison d = c;
  for (size_t i = 0; i < d.classes.size(); ++i) d.classes[i] = golden[i] != edited[i] ? PixelClass::real : PixelClass::same;
  const std::vector<std::string> one = finding_sentences(find_objects(d, edited, names, golden, names));
  ASSERT_EQ(one.size(), 1u) << ::testing::PrintToString(one);
  EXPECT_EQ(one[0].rfind("point #5 (", 0), 0u) << one[0];
}

}  // namespace
}  // namespace geofig::golden
