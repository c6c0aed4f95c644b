// Values of the plane stay of the plane: every operation of the language on
// 2D vectors, 2x2 matrices and plane motions gives a 2D value, checked
// against the plane's own arithmetic written out here (eq. 4.7, 4.10, 4.12);
// a plane value meeting one of space is the plane z = 0 of space; a label
// and the objects of a plane scene show two coordinates.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "scene/expression.h"
#include "scene/label_numbers.h"
#include "scene/loader.h"
#include "scene_refusal.h"

namespace geofig::scene {
namespace {

const std::string kFile = std::string(GEOFIG_BINARY_DIR) + "/test-output/plane-values.yaml";

Environment plane_env() {
  Environment e;
  e.params["t"] = 0.7;
  Record p;
  p.kind = "point";
  p.main = "value";
  p.set("value", Vec2(1, 2));
  e.objects["x"] = p;
  return e;
}

Value eval(const std::string& s) { return evaluate(s, plane_env(), Position{"f.yaml", 3, 10}); }
Vec2 vec2(const std::string& s) {
  const Value v = eval(s);
  EXPECT_TRUE(std::holds_alternative<Vec2>(v)) << s << " gives " << type_name(v);
  return std::holds_alternative<Vec2>(v) ? std::get<Vec2>(v) : Vec2(NAN, NAN);
}
Mat2 mat2(const std::string& s) {
  const Value v = eval(s);
  EXPECT_TRUE(std::holds_alternative<Mat2>(v)) << s << " gives " << type_name(v);
  return std::holds_alternative<Mat2>(v) ? std::get<Mat2>(v) : Mat2::Constant(NAN);
}
PlaneMotion motion2(const std::string& s) {
  const Value v = eval(s);
  EXPECT_TRUE(std::holds_alternative<PlaneMotion>(v)) << s << " gives " << type_name(v);
  return std::holds_alternative<PlaneMotion>(v) ? std::get<PlaneMotion>(v) : PlaneMotion{Mat2::Constant(NAN), Vec2(NAN, NAN)};
}
double num(const std::string& s) { return std::get<double>(eval(s)); }

std::string message(const std::string& s) {
  try {
    eval(s);
  } catch (const SceneError& e) {
    return e.formatted();
  }
  return "accepted";
}

// The plane rotation of eq. 4.10, written out.
Mat2 plane_rotation(double theta) {
  Mat2 R;
  R << std::cos(theta), -std::sin(theta), std::sin(theta), std::cos(theta);
  return R;
}

TEST(PlaneValues, VectorArithmeticStaysInThePlane) {
  EXPECT_EQ(vec2("[1, 2]"), Vec2(1, 2));
  EXPECT_EQ(vec2("[1, 2] + [3, -1]"), Vec2(4, 1));
  EXPECT_EQ(vec2("[1, 2] - x"), Vec2(0, 0));
  EXPECT_EQ(vec2("-x"), Vec2(-1, -2));
  EXPECT_EQ(vec2("2 * x"), Vec2(2, 4));
  EXPECT_EQ(vec2("x * 3"), Vec2(3, 6));
  EXPECT_EQ(vec2("x / 2"), Vec2(0.5, 1));
  EXPECT_EQ(vec2("normalize([3, 4])"), Vec2(0.6, 0.8));
  EXPECT_EQ(vec2("if(t > 0, x, [0, 0])"), Vec2(1, 2));
  EXPECT_EQ(num("norm([3, 4])"), 5);
  EXPECT_EQ(num("dot([1, 2], [3, 4])"), 11);
  EXPECT_EQ(num("x.x + 10 * x.y"), 21);
  EXPECT_EQ(num("x[1]"), 2);
}

TEST(PlaneValues, TheCrossProductOfTwoPlaneVectorsIsTheirSignedArea) {
  // a1 b2 - a2 b1: the z of the cross product of (a, 0) and (b, 0).
  EXPECT_EQ(num("cross([1, 0], [0, 1])"), 1);
  EXPECT_EQ(num("cross([0, 1], [1, 0])"), -1);
  EXPECT_EQ(num("cross([2, 1], [1, 3])"), 5);
  // With a vector of space it is the cross product in space.
  const Value v = eval("cross([1, 0], ez)");
  ASSERT_TRUE(std::holds_alternative<Vec3>(v));
  EXPECT_EQ(std::get<Vec3>(v), Vec3(0, -1, 0));
}

TEST(PlaneValues, MatricesAreTwoByTwo) {
  Mat2 A;
  A << 1, 2, 3, 4;
  Mat2 B;
  B << 0, 1, -1, 2;
  EXPECT_EQ(mat2("[[1, 2], [3, 4]]"), A);
  EXPECT_EQ(mat2("[[1, 2], [3, 4]] + [[0, 1], [-1, 2]]"), Mat2(A + B));
  EXPECT_EQ(mat2("[[1, 2], [3, 4]] - [[0, 1], [-1, 2]]"), Mat2(A - B));
  EXPECT_EQ(mat2("[[1, 2], [3, 4]] * [[0, 1], [-1, 2]]"), Mat2(A * B));
  EXPECT_EQ(mat2("2 * [[1, 2], [3, 4]]"), Mat2(2 * A));
  EXPECT_EQ(mat2("[[1, 2], [3, 4]] / 2"), Mat2(A / 2));
  EXPECT_EQ(mat2("transpose([[1, 2], [3, 4]])"), Mat2(A.transpose()));
  EXPECT_EQ(mat2("[[1, 2], [3, 4]]^3"), Mat2(A * A * A));
  EXPECT_LE((mat2("inverse([[1, 2], [3, 4]])") - Mat2(A.inverse())).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LE((mat2("[[1, 2], [3, 4]]^-2") - Mat2((A * A).inverse())).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_EQ(num("det([[1, 2], [3, 4]])"), -2);
  EXPECT_EQ(vec2("[[1, 2], [3, 4]] * [1, 1]"), Vec2(3, 7));
  EXPECT_EQ(vec2("[[1, 2], [3, 4]][1]"), Vec2(3, 4));  // a row
  EXPECT_EQ(num("[[1, 2], [3, 4]][0, 1]"), 2);
}

TEST(PlaneValues, RotationsAreEq4_10) {
  for (const double theta : {0.0, 0.3, -2.0, std::numbers::pi}) {
    const std::string R = "rotation2d(" + std::to_string(theta) + ")";
    const Mat2 expected = plane_rotation(std::stod(std::to_string(theta)));
    EXPECT_EQ(mat2(R), expected);
    // R^-1 = R^T (eq. 4.12), and R^T R = I (eq. 4.11).
    EXPECT_LE((mat2("inverse(" + R + ")") - Mat2(expected.transpose())).cwiseAbs().maxCoeff(), 1e-15);
    EXPECT_LE((mat2("transpose(" + R + ") * " + R) - Mat2::Identity()).cwiseAbs().maxCoeff(), 1e-15);
    EXPECT_LE((vec2(R + " * [2, 1]") - expected * Vec2(2, 1)).norm(), 1e-15);
  }
  // Of space, the plane rotation is the rotation about ez: its angle and axis are those of space.
  EXPECT_NEAR(num("angle(rotation2d(0.4))"), 0.4, 1e-15);
  EXPECT_LE((std::get<Vec3>(eval("axis(rotation2d(0.4))")) - Vec3(0, 0, 1)).norm(), 1e-15);
  EXPECT_LE((mat2("slerp(rotation2d(0.2), rotation2d(1), 0.5)") - plane_rotation(0.6)).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(PlaneValues, MotionsAreThoseOfThePlane) {
  const Mat2 R = plane_rotation(0.7);
  const Vec2 o(1, -2);
  const PlaneMotion m = motion2("motion(rotation2d(t), [1, -2])");
  EXPECT_EQ(m.R, R);
  EXPECT_EQ(m.o_prime, o);
  // m * x = R x + o' (eq. 4.7)
  EXPECT_LE((vec2("motion(rotation2d(t), [1, -2]) * x") - (R * Vec2(1, 2) + o)).norm(), 1e-15);
  // n * m = (R_n R_m, R_n o_m + o_n)
  const PlaneMotion nm = motion2("translation([0, 3]) * motion(rotation2d(t), [1, -2])");
  EXPECT_EQ(nm.R, R);
  EXPECT_EQ(nm.o_prime, Vec2(1, 1));
  // inverse(m) = (R^T, -R^T o'), eq. 4.5, 4.12
  const PlaneMotion inv = motion2("inverse(motion(rotation2d(t), [1, -2]))");
  EXPECT_LE((inv.R - Mat2(R.transpose())).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LE((inv.o_prime - Vec2(-R.transpose() * o)).norm(), 1e-15);
  // m^2 and m^t: a whole power is the product; a real one turns by t·angle about a fixed point
  const PlaneMotion sq = motion2("motion(rotation2d(t), [1, -2])^2");
  EXPECT_LE((sq.R - Mat2(R * R)).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LE((sq.o_prime - Vec2(R * o + o)).norm(), 1e-15);
  const PlaneMotion half = motion2("motion(rotation2d(t), [1, -2])^0.5");
  EXPECT_LE((half.R - plane_rotation(0.35)).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LE((half.R * half.o_prime + half.o_prime - o).norm(), 1e-14);  // half after half is m
  EXPECT_EQ(motion2("translation([1, 2])").o_prime, Vec2(1, 2));
  EXPECT_EQ(motion2("translation([1, 2])").R, Mat2::Identity());
}

TEST(PlaneValues, MeetingSpaceIsTheEmbeddingInZ0) {
  const Value v = eval("[1, 2] + ez");
  ASSERT_TRUE(std::holds_alternative<Vec3>(v));
  EXPECT_EQ(std::get<Vec3>(v), Vec3(1, 2, 1));
  const Value r = eval("rotation(ez, 0.3) * x");
  ASSERT_TRUE(std::holds_alternative<Vec3>(r));
  EXPECT_LE((std::get<Vec3>(r) - Vec3(std::cos(0.3) - 2 * std::sin(0.3), std::sin(0.3) + 2 * std::cos(0.3), 0)).norm(), 1e-15);
  const Value m = eval("rotation2d(0.3) * [[1, 0, 0], [0, 1, 0], [0, 0, 2]]");
  ASSERT_TRUE(std::holds_alternative<Mat3>(m));
  EXPECT_EQ(std::get<Mat3>(m)(2, 2), 2);
  EXPECT_TRUE(std::holds_alternative<Motion>(eval("motion(rotation(ex, 1), [1, 2])")));
  EXPECT_TRUE(std::holds_alternative<Motion>(eval("translation(ez) * translation([1, 2])")));
}

TEST(PlaneValues, Refusals) {
  EXPECT_EQ(message("x.z"), "f.yaml:3:11: error: a 2D vector has components x and y in 'x.z'");
  EXPECT_EQ(message("[1, 2][2]"), "f.yaml:3:17: error: an index is a whole number from 0 to 1, this is 2.000000 in '[1, 2][2]'");
  EXPECT_EQ(message("[[1, 2], [3, 4]][0, 2]"),
            "f.yaml:3:30: error: an index is a whole number from 0 to 1, this is 2.000000 in '[[1, 2], [3, 4]][0, 2]'");
  EXPECT_EQ(message("[[1, 2], [3, 4, 5]]"),
            "f.yaml:3:19: error: a matrix is square: two rows of two numbers, or three rows of three in '[[1, 2], [3, 4, 5]]'");
  EXPECT_EQ(message("[[1, 2], [3, 4], [5, 6]]"),
            "f.yaml:3:10: error: a matrix is square: two rows of two numbers, or three rows of three in '[[1, 2], [3, 4], [5, 6]]'");
  EXPECT_EQ(message("[1, 2] * [3, 4]"),
            "f.yaml:3:17: error: cannot multiply a 2D vector by a 2D vector (use dot or cross for vectors) in '[1, 2] * [3, 4]'");
  EXPECT_EQ(message("[1, 2] + 1"), "f.yaml:3:17: error: cannot add a number to a 2D vector in '[1, 2] + 1'");
  EXPECT_EQ(message("motion([[1, 1], [0, 1]], [0, 0])"),
            "f.yaml:3:10: error: not a rotation: R^T R differs from I by 1.73 (tolerance 1e-06) in 'motion([[1, 1], [0, 1]], [0, 0])'");
}

TEST(PlaneValues, LabelsShowTwoCoordinates) {
  const Environment env = plane_env();
  const Position at{"f.yaml", 4, 12};
  EXPECT_EQ(with_numbers("x = {= x}", env, at), "x = (1, 2)");
  EXPECT_EQ(with_numbers("{= 2 * x : .1f}", env, at), "(2.0, 4.0)");
  EXPECT_EQ(with_numbers("{= [[1, 2], [3, 4]]}", env, at), "\\begin{bmatrix} 1 & 2 \\\\ 3 & 4 \\end{bmatrix}");
  EXPECT_EQ(with_numbers("{= rotation2d(pi / 2) * x : .2f}", env, at), "(-2.00, 1.00)");
}

TEST(PlaneValues, ObjectsOfAPlaneSceneAreOfThePlane) {
  const Figure f = load_scene_text(
      "let:\n"
      "  F: {frame: {origin: [1, 2], basis: [[2, 0], [1, 1]]}}\n"
      "  B: {basis: [[2, 0], [1, 1]]}\n"
      "  Fs: {dual_of: B}\n"
      "  c: {coordinates: {of: [4, 3], in: F}}\n"
      "  G: {frame: {origin: [0, 0], basis: [[1, 0], [0, 1]]}}\n"
      "  C: {change_of_frame: {from: F, to: G}}\n"
      "  m: {motion: 'motion(rotation2d(90 deg), [1, 0])'}\n"
      "  y: {moved: {point: [1, 1], by: m}}\n"
      "  z: {along: {from: [0, 0], toward: [3, 4], distance: 10}}\n"
      "  p: {point: [1, 2]}\n"
      "draw:\n"
      "  - frame: F\n"
      "  - point: y\n"
      "    label: 'y = {= y : .1f}'\n",
      kFile);
  auto field = [&](const std::string& object, const char* name) {
    for (const auto& [n, rec] : f.objects) {
      if (n == object) return *rec.field(name);
    }
    ADD_FAILURE() << "no object " << object;
    return Value(0.0);
  };
  EXPECT_EQ(std::get<Vec2>(field("F", "origin")), Vec2(1, 2));
  EXPECT_EQ(std::get<Vec2>(field("F", "b2")), Vec2(1, 1));
  EXPECT_EQ(std::get<Vec2>(field("Fs", "b1")), Vec2(0.5, -0.5));  // eq. 2.79: b1* . b1 = 1, b1* . b2 = 0
  EXPECT_EQ(std::get<Vec2>(field("c", "value")), Vec2(1, 1));     // eq. 3.15
  EXPECT_EQ(std::get<Mat2>(field("C", "A")), (Mat2() << 2, 1, 0, 1).finished());
  EXPECT_EQ(std::get<Vec2>(field("C", "o_prime")), Vec2(1, 2));
  EXPECT_LE((std::get<Mat2>(field("m", "R")) - plane_rotation(std::numbers::pi / 2)).cwiseAbs().maxCoeff(), 0);
  EXPECT_LE((std::get<Vec2>(field("y", "value")) - Vec2(0, 1)).norm(), 1e-15);
  EXPECT_EQ(std::get<Vec2>(field("z", "value")), Vec2(6, 8));
  EXPECT_EQ(std::get<Vec2>(field("p", "value")), Vec2(1, 2));
  // The frame is drawn in z = 0 of space, its origin at (1, 2, 0).
  ASSERT_FALSE(f.panels.empty());
}

TEST(PlaneValues, PlaneObjectsRefuseWhatIsOffThePlane) {
  EXPECT_EQ(test::refusal("let:\n  F: {frame: {origin: [1, 2, 5], basis: [[1, 0], [0, 1]]}}\ndraw: []\n", kFile),
            kFile + ":2:23: error: a frame of two vectors lies in the plane z = 0, its origin too");
}

}  // namespace
}  // namespace geofig::scene
