// The measuring items (box, angle, dimension) and heads along lines: the marks
// they make against a hand computation, the numbers they show, and the bad
// input they refuse, each with its message and the file:line:col it names.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "scene/loader.h"
#include "scene_refusal.h"

namespace geofig::scene {
namespace {

const std::string kFile = std::string(GEOFIG_BINARY_DIR) + "/test-output/measures.yaml";

PanelSpec panel(const std::string& draw) { return load_scene_text("draw:\n" + draw, kFile).panels.at(0); }

std::string refusal(const std::string& draw) { return test::refusal("draw:\n" + draw, kFile); }

TEST(BoxItem, SixFacesTwelveEdgesAndItsVolume) {
  const PanelSpec p = panel("  - box: {origin: [1, 0, 0], span: [[2, 0, 0], [0, 1, 0], [0.5, 0, 3]]}\n"
                            "    label: V\n    value: .2f\n    opacity: 1\n");
  ASSERT_EQ(p.surfaces.size(), 6u);
  ASSERT_EQ(p.lines.size(), 12u);
  double area = 0;
  for (const SurfaceMark& m : p.surfaces) {
    EXPECT_EQ(m.color.a, 1.0f);
    area += m.u.cross(m.v).norm();
  }
  // Two faces each of |b x c| = |(3, 0, -0.5)|, |c x a| = 6 and |a x b| = 2.
  EXPECT_NEAR(area, 2 * (std::hypot(3.0, 0.5) + 6.0 + 2.0), 1e-12);
  for (const LineMark& l : p.lines) {
    EXPECT_TRUE(l.hidden_behind_translucent) << "the back edges dashed behind translucent faces too";
    EXPECT_TRUE(l.dash.empty()) << "edges are solid where seen";
    EXPECT_FALSE(l.label);
  }
  ASSERT_EQ(p.texts.size(), 1u);
  EXPECT_EQ(p.texts[0].label.text, "V = 6.00");  // det [a b c] = 2 * 1 * 3
  EXPECT_LT((p.texts[0].at - Vec3(3.5, 1, 3)).norm(), 1e-15) << "at the far corner o + a + b + c";
}

TEST(BoxItem, LeftHandedSpanShowsANegativeDeterminant) {
  const PanelSpec p = panel("  - box: {span: [[0, 1, 0], [1, 0, 0], [0, 0, 1]]}\n    value: true\n");
  ASSERT_EQ(p.texts.size(), 1u);
  EXPECT_EQ(p.texts[0].label.text, "-1");
  EXPECT_NEAR(p.surfaces[0].color.a, 0.3, 1e-6) << "translucent unless told";
}

TEST(BoxItem, RefusesAFlatOrDegenerateBox) {
  EXPECT_EQ(refusal("  - box: {span: [[1, 0, 0], [0, 1, 0], [1, 1, 0]]}\n"),
            kFile + ":2:17: error: the box is flat: its spanning vectors are dependent (det [a b c] = 0)");
  EXPECT_EQ(refusal("  - box: {span: [[1, 0, 0], [0, 0, 0], [0, 0, 1]]}\n"),
            kFile + ":2:29: error: a spanning vector of the box is the zero vector");
  EXPECT_EQ(refusal("  - box: {span: [[1, 0, 0], [0, 1, 0]]}\n"),
            kFile + ":2:17: error: a box is spanned by three vectors: span: [a, b, c]");
  EXPECT_EQ(refusal("  - box: {span: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]}\n    value: .2z\n"),
            kFile + ":3:12: error: unknown number format '.2z' (.2f, .3g, .1e or d)");
}

TEST(AngleItem, ArcInThePlaneOfTheVectorsWithItsValue) {
  const PanelSpec p = panel("  - angle: {between: [[2, 0, 0], [1, 1, 0]], radius: 0.5}\n"
                            "    at: [0, 0, 1]\n    label: '\\theta'\n    value: .1f\n");
  ASSERT_EQ(p.lines.size(), 1u);
  ASSERT_TRUE(p.lines[0].arc);
  const geometry::CircleArc& a = p.lines[0].arc->arc;
  EXPECT_NEAR(a.angle, std::numbers::pi / 4, 1e-15);
  EXPECT_NEAR(a.radius, 0.5, 0);
  EXPECT_LT((a.axis - Vec3::UnitZ()).norm(), 1e-15);
  EXPECT_LT((a.center - Vec3(0, 0, 1)).norm(), 1e-15);
  EXPECT_LT((a.from - Vec3::UnitX()).norm(), 1e-15);
  EXPECT_FALSE(p.lines[0].head) << "an angle mark has no head";
  ASSERT_EQ(p.texts.size(), 1u);
  EXPECT_EQ(p.texts[0].label.text, "\\theta = 45.0^\\circ");
}

TEST(AngleItem, NinetyDegreesIsTheRightAngleSquare) {
  const PanelSpec p = panel("  - angle: {between: [[1, 0, 0], [0, 0, 3]], radius: 1}\n    value: d\n");
  ASSERT_EQ(p.lines.size(), 1u);
  EXPECT_FALSE(p.lines[0].arc);
  ASSERT_EQ(p.lines[0].points.size(), 3u);
  EXPECT_LT((p.lines[0].points[1] - Vec3(0.7, 0, 0.7)).norm(), 1e-15);
  EXPECT_EQ(p.texts.at(0).label.text, "90^\\circ");
}

TEST(AngleItem, BetweenPlanesAndBetweenALineAndAPlane) {
  // The planes z = 0 and x = z (normals ez and (-1, 0, 1)): 45 degrees about their common line, the y axis;
  // the angle is the normals', so the other normal (1, 0, -1) gives its supplement.
  PanelSpec p = panel("  - angle: {planes: [[0, 0, 1], [-1, 0, 1]]}\n    value: .3f\n");
  EXPECT_NEAR(p.lines.at(0).arc->arc.angle, std::numbers::pi / 4, 1e-15);
  EXPECT_NEAR(std::abs(p.lines[0].arc->arc.axis.y()), 1, 1e-15);
  EXPECT_EQ(p.texts.at(0).label.text, "45.000^\\circ");
  p = panel("  - angle: {planes: [[0, 0, 1], [1, 0, -1]]}\n    value: .3f\n");
  EXPECT_EQ(p.texts.at(0).label.text, "135.000^\\circ");
  // A line of direction (1, 0, 1) against z = 0: 45 degrees, from its projection ex up to it.
  p = panel("  - angle: {line_plane: [[1, 0, 1], [0, 0, 5]], radius: 1}\n    value: true\n");
  const geometry::CircleArc& a = p.lines.at(0).arc->arc;
  EXPECT_NEAR(a.angle, std::numbers::pi / 4, 1e-15);
  EXPECT_LT((a.from - Vec3::UnitX()).norm(), 1e-15);
  EXPECT_EQ(p.texts.at(0).label.text, "45^\\circ");
  // Near 0 the angle keeps its digits (atan2 of the cross and dot products, not acos).
  p = panel("  - angle: {between: [[1, 0, 0], [1, 1e-7, 0]]}\n");
  EXPECT_NEAR(p.lines.at(0).arc->arc.angle, std::atan(1e-7), 1e-22);
}

TEST(AngleItem, RefusesWhatMakesNoAngle) {
  EXPECT_EQ(refusal("  - angle: {between: [[1, 0, 0], [0, 0, 0]]}\n"),
            kFile + ":2:34: error: the second vector is the zero vector");
  EXPECT_EQ(refusal("  - angle: {between: [[1, 0, 0], [2, 0, 0]]}\n"),
            kFile + ":2:22: error: the vectors are parallel: the angle is 0, there is no arc to draw");
  EXPECT_EQ(refusal("  - angle: {between: [[1, 0, 0], [-2, 0, 0]]}\n"),
            kFile + ":2:22: error: the vectors are opposite: the angle is 180 degrees and its plane is not determined");
  EXPECT_EQ(refusal("  - angle: {planes: [[0, 0, 1], [0, 0, -2]]}\n"),
            kFile + ":2:21: error: the planes are parallel (their normals are): they make no angle");
  EXPECT_EQ(refusal("  - angle: {line_plane: [[0, 0, 1], [0, 0, 2]]}\n").rfind(
                kFile + ":2:25: error: the line is perpendicular to the plane", 0),
            0u);
  EXPECT_EQ(refusal("  - angle: {between: [[1, 0, 0], [0, 1, 0]], planes: [[1, 0, 0], [0, 1, 0]]}\n").rfind(
                kFile + ":2:54: error: an angle is between two vectors, two planes or a line and a plane", 0),
            0u);
  EXPECT_EQ(refusal("  - angle: {between: [[1, 0, 0], [0, 1, 0]], radius: 0}\n"),
            kFile + ":2:54: error: the radius of an angle mark is a positive length");
}

TEST(DimensionItem, OffsetLineExtensionLinesTicksAndTheDistance) {
  const PanelSpec p = panel("  - dimension: {from: [0, 0, 0], to: [3, 4, 0], offset: [0, 0, 1]}\n");
  // Two extension lines, the dimension line, two ticks.
  ASSERT_EQ(p.lines.size(), 5u);
  EXPECT_LT((p.lines[0].points[0] - Vec3(0, 0, 0)).norm(), 1e-15);
  EXPECT_GT(p.lines[0].points[1].z(), 1.0) << "past the dimension line";
  EXPECT_LT((p.lines[2].points[0] - Vec3(0, 0, 1)).norm(), 1e-15);
  EXPECT_LT((p.lines[2].points[1] - Vec3(3, 4, 1)).norm(), 1e-15);
  ASSERT_EQ(p.texts.size(), 1u);
  EXPECT_EQ(p.texts[0].label.text, "5");
  EXPECT_LT((p.texts[0].at - Vec3(1.5, 2, 1)).norm(), 1e-15);
}

TEST(DimensionItem, ArrowsAFormatAndTheOffsetsPartAcross) {
  // The offset's part along the line is dropped: the dimension line stays beside the points.
  const PanelSpec p = panel("  - dimension: {from: [0, 0, 0], to: [1, 1, 1], offset: [1, 1, -1], ends: arrows}\n"
                            "    label: d\n    value: .4f\n");
  ASSERT_EQ(p.arrows.size(), 2u);
  const Vec3 off = p.arrows[0].to - Vec3(0, 0, 0);
  EXPECT_NEAR(off.dot(Vec3(1, 1, 1)), 0, 1e-15);
  EXPECT_LT((p.arrows[1].to - p.arrows[0].to - Vec3(1, 1, 1)).norm(), 1e-15);
  EXPECT_EQ(p.texts.at(0).label.text, "d = 1.7321");
  EXPECT_TRUE(panel("  - dimension: {from: [0, 0, 0], to: [1, 0, 0]}\n    value: false\n").texts.empty());
}

TEST(DimensionItem, RefusesCoincidentPointsAndAnOffsetAlongTheLine) {
  EXPECT_EQ(refusal("  - dimension: {from: [1, 2, 3], to: [1, 2, 3]}\n"),
            kFile + ":2:16: error: the two points coincide: there is no distance to dimension");
  EXPECT_EQ(refusal("  - dimension: {from: [0, 0, 0], to: [1, 0, 0], offset: [2, 0, 0]}\n").rfind(
                kFile + ":2:57: error: the offset is along the measured line", 0),
            0u);
  EXPECT_EQ(refusal("  - dimension: {from: [0, 0, 0], to: [1, 0, 0], ends: dots}\n"),
            kFile + ":2:55: error: the ends of a dimension line are ticks or arrows");
}

TEST(Heads, AtFractionsOfSegmentsPolylinesArcsAndCurves) {
  PanelSpec p = panel("  - segment: [[0, 0, 0], [1, 0, 0]]\n    heads: [0.5]\n");
  EXPECT_EQ(p.lines.at(0).heads, std::vector<double>{0.5});
  EXPECT_FALSE(p.lines[0].head);
  p = panel("  - polyline: [[0, 0, 0], [1, 0, 0], [1, 1, 0]]\n    heads: [0.25, 1]\n");
  EXPECT_EQ(p.lines.at(0).heads, std::vector<double>{0.25});
  EXPECT_TRUE(p.lines[0].head) << "1 is the end";
  p = panel("  - arc: {axis: ez, from: ex, angle: pi}\n    arrow: false\n    heads: [0.5]\n");
  EXPECT_EQ(p.lines.at(0).heads, std::vector<double>{0.5});
  // A curve broken at a jump: a fraction of the whole, on the piece it falls in.
  p = panel("  - curve: {point: '[t - 2 * floor(t / 2), 0, 0]', over: {t: [0, 3.999]}, samples: 4000}\n"
            "    jump: 1\n    heads: [0.75]\n");
  ASSERT_EQ(p.lines.size(), 2u);
  EXPECT_TRUE(p.lines[0].heads.empty());
  ASSERT_EQ(p.lines[1].heads.size(), 1u);
  EXPECT_NEAR(p.lines[1].heads[0], 0.5, 1e-3);
}

TEST(Heads, RefusesFractionsOutsideTheLine) {
  EXPECT_EQ(refusal("  - segment: [[0, 0, 0], [1, 0, 0]]\n    heads: [0]\n"),
            kFile + ":3:13: error: a head stands at a fraction of the line's length above 0 and at most 1 (the end)");
  EXPECT_EQ(refusal("  - segment: [[0, 0, 0], [1, 0, 0]]\n    heads: 0.5\n"),
            kFile + ":3:12: error: heads is a list of fractions of the line's length, [0.5] for one halfway");
  EXPECT_EQ(refusal("  - segment: [[0, 0, 0], [0, 0, 0]]\n    heads: [0.5]\n"),
            kFile + ":3:13: error: the line has no length to put a head on");
}

}  // namespace
}  // namespace geofig::scene
