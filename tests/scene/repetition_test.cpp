// Scene language 2: loops over draw items, parametric curves, computed
// numbers in labels, motions in expressions, the rotation-space points of a
// rotation, and the refusals that go with them.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include <Eigen/Geometry>

#include "scene/loader.h"

namespace geofig::scene {
namespace {

const std::string kFile = "lecture.yaml";

Figure load(const std::string& text) { return load_scene_text(text, kFile); }

std::string refusal(const std::string& text) {
  try {
    load(text);
  } catch (const SceneError& e) {
    return e.formatted();
  }
  ADD_FAILURE() << "accepted:\n" << text;
  return "";
}

TEST(Loop, RepeatsItsItemsWithTheVariableInEveryExpressionAndLabel) {
  const Figure f = load(
      "params: {r: 2}\n"
      "draw:\n"
      "  - for: {k: range(5)}\n"
      "    draw:\n"
      "      - point: '[r*cos(k*pi/2), r*sin(k*pi/2), k]'\n"
      "        label: 'P_{= k}'\n");
  const auto& pts = f.panels[0].points;
  ASSERT_EQ(pts.size(), 5u);
  for (int k = 0; k < 5; ++k) {
    const double a = k * std::numbers::pi / 2;
    EXPECT_NEAR((pts[size_t(k)].at - Vec3(2 * std::cos(a), 2 * std::sin(a), k)).norm(), 0, 1e-15);
    EXPECT_EQ(pts[size_t(k)].label->text, "P_" + std::to_string(k));
  }
}

TEST(Loop, NestsAndTakesListsRangesAndLinspace) {
  const Figure f = load(
      "draw:\n"
      "  - for: {i: [1, 2], j: 'range(0, 3)'}\n"   // every combination, i outermost
      "    draw:\n"
      "      - for: {s: 'linspace(0, 1, 3)'}\n"
      "        draw: [{point: '[i, j, s]'}]\n");
  const auto& pts = f.panels[0].points;
  ASSERT_EQ(pts.size(), 2u * 3u * 3u);
  EXPECT_EQ(pts[0].at, Vec3(1, 0, 0));
  EXPECT_EQ(pts[2].at, Vec3(1, 0, 1));
  EXPECT_EQ(pts[3].at, Vec3(1, 1, 0));
  EXPECT_EQ(pts[17].at, Vec3(2, 2, 1));
  const Figure stepped = load("draw:\n  - for: {x: 'range(1, 2, 0.25)'}\n    draw: [{point: '[x, 0, 0]'}]\n");
  ASSERT_EQ(stepped.panels[0].points.size(), 4u) << "1, 1.25, 1.5, 1.75: the end is excluded";
  EXPECT_EQ(stepped.panels[0].points[3].at.x(), 1.75);
}

TEST(Loop, Refusals) {
  EXPECT_EQ(refusal("draw:\n  - for: {k: range(3)}\n"), kFile + ":2:5: error: a loop needs the items it repeats, draw: [...]");
  EXPECT_EQ(refusal("params: {k: 1}\ndraw:\n  - for: {k: range(3)}\n    draw: [{point: origin}]\n"),
            kFile + ":3:11: error: 'k' is already a parameter or an object of the scene; name the loop variable otherwise");
  EXPECT_EQ(refusal("draw:\n  - for: {k: 'range(0, 1e9)'}\n    draw: [{point: origin}]\n"),
            kFile + ":2:14: error: the loop has more than the limit of 10000 values");
  EXPECT_EQ(refusal("draw:\n  - for: {k: 'range(1, 5, 0)'}\n    draw: [{point: origin}]\n"),
            kFile + ":2:14: error: the step of a range is a non-zero number");
  EXPECT_EQ(refusal("draw:\n  - for: {k: 'steps(4)'}\n    draw: [{point: origin}]\n"),
            kFile + ":2:14: error: a loop's values are a list, range(n), range(a, b[, step]) or linspace(a, b, n)");
  EXPECT_EQ(refusal("draw:\n  - for: {k: range(3)}\n    draw: [{point: origin}]\n    color: red\n"),
            kFile + ":4:5: error: unknown field 'color' in a loop");
  EXPECT_EQ(refusal("draw:\n  - for: {k: 'range(zz)'}\n    draw: [{point: origin}]\n").rfind(kFile + ":2:21: error:", 0), 0u)
      << "an error inside a bound is at its column";
}

TEST(Curve, IsItsPointExpressionSampledOverTheInterval) {
  const Figure f = load(
      "params: {h: 0.5}\n"
      "draw:\n"
      "  - curve: {point: '[cos(t), sin(t), h*t]', over: {t: [0, 2*pi]}, samples: 100}\n"
      "    label: helix\n");
  const auto& l = f.panels[0].lines.at(0);
  ASSERT_EQ(l.points.size(), 101u);
  for (size_t i = 0; i < l.points.size(); ++i) {
    const double t = 2 * std::numbers::pi * double(i) / 100;
    EXPECT_NEAR((l.points[i] - Vec3(std::cos(t), std::sin(t), 0.5 * t)).norm(), 0, 1e-14);
  }
  EXPECT_EQ(l.label->text, "helix");
}

TEST(Curve, AdaptiveSamplesFollowTheBends) {
  // A curve straight on [0, 1] and tightly bent on [1, 1.2]: the adaptive
  // samples crowd where it bends, and no chord strays from it by more than
  // 1/500 of its size.
  const Figure f = load(
      "draw:\n"
      "  - curve: {point: '[s, max(0, s - 1)^2 * 50 * sin(40*s), 0]', over: {s: [0, 1.2]}}\n"
      "    arrow: true\n");
  const auto& pts = f.panels[0].lines.at(0).points;
  double straight = 0, bent = 0;
  for (const Vec3& p : pts) (p.x() < 1 ? straight : bent) += 1;
  EXPECT_GT(bent / 0.2, 2 * straight / 1.0) << "samples crowd where the curve bends";
  Eigen::AlignedBox3d box;
  for (const Vec3& p : pts) box.extend(p);
  for (size_t i = 1; i < pts.size(); ++i) {
    const double s = 0.5 * (pts[i - 1].x() + pts[i].x());
    const Vec3 on(s, std::pow(std::max(0.0, s - 1), 2) * 50 * std::sin(40 * s), 0);
    EXPECT_LT((on - 0.5 * (pts[i - 1] + pts[i])).norm(), 2.5e-3 * box.diagonal().norm()) << "chord " << i;
  }
  EXPECT_TRUE(f.panels[0].lines.at(0).head) << "arrow: true puts a head at the end (placed along the curve on screen)";
  EXPECT_TRUE(f.panels[0].arrows.empty()) << "the head is the curve's, not a separate arrow";
  EXPECT_LE(pts.size(), 20000u);
}

TEST(Curve, Refusals) {
  EXPECT_EQ(refusal("draw:\n  - curve: {point: '[t, 0, 0]'}\n"),
            kFile + ":2:12: error: a curve needs its point expression and over: {t: [from, to]}");
  EXPECT_EQ(refusal("draw:\n  - curve: {point: '[t, 0, 0]', over: {t: [1, 1]}}\n"),
            kFile + ":2:43: error: the interval is empty");
  EXPECT_EQ(refusal("draw:\n  - curve: {point: 't', over: {t: [0, 1]}}\n").rfind(kFile + ":2:20: error:", 0), 0u)
      << "a point that is not a vector is refused at its expression";
}

TEST(LabelNumbers, ShowTheCoresValuesFormatted) {
  const Figure f = load(
      "let:\n"
      "  b: {basis: [[1, 0, 0], [1, 1, 0], [0, 1, 1]]}\n"
      "  F: {frame: {origin: [0, 0, 0], basis: [[1, 0, 0], [1, 1, 0], [0, 1, 1]]}}\n"
      "  c: {coordinates: {of: [2, 3, 1], in: F}}\n"
      "draw:\n"
      "  - label: 'x = {= c.value : .2f}, {= b.b2}, {= 1/3}, {= 12345678.9 : .2e}, {= -0.0001}, {= 2.6 : d}'\n");
  ASSERT_EQ(f.panels[0].texts.size(), 1u);
  const std::string& t = f.panels[0].texts[0].label.text;
  // x = x1 b1 + x2 b2 + x3 b3 with b = [1,0,0],[1,1,0],[0,1,1]: x3 = 1, x2 = 2, x1 = 0
  EXPECT_EQ(t.rfind("x = (0.00, 2.00, 1.00), ", 0), 0u) << t;
  EXPECT_NE(t.find("(1, 1, 0)"), std::string::npos) << t;
  EXPECT_NE(t.find("0.333,"), std::string::npos) << t;
  EXPECT_NE(t.find("1.23 \\times 10^{7}"), std::string::npos) << t;
  EXPECT_NE(t.find(", 0, 3"), std::string::npos) << t << ": -0.0001 at three decimals is 0, 2.6 whole is 3";
}

TEST(LabelNumbers, Refusals) {
  EXPECT_EQ(refusal("draw:\n  - label: 'x = {= nosuch}'\n    at: origin\n").rfind(kFile + ":2:20: error:", 0), 0u)
      << "an unknown name is reported at its column in the label";
  EXPECT_EQ(refusal("draw:\n  - label: 'x = {= 1/3 : %d}'\n"),
            kFile + ":2:26: error: unknown number format '%d' (.2f, .3g, .1e or d)");
  EXPECT_EQ(refusal("draw:\n  - label: 'x = {= 1/3'\n"), kFile + ":2:17: error: '{=' without its closing '}'");
  const Figure m = load("let:\n  R: {rotation: {axis: ez, angle: 90 deg}}\ndraw:\n  - label: 'R = {= R : d}'\n");
  EXPECT_EQ(m.panels[0].texts[0].label.text, "R = \\begin{bmatrix} 0 & -1 & 0 \\\\ 1 & 0 & 0 \\\\ 0 & 0 & 1 \\end{bmatrix}");
}

TEST(Draw, EmptyOrMissingIsRefused) {
  EXPECT_EQ(refusal("let:\n  v: {vector: [1, 0, 0]}\n"), kFile + ":1:1: error: the scene has no draw: the items the figure shows");
  EXPECT_EQ(refusal("draw: []\n"), kFile + ":1:7: error: draw is empty: the figure would show nothing");
  EXPECT_EQ(refusal("panels:\n  - tag: (a)\n"), kFile + ":2:5: error: the panel has no draw: the items it shows");
}


TEST(Motions, ComposeInvertAndPowerInExpressions) {
  const Figure f = load(
      "let:\n"
      "  m: {motion: {rotation: {axis: ez, angle: 90 deg}, translation: [0, 0, 1]}}\n"
      "  n: {motion: {rotation: {axis: ex, angle: 90 deg}, translation: [1, 0, 0]}}\n"
      "draw:\n"
      "  - point: 'm * [1, 0, 0]'\n"                 // R x + o' = (0, 1, 1)
      "  - point: '(n * m) * [1, 0, 0]'\n"           // n after m: (1, 0, 0) + Rx (0, 1, 1) = (1, -1, 1)
      "  - point: 'inverse(m) * (m * [0.3, 0.2, 0.1])'\n"
      "  - point: 'm^4 * [1, 0, 0]'\n"               // four quarter turns and four steps up
      "  - point: 'm^-1 * [0, 1, 1]'\n"
      "  - point: 'm^0.5 * [1, 0, 0]'\n"             // half the screw: 45 degrees, half a step
      "  - point: 'motion(rotation(ez, pi), [0, 0, 0]) * [1, 2, 3]'\n");
  const auto& p = f.panels[0].points;
  ASSERT_EQ(p.size(), 7u);
  const double h = std::sqrt(0.5);
  const Vec3 expected[] = {{0, 1, 1}, {1, -1, 1}, {0.3, 0.2, 0.1}, {1, 0, 4}, {1, 0, 0}, {h, h, 0.5}, {-1, -2, 3}};
  for (size_t i = 0; i < 7; ++i) EXPECT_NEAR((p[i].at - expected[i]).norm(), 0, 1e-12) << i;
  EXPECT_EQ(refusal("let:\n  m: {motion: {rotation: {axis: ez, angle: 1}}}\ndraw:\n  - point: 'm + m'\n"),
            kFile + ":4:15: error: cannot add a motion to a motion in 'm + m'");
  EXPECT_EQ(refusal("draw:\n  - point: 'motion([[2, 0], [0, 1]], origin) * origin'\n").rfind(kFile + ":2:", 0), 0u);
}

TEST(Refusal, OverflowIsRefusedWhereItHappens) {
  EXPECT_EQ(refusal("draw:\n  - point: '[1e308*10, 0, 0]'\n"),
            kFile + ":2:19: error: the result is not a finite number (it overflows, or is undefined) in '[1e308*10, 0, 0]'");
  EXPECT_EQ(refusal("params: {a: 2^5000}\ndraw: [{point: origin}]\n"),
            kFile + ":1:14: error: the result is not a finite number (it overflows, or is undefined) in '2^5000'");
}

TEST(Scaling, HugeButFiniteMagnitudesAreComputedNotZeroed) {
  const Figure f = load(
      "let:\n"
      "  R: {rotation: {axis: [1e200, 0, 0], angle: 90 deg}}\n"
      "  E: {rotation: {euler_vector: [1e155, 0, 0]}}\n"
      "draw:\n"
      "  - point: 'normalize([1e200, 1e200, 0])'\n"
      "  - point: 'R * ey'\n"
      "  - point: 'E * ex'\n");
  const auto& p = f.panels[0].points;
  EXPECT_NEAR((p[0].at - Vec3(std::sqrt(0.5), std::sqrt(0.5), 0)).norm(), 0, 1e-15);
  EXPECT_NEAR((p[1].at - Vec3(0, 0, 1)).norm(), 0, 1e-15) << "the axis [1e200, 0, 0] is e_x";
  EXPECT_NEAR((p[2].at - Vec3(1, 0, 0)).norm(), 0, 1e-12) << "a rotation about e_x, finite";
}

TEST(Refusal, MeaninglessFiguresOfNearlyDependentOrMisplacedThings) {
  const std::string near_dependent = refusal("let:\n  b: {basis: [[1, 0, 0], [0, 1, 0], [1, 1, 1e-13]]}\ndraw: [{basis: b}]\n");
  EXPECT_NE(near_dependent.find("not independent (rank 2 < 3 to working precision: condition number 3e+13)"),
            std::string::npos) << near_dependent;
  EXPECT_EQ(refusal("let:\n  F: {frame: {origin: [0, 0, 1], basis: [[1, 0], [0, 1]]}}\ndraw: [{frame: F}]\n"),
            kFile + ":2:23: error: a frame of two vectors lies in the plane z = 0, its origin too");
  EXPECT_EQ(refusal("draw:\n  - trail: {point: origin}\n"),
            kFile + ":2:5: error: a trail follows a point through the frames of an animation, and this scene has no "
                    "animate: (a curve draws a path in a still figure)");
}

TEST(RotationSpace, ARotationsPointInEachDiagram) {
  const Figure f = load(
      "let:\n  R: {rotation: {axis: ex, angle: 90 deg}}\n"
      "draw:\n"
      "  - point: euler_vector(R)\n"
      "  - point: cylinder_point(R)\n"
      "  - point: disc_point(R)\n"
      "  - point: sphere_point(R)\n");
  const auto& p = f.panels[0].points;
  const double h = std::sqrt(0.5), q = std::numbers::pi / 2;
  EXPECT_NEAR((p[0].at - Vec3(q, 0, 0)).norm(), 0, 1e-12);
  EXPECT_NEAR((p[1].at - Vec3(1, 0, q)).norm(), 0, 1e-12) << "(v1, v2, theta)";
  EXPECT_NEAR((p[2].at - Vec3(q, 0, 0)).norm(), 0, 1e-12) << "theta v";
  EXPECT_NEAR((p[3].at - Vec3(h, 0, h)).norm(), 0, 1e-12) << "(q2, q3, q1)";
  EXPECT_EQ(refusal("let:\n  R: {rotation: {axis: ez, angle: 1}}\ndraw:\n  - point: disc_point(R)\n"),
            kFile + ":4:12: error: disc_point: the diagrams of Fig. 7.2 show rotations about axes in the xy plane in 'disc_point(R)'");
}


TEST(Rotations, EulerAnglesSlerpAndThePlaneRotation) {
  const Figure f = load(
      "let:\n"
      "  R: {rotation: {euler: [30 deg, 20 deg, 10 deg], order: ZYX}}\n"             // z-y'-x''
      "  Q: {rotation: {euler: [10 deg, 20 deg, 30 deg], order: xyz, extrinsic: true}}\n"  // the same matrix
      "  e: {euler_angles: {of: R, order: zyx}}\n"
      "  g: {euler_angles: {of: 'rotation(ey, pi/2)', order: zyx}}\n"
      "  S: {rotation: 'slerp(rotation(ez, 0), rotation(ez, 1), 0.25)'}\n"
      "draw:\n"
      "  - point: 'R * ex - Q * ex'\n"
      "  - point: '[e.a, e.b, e.c] / (1 deg)'\n"
      "  - point: '[g.b, g.gimbal_lock, angle(S)]'\n"
      "  - point: 'rotation2d(90 deg) * [1, 0]'\n");
  const auto& p = f.panels[0].points;
  EXPECT_NEAR(p[0].at.norm(), 0, 1e-15) << "intrinsic ZYX (a, b, c) = extrinsic XYZ (c, b, a)";
  EXPECT_NEAR((p[1].at - Vec3(30, 20, 10)).norm(), 0, 1e-12);
  EXPECT_NEAR((p[2].at - Vec3(std::numbers::pi / 2, 1, 0.25)).norm(), 0, 1e-12) << "gimbal lock at b = 90 deg; slerp a quarter of the way";
  EXPECT_NEAR((p[3].at - Vec3(0, 1, 0)).norm(), 0, 1e-15);
  EXPECT_EQ(refusal("let:\n  R: {rotation: {euler: [1, 2, 3], order: zzx}}\ndraw: [{point: origin}]\n").rfind(kFile + ":2:43: error: an Euler order is three axes", 0), 0u);
  EXPECT_EQ(refusal("let:\n  R: {rotation: '2 * rotation(ez, 1)'}\ndraw: [{point: origin}]\n").rfind(kFile + ":2:17: error:", 0), 0u)
      << "an expression that is not a rotation";
}


TEST(Styles, OpacityFadesLineArtAndItsLabelsAndBasesMayBeInline) {
  const Figure f = load(
      "let:\n"
      "  m: {motion: {rotation: {axis: ez, angle: 90 deg}, translation: [1, 0, 0]}}\n"
      "  L: 'm^2'\n"                                      // an object that is an expression of motions
      "draw:\n"
      "  - vector: [1, 0, 0]\n    opacity: 0.4\n    label: faint\n"
      "  - basis: [[1, 0, 0], [0, 2, 0], [0, 0, 1]]\n"   // inline
      "  - frame: {origin: [0, 0, 0], basis: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]}\n    motion: L\n    scale: 0.5\n"
      "  - plane: {span: [ex, ey]}\n    opacity: 0.2\n");
  const auto& p = f.panels[0];
  EXPECT_FLOAT_EQ(p.arrows[0].color.a, 0.4f);
  EXPECT_FLOAT_EQ(p.arrows[1].color.a, 1.0f);
  EXPECT_EQ(p.arrows[2].to, Vec3(0, 2, 0));
  // L = m^2: the origin goes to R(180) 0 + R(90) (1,0,0) + (1,0,0) = (1, 1, 0); e_x to -e_x
  EXPECT_NEAR((p.arrows[4].from - Vec3(1, 1, 0)).norm(), 0, 1e-15);
  EXPECT_NEAR((p.arrows[4].to - p.arrows[4].from - Vec3(-0.5, 0, 0)).norm(), 0, 1e-15);
  EXPECT_FLOAT_EQ(p.surfaces[0].color.a, 0.2f) << "a surface's opacity stays the surface's";
}


TEST(LinearFunctions, EvaluateAndChangeBasisAsEquations264To272) {
  // x = [2, 3, 1] in the standard basis; beta = [[1,0,0],[1,1,0],[0,1,1]];
  // h has coordinates [1, 2, -1] in beta*. Then h(x) = h_beta*^T x_beta (2.64).
  const Figure f = load(
      "let:\n"
      "  beta: {basis: [[1, 0, 0], [1, 1, 0], [0, 1, 1]]}\n"
      "  gamma: {basis: [[2, 0, 0], [0, 1, 0], [0, 1, 3]]}\n"
      "  F: {frame: {origin: [0, 0, 0], basis: [[1, 0, 0], [1, 1, 0], [0, 1, 1]]}}\n"
      "  h: {linear_function: {coordinates: [1, 2, -1], in: beta}}\n"
      "  xb: {coordinates: {of: [2, 3, 1], in: F}}\n"
      "  M: '[[1, 0, 0], [1, 1, 0], [0, 1, 1]]'\n"   // rows b1, b2, b3: M = B^T
      "draw:\n"
      "  - point: '[dot(h, [2, 3, 1]), dot([1, 2, -1], xb), 0]'\n"
      "  - point: '[dot(h, gamma.b1), dot(h, gamma.b2), dot(h, gamma.b3)]'\n"
      "  - point: 'M * h'\n");
  const auto& p = f.panels[0].points;
  EXPECT_NEAR(p[0].at.x(), p[0].at.y(), 1e-14) << "h(x) from the covector equals h_beta*^T x_beta";
  // h's coordinates in beta* are h(b_i): B^T h_std gives them back.
  EXPECT_NEAR((p[2].at - Vec3(1, 2, -1)).norm(), 0, 1e-14);
  // h_std = B^-T h_beta*: B = [b1 b2 b3] columns; h(gamma_1) = h_std . (2, 0, 0)
  Eigen::Matrix3d B;
  B << 1, 1, 0, 0, 1, 1, 0, 0, 1;
  const Vec3 h_std = B.transpose().inverse() * Vec3(1, 2, -1);
  EXPECT_NEAR((p[1].at - Vec3(h_std.dot(Vec3(2, 0, 0)), h_std.dot(Vec3(0, 1, 0)), h_std.dot(Vec3(0, 1, 3)))).norm(), 0, 1e-14);
}


TEST(Loop, DefinesNamedObjectsInALetList) {
  const Figure f = load(
      "let:\n"
      "  - m: {motion: {rotation: {axis: ez, angle: 90 deg}, translation: [0, 0, 1]}}\n"
      "  - for: {k: range(3)}\n"
      "    let:\n"
      "      'P{= k}': {point: 'm^k * [1, 0, 0]'}\n"
      "      'F{= k}': {frame: {origin: 'm^k * [1, 0, 0]', basis: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]}}\n"
      "draw:\n"
      "  - point: P2\n"
      "  - for: {k: [0, 2]}\n"
      "    draw:\n"
      "      - frame: 'F{= k}'\n");
  EXPECT_NEAR((f.panels[0].points[0].at - Vec3(-1, 0, 2)).norm(), 0, 1e-15);
  ASSERT_EQ(f.panels[0].points.size(), 3u) << "P2, and the origins of F0 and F2";
  EXPECT_NEAR((f.panels[0].points[2].at - Vec3(-1, 0, 2)).norm(), 0, 1e-15);
  std::vector<std::string> names;
  for (const auto& [n, r] : f.objects) names.push_back(n);
  EXPECT_EQ(names, (std::vector<std::string>{"m", "P0", "F0", "P1", "F1", "P2", "F2"}));
  EXPECT_EQ(refusal("let:\n  - for: {k: range(2)}\n    let:\n      'P': {point: [0, 0, 0]}\ndraw: [{point: origin}]\n"),
            kFile + ":4:12: error: 'P' is defined twice (for k = 1)") << "and in which iteration";
}

// Every digit, whatever the value: %.0f of 1e70 has 71 characters.
TEST(LabelNumbers, PrintEveryDigit) {
  const Figure f = load("draw:\n  - label: '{= 1e70 : d} {= -1e300 : .17f} {= 1e300}'\n");
  const std::string& t = f.panels[0].texts[0].label.text;
  char d[400], g[400], p[400];
  std::snprintf(d, sizeof d, "%.0f", 1e70);
  std::snprintf(g, sizeof g, "%.17f", -1e300);
  std::snprintf(p, sizeof p, "%.3f", 1e300);
  ASSERT_EQ(std::string(d).size(), 71u);
  EXPECT_EQ(t, std::string(d) + " " + g + " " + std::string(p).substr(0, std::string(p).size() - 4)) << t;
}

TEST(Loop, AnErrorInALoopNamesTheLoopsValues) {
  EXPECT_EQ(refusal("draw:\n  - for: {k: [1, 2, 3, 4]}\n    draw:\n      - point: '[1 / (k - 3), 0]'\n"),
            kFile + ":4:20: error: division by zero in '[1 / (k - 3), 0]' (for k = 3)");
  EXPECT_EQ(refusal("draw:\n  - for: {k: [0.5, 1]}\n    draw:\n      - for: {j: [2, 0]}\n        draw:\n"
                    "          - point: '[k / j, 0]'\n"),
            kFile + ":6:24: error: division by zero in '[k / j, 0]' (for k = 0.5, j = 0)");
}

// A scene that only computes: objects without draw, for geofig inspect.
TEST(Inspect, ObjectsWithoutDraw) {
  const SceneDocument doc =
      parse_scene_text("params: {phi: 0.3}\nlet:\n  R: {rotation: {axis: ez, angle: phi}}\n  d: 'det(R) + 1'\n", kFile);
  const Figure f = evaluate_scene_objects(doc);
  ASSERT_EQ(f.objects.size(), 2u) << "the objects and the numbers of let, not the params";
  EXPECT_EQ(f.objects[0].first, "R");
  EXPECT_DOUBLE_EQ(std::get<double>(*f.objects[0].second.field("angle")), 0.3);
  EXPECT_EQ(f.objects[1].first, "d");
  EXPECT_EQ(f.objects[1].second.kind, "number");
  EXPECT_DOUBLE_EQ(std::get<double>(*f.objects[1].second.field("value")), 2);
  EXPECT_TRUE(f.panels.empty());
  try {
    evaluate_scene(doc);
    ADD_FAILURE() << "a figure to render needs its draw";
  } catch (const SceneError& e) {
    EXPECT_EQ(e.formatted(), kFile + ":1:1: error: the scene has no draw: the items the figure shows");
  }
  // A draw it has is still evaluated, and its errors reported.
  EXPECT_THROW(evaluate_scene_objects(parse_scene_text("draw:\n  - point: nosuch\n", kFile)), SceneError);
}

}  // namespace
}  // namespace geofig::scene
