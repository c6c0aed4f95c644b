// The ink's stages (render/ink_stages.h), without GL: which primitives go
// through the scratch target to composite once, which items share a stage,
// and that ink which overlaps keeps its painter's order.
#include <gtest/gtest.h>

#include "render/ink_stages.h"

namespace geofig::render {
namespace {

constexpr draw::Rgba kInk{0, 0, 0, 1};

// `quads` quads of one item over `box`, its vertices after those of `before`.
struct Ink {
  std::vector<InkVertex> vertices;
  std::vector<InkPrimitive> prims;
  void add(int item, int quads, const PixelRect& box, const draw::Rgba& color = kInk) {
    const size_t begin = vertices.size();
    for (int i = 0; i < 6 * quads; ++i) {
      InkVertex v{};
      v.style[3] = float(prims.size());  // which primitive, to follow it through the schedule
      vertices.push_back(v);
    }
    prims.push_back({begin, vertices.size(), item, color, box, std::vector<PixelRect>(size_t(quads), box)});
  }
  // A primitive of one quad per box: a long path whose box holds far more than its quads.
  void add_path(int item, const std::vector<PixelRect>& quad_boxes) {
    PixelRect box;
    for (const PixelRect& q : quad_boxes) box.add(q);
    add(item, int(quad_boxes.size()), box);
    prims.back().quad_boxes = quad_boxes;
  }
};

// Of each stage: whether it composites once, and its primitives in order.
std::vector<std::pair<bool, std::vector<int>>> stages(const Ink& ink) {
  const InkSchedule s = schedule_ink(ink.vertices, ink.prims);
  EXPECT_EQ(s.vertices.size(), ink.vertices.size());
  std::vector<std::pair<bool, std::vector<int>>> out;
  for (const InkStage& st : s.stages) {
    std::vector<int> prims;
    for (size_t i = st.begin; i < st.end; i += 6) {
      const int p = int(s.vertices[i].style[3]);
      if (prims.empty() || prims.back() != p) prims.push_back(p);
    }
    out.push_back({st.one_coverage, prims});
  }
  return out;
}

using Stages = std::vector<std::pair<bool, std::vector<int>>>;

TEST(InkStages, InkOfOneQuadEachIsDrawnDirectlyInItsOrderOverlapOrNot) {
  Ink ink;
  ink.add(1, 1, {0, 0, 10, 10});
  ink.add(2, 1, {5, 5, 15, 15});
  ink.add(0, 1, {100, 0, 110, 10});
  EXPECT_EQ(stages(ink), (Stages{{false, {0, 1, 2}}}));
}

TEST(InkStages, ItemsOfSeveralQuadsApartShareOneCoverageStage) {
  Ink ink;
  ink.add(1, 2, {0, 0, 10, 10});    // an arrow: shaft and head
  ink.add(2, 5, {20, 0, 30, 10});   // a path of five segments
  const InkSchedule s = schedule_ink(ink.vertices, ink.prims);
  ASSERT_EQ(s.stages.size(), 1u);
  EXPECT_TRUE(s.stages[0].one_coverage);
  EXPECT_EQ(s.stages[0].boxes.size(), 2u) << "each item's box, cleared and composited";
}

TEST(InkStages, ItemsThatMeetAreTwoStagesInTheirOrder) {
  Ink ink;
  ink.add(1, 2, {0, 0, 10, 10});
  ink.add(2, 2, {5, 5, 15, 15});
  EXPECT_EQ(stages(ink), (Stages{{true, {0}}, {true, {1}}}));
}

TEST(InkStages, DirectInkOverAnItemComesAfterItAndInkApartDoesNotWait) {
  Ink ink;
  ink.add(1, 1, {50, 50, 60, 60});  // a dot apart from everything
  ink.add(2, 3, {0, 0, 10, 10});    // a path
  ink.add(3, 1, {5, 5, 8, 8});      // a dot on the path, nearer
  ink.add(4, 1, {80, 80, 90, 90});  // another dot apart
  EXPECT_EQ(stages(ink), (Stages{{false, {0, 3}}, {true, {1}}, {false, {2}}}));
}

TEST(InkStages, AnItemsPiecesJoinOnlyPastInkTheyDoNotMeet) {
  Ink ink;
  ink.add(1, 1, {0, 0, 10, 10});    // a mesh outline's segment
  ink.add(2, 1, {20, 0, 30, 10});   // another item's line
  ink.add(1, 1, {5, 0, 15, 10});    // the outline's next segment, apart from the line: joins the first
  ink.add(1, 1, {18, 0, 25, 10});   // and one that meets the line: stays after it, drawn directly
  EXPECT_EQ(stages(ink), (Stages{{true, {0, 2}}, {false, {1, 3}}}));
}

TEST(InkStages, AHeadJoinsItsCurvePastInkInsideTheCurvesBoxThatNoneOfItsQuadsMeets) {
  Ink ink;
  ink.add_path(1, {{0, 0, 10, 10}, {90, 90, 100, 100}});  // a curve's first and last segments
  ink.add(2, 1, {40, 40, 50, 50});                          // within the curve's box, on none of its quads
  ink.add(1, 1, {95, 95, 105, 105});                        // the curve's head
  EXPECT_EQ(stages(ink), (Stages{{true, {0, 2}}, {false, {1}}}));
}

TEST(InkStages, PiecesOfOneItemInAnotherColourAreAnotherCoverage) {
  Ink ink;
  ink.add(1, 1, {0, 0, 10, 10});
  ink.add(1, 1, {5, 0, 15, 10}, {1, 0, 0, 1});
  EXPECT_EQ(stages(ink), (Stages{{false, {0, 1}}}));
}

}  // namespace
}  // namespace geofig::render
