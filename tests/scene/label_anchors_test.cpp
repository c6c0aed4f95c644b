// Where every kind's label stands (`label_at`), and the label options an item
// cannot use refused where they are written instead of dropped.
#include <gtest/gtest.h>

#include <cmath>

#include "figure/figure_drawlist.h"
#include "figure/theme.h"
#include "scene/loader.h"
#include "scene_refusal.h"

namespace geofig::scene {
namespace {

const std::string kFile = std::string(GEOFIG_BINARY_DIR) + "/test-output/anchors.yaml";

std::string refusal(const std::string& text) { return test::refusal(text, kFile); }

// The world anchor of the one label of a one-item scene, through the DrawList.
Vec3 anchor_of(const std::string& item) {
  const Figure f = load_scene_text("draw:\n  - " + item + "\n", kFile);
  static const typeset::Typesetter t;
  const draw::DrawList list = figure::figure_to_drawlist(f, t);
  const auto& labels = list.panels.at(0).labels;
  EXPECT_EQ(labels.size(), 1u) << item;
  return labels.empty() ? Vec3(Vec3::Constant(NAN)) : labels[0].anchor;
}

void expect_at(const std::string& item, const Vec3& expected) {
  const Vec3 a = anchor_of(item);
  EXPECT_TRUE(a.isApprox(expected, 1e-9) || (a - expected).norm() < 1e-9) << item << "\n  at " << a.transpose()
                                                                             << "\n  expected " << expected.transpose();
}

TEST(LabelAnchors, ArrowAtTipStartMiddleOrAFraction) {
  expect_at("{arrow: {from: [0, 0, 0], to: [2, 0, 0]}, label: a}", Vec3(2, 0, 0));
  expect_at("{arrow: {from: [0, 0, 0], to: [2, 0, 0]}, label: a, label_at: start}", Vec3(0, 0, 0));
  expect_at("{arrow: {from: [0, 0, 0], to: [2, 0, 0]}, label: a, label_at: middle}", Vec3(1, 0, 0));
  expect_at("{vector: [0, 4, 0], label: a, label_at: 0.25}", Vec3(0, 1, 0));
  expect_at("{ruler: {from: [0, 0, 0], to: [0, 0, 2]}, label: a, label_at: 0.75}", Vec3(0, 0, 1.5));
}

TEST(LabelAnchors, SegmentAndPolylineByLength) {
  expect_at("{segment: [[0, 0, 0], [4, 0, 0]], label: s}", Vec3(2, 0, 0));
  expect_at("{segment: [[0, 0, 0], [4, 0, 0]], label: s, label_at: end}", Vec3(4, 0, 0));
  expect_at("{segment: [[0, 0, 0], [4, 0, 0]], label: s, label_at: 0.25}", Vec3(1, 0, 0));
  // An L of lengths 1 and 3: a half of its length is 1 up its second leg.
  expect_at("{polyline: [[0, 0, 0], [1, 0, 0], [1, 3, 0]], label: p, label_at: 0.5}", Vec3(1, 1, 0));
  // Closed, its length goes back to the start: the square's half is the far corner.
  expect_at("{polyline: [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]], closed: true, label: p, label_at: 0.5}",
            Vec3(1, 1, 0));
}

TEST(LabelAnchors, LineByItsOwnParameter) {
  expect_at("{line: {through: [1, 0, 0], direction: [0, 2, 0]}, label: l}", Vec3(1, 0, 0));
  expect_at("{line: {through: [1, 0, 0], direction: [0, 2, 0]}, label: l, label_at: end}", Vec3(1, 4, 0));
  expect_at("{line: {through: [1, 0, 0], direction: [0, 2, 0]}, label: l, label_at: -1.5}", Vec3(1, -3, 0));
}

TEST(LabelAnchors, CurveByItsVariableAndArcByItsAngle) {
  expect_at("{curve: {point: '[t, t*t, 0]', over: {t: [0, 2]}}, label: c, label_at: 1.5}", Vec3(1.5, 2.25, 0));
  expect_at("{curve: {point: '[t, 0, 0]', over: {t: [0, 2]}, samples: 8}, label: c, label_at: start}", Vec3(0, 0, 0));
  // Broken where it jumps, its label still stands, at the same place.
  expect_at("{curve: {point: '[t, if(t > 1, 5, 0), 0]', over: {t: [0, 2]}, samples: 8}, jump: 1, label: c, label_at: 0.5}",
            Vec3(0.5, 0, 0));
  expect_at("{arc: {axis: ez, from: ex, angle: 90 deg}, label: a, label_at: end}", Vec3(0, 1, 0));
  expect_at("{arc: {axis: ez, from: ex, angle: 90 deg}, label: a, label_at: 0.5}",
            Vec3(std::sqrt(0.5), std::sqrt(0.5), 0));
}

TEST(LabelAnchors, PlaneAndDiscAtTheCentreOrACorner) {
  expect_at("{plane: {span: [[2, 0, 0], [0, 2, 0]]}, label: '\\pi'}", Vec3(1, 1, 0));
  expect_at("{plane: {span: [[2, 0, 0], [0, 2, 0]]}, centered: true, label: '\\pi', label_at: [1, 1]}", Vec3(1, 1, 0));
  expect_at("{parallelogram: {span: [[2, 0, 0], [0, 2, 0]]}, label: P, label_at: [1, 0]}", Vec3(2, 0, 0));
  expect_at("{disc: {center: [0, 0, 1], radius: 0.5}, label: D}", Vec3(0, 0, 1));
  // On its rim, towards a direction: its part in the disc's plane, scaled to the radius.
  expect_at("{disc: {center: [0, 0, 1], radius: 0.5}, label: D, label_at: [3, 0, 7]}", Vec3(0.5, 0, 1));
  expect_at("{disc: {center: [1, 0, 0], normal: ex, radius: 2}, label: D, label_at: [0, 1, 1]}",
            Vec3(1, std::sqrt(2.0), std::sqrt(2.0)));
  expect_at("{disc: {radius: 1}, label: D, label_at: center}", Vec3(0, 0, 0));
}

// The one label of a one-item scene and the item's first surface, through the DrawList.
draw::DrawList list_of(const std::string& item) {
  static const typeset::Typesetter t;
  return figure::figure_to_drawlist(load_scene_text("draw:\n  - " + item + "\n", kFile), t);
}

// A plane's or disc's label stands on the surface's own tint: in the
// surface's colour it would hardly show (orange on orange, 1.7:1), so it takes
// a darker shade, legible; a parallelogram, lines on the paper, keeps its colour.
TEST(LabelAnchors, ASurfacesLabelIsLegibleOnItsTint) {
  for (const std::string item : {"{plane: {span: [ex, ey]}, color: orange, opacity: 0.5, label: p}",
                                 "{disc: {radius: 1}, color: orange, opacity: 0.5, label: p}"}) {
    const draw::DrawList list = list_of(item);
    const draw::Rgba fill = list.panels.at(0).surfaces.at(0).color;
    const draw::Rgba tint{1 - fill.a * (1 - fill.r), 1 - fill.a * (1 - fill.g), 1 - fill.a * (1 - fill.b), 1};
    const draw::Rgba ink = list.panels.at(0).labels.at(0).color;
    EXPECT_GE(figure::contrast_ratio(ink, tint), 4.5) << item;
    EXPECT_GT(ink.r, ink.b) << item << ": still a shade of the surface's orange";
  }
  const draw::DrawList lines = list_of("{parallelogram: {span: [ex, ey]}, color: orange, label: p}");
  EXPECT_EQ(lines.panels.at(0).labels.at(0).color, lines.panels.at(0).polylines.at(0).color);
}

TEST(LabelAnchors, OptionsAnItemCannotUseAreRefusedWhereTheyStand) {
  EXPECT_EQ(refusal("draw:\n  - sphere: {radius: 1}\n    label: S\n"),
            kFile + ":3:5: error: a sphere cannot use 'label' (it is for vector, arrow, point, segment, polyline, "
                    "line, right_angle, arc, free_vector, ruler, curve, plane, parallelogram, disc, trail, screw, box, angle, "
                    "dimension)");
  const std::string hollow = refusal("draw:\n  - segment: [[0, 0, 0], [1, 0, 0]]\n    hollow: true\n");
  EXPECT_EQ(hollow.rfind(kFile + ":3:5: error: a segment cannot use 'hollow' (it is for point)", 0), 0u) << hollow;
  const std::string at = refusal("draw:\n  - point: [0, 0, 0]\n    label_at: middle\n    label: p\n");
  EXPECT_EQ(at.rfind(kFile + ":3:5: error: a point cannot use 'label_at' (it is for vector, arrow,", 0), 0u) << at;
  const std::string labels = refusal("let:\n  m: {motion: {rotation: {axis: ez, angle: 1}, translation: [0, 0, 1]}}\n"
                                     "  a: {axis_of_motion: m}\ndraw:\n  - {axis_of_motion: a, labels: [x]}\n");
  EXPECT_EQ(labels.rfind(kFile + ":5:25: error: an axis_of_motion cannot use 'labels' (it is for basis, frame, ellipsoid)", 0),
            0u)
      << labels;
}

// A label's own options written beside it, not inside it: named for what
// they are, not taken for an unknown kind of item ("did you mean 'line'?").
TEST(LabelAnchors, ALabelsSizeBesideItIsRefusedAsMisplaced) {
  EXPECT_EQ(refusal("draw:\n  - label: \"y' = y''\"\n    at: [0, 0]\n    size: 20\n"),
            kFile + ":4:5: error: 'size' is an option of the label, written inside it: label: {text: '...', size: ...}");
  EXPECT_EQ(refusal("draw:\n  - vector: [1, 0, 0]\n    label: v\n    size: 20\n"),
            kFile + ":4:5: error: 'size' is an option of the label, written inside it: label: {text: '...', size: ...}");
  // Without a label beside it, an unknown key is still an unknown item or field.
  const std::string alone = refusal("draw:\n  - size: 20\n    at: [0, 0]\n");
  EXPECT_EQ(alone.rfind(kFile + ":2:5: error: unknown item 'size'", 0), 0u) << alone;
}

TEST(LabelAnchors, LabelAtOutOfRangeIsRefused) {
  EXPECT_EQ(refusal("draw:\n  - disc: {radius: 1}\n    label: D\n    label_at: [0, 0, 2]\n"),
            kFile + ":4:15: error: label_at is center or a direction in the disc's plane, towards the point of its rim "
                    "where the label stands (this one is along the disc's normal, or zero)");
  EXPECT_EQ(refusal("draw:\n  - segment: [[0, 0, 0], [1, 0, 0]]\n    label: s\n    label_at: 1.5\n"),
            kFile + ":4:15: error: label_at is a fraction of the item's length, from 0 (its start) to 1 (its end)");
  EXPECT_EQ(refusal("draw:\n  - curve: {point: '[t, 0, 0]', over: {t: [0, 1]}}\n    label: c\n    label_at: 2\n"),
            kFile + ":4:15: error: label_at is a value of the curve's variable t, within its interval");
  EXPECT_EQ(refusal("draw:\n  - plane: {span: [ex, ey]}\n    label: p\n    label_at: [2, 0]\n"),
            kFile + ":4:16: error: label_at is center or a point [s, t] of the patch, o + s u + t v with s, t from 0 to 1 "
                    "(a corner: [0, 0], [1, 0], [0, 1], [1, 1])");
  EXPECT_EQ(refusal("draw:\n  - arrow: {from: origin, to: ex}\n    label: a\n    label_at: {x: 1}\n"),
            kFile + ":4:15: error: label_at is start, middle, end (or tip), or a number along the item");
}

}  // namespace
}  // namespace geofig::scene
