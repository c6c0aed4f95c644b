// The values of the language beyond numbers and vectors — quaternions, the
// eigenvalues and eigenvectors of R, elements of vectors and matrices — and
// the scene's own functions, colours as expressions and items drawn only
// where a condition holds. The hard points are checked against independent
// computations: the quaternion product against the product of the rotation
// matrices, the eigenvalues against cos(theta) +- i sin(theta).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "scene/expression.h"
#include "scene/label_numbers.h"
#include "scene/loader.h"
#include "scene_refusal.h"

namespace geofig::scene {
namespace {

const std::string kFile = std::string(GEOFIG_BINARY_DIR) + "/test-output/values.yaml";

Value eval(const std::string& s) { return evaluate(s, Environment{}, Position{"f.yaml", 3, 10}); }
double num(const std::string& s) { return std::get<double>(eval(s)); }
Vec3 vec(const std::string& s) { return std::get<Vec3>(eval(s)); }
Mat3 mat(const std::string& s) { return std::get<Mat3>(eval(s)); }
Quaternion quat(const std::string& s) { return std::get<Quaternion>(eval(s)); }

std::string refusal(const std::string& text) { return test::refusal(text, kFile); }

// Rotations about axes in every direction, by angles up to pi and near it.
const std::vector<std::pair<std::string, std::string>> kRotationPairs = {
    {"rotation([1, 2, 3], 0.7)", "rotation([0, 1, -1], 2.1)"},
    {"rotation(ez, pi - 1e-9)", "rotation([1, 1, 0], -3)"},
    {"rotation([-2, 0.5, 1], 1e-8)", "rotation(ex, pi)"},
    {"rotation([3, -1, 2], -2.9)", "rotation([0.1, 0.2, 0.97], 1.3)"},
};

TEST(QuaternionValues, TheProductIsThatOfTheRotations) {
  for (const auto& [a, b] : kRotationPairs) {
    // eq. 7.112-7.114 against the product of two matrices of eq. 7.17.
    const Mat3 by_quaternions = mat("rotation(quaternion(" + a + ") * quaternion(" + b + "))");
    const Mat3 by_matrices = mat(a + " * " + b);
    EXPECT_LE((by_quaternions - by_matrices).cwiseAbs().maxCoeff(), 1e-14) << a << " * " << b;
  }
}

TEST(QuaternionValues, QAndMinusQAreOneRotationAndTwoPoints) {
  for (const auto& [a, b] : kRotationPairs) {
    const std::string q = "quaternion(" + a + ")";
    EXPECT_LE((mat("rotation(-" + q + ")") - mat("rotation(" + q + ")")).cwiseAbs().maxCoeff(), 1e-15) << a;
    EXPECT_LE((mat("rotation(-" + q + ")") - mat(a)).cwiseAbs().maxCoeff(), 1e-14) << a;
    EXPECT_EQ(quat("-" + q), Quaternion(-quat(q)));
    EXPECT_GE(quat(q)(0), 0.0);  // quaternion(R) keeps q1 >= 0 (§ 35)
  }
  // On the sphere of Fig. 7.2 (axes in the xy plane) q and -q are antipodes.
  const Vec3 up = vec("sphere_point(quaternion(rotation([1, 1, 0], 1)))");
  const Vec3 down = vec("sphere_point(-quaternion(rotation([1, 1, 0], 1)))");
  EXPECT_LE((up + down).norm(), 1e-15);
  EXPECT_NEAR(up.z(), std::cos(0.5), 1e-15);
  EXPECT_LE((up - vec("sphere_point(rotation([1, 1, 0], 1))")).norm(), 1e-15);
}

TEST(QuaternionValues, ConjugateNormAndTheRotationOfAVector) {
  const std::string q = "quaternion(rotation([1, -2, 2], 1.1))";
  EXPECT_LE((quat(q + " * conj(" + q + ")") - Quaternion(1, 0, 0, 0)).norm(), 1e-15);
  EXPECT_NEAR(num("norm(" + q + ")"), 1.0, 1e-15);
  EXPECT_DOUBLE_EQ(num("norm(quaternion(3, [0, 4, 0]))"), 5.0);
  // eq. 7.115-7.117: q p(x) q^-1 = [0, R(q) x].
  const Quaternion turned = quat(q + " * quaternion(0, [0.3, 1, -2]) * conj(" + q + ")");
  const Vec3 Rx = vec("rotation([1, -2, 2], 1.1) * [0.3, 1, -2]");
  EXPECT_NEAR(turned(0), 0.0, 1e-15);
  EXPECT_LE((turned.tail<3>() - Rx).norm(), 1e-14);
  EXPECT_DOUBLE_EQ(num(q + "[0]"), quat(q)(0));
  EXPECT_DOUBLE_EQ(num("(2 * quaternion(1, [2, 3, 4]) - quaternion(1, [0, 0, 0]) / 2)[3]"), 8.0);
}

TEST(EigenOfR, EigenvaluesAreOneAndCosPlusMinusISin) {
  for (const auto& [a, b] : kRotationPairs) {
    for (const std::string& R : {a, b}) {
      const Mat3 E = mat("eigenvalues(" + R + ")");
      const double theta = num("angle(" + R + ")");
      EXPECT_EQ(Vec3(E.row(0)), Vec3(1, 0, 0)) << R;
      EXPECT_NEAR(E(1, 0), std::cos(theta), 1e-15) << R;
      EXPECT_NEAR(E(1, 1), std::sin(theta), 1e-15) << R;
      EXPECT_EQ(E(2, 0), E(1, 0));
      EXPECT_EQ(E(2, 1), -E(1, 1));
      // The characteristic polynomial of eq. 5.15 vanishes at lambda2:
      // lambda^3 - trace R (lambda^2 - lambda) - 1.
      const std::complex<double> l(E(1, 0), E(1, 1));
      const double trace = num("(" + R + ")[0, 0] + (" + R + ")[1, 1] + (" + R + ")[2, 2]");
      EXPECT_LE(std::abs(l * l * l - trace * (l * l - l) - 1.0), 1e-14) << R;
    }
  }
}

TEST(EigenOfR, EigenvectorsAreTheAxisAndAPlusMinusIB) {
  const std::string R = "rotation([1, 2, 2], 0.8)";
  const Mat3 E = mat("eigenvectors(" + R + ")");
  const Mat3 Rm = mat(R);
  EXPECT_LE((Rm * Vec3(E.row(0)) - Vec3(E.row(0))).norm(), 1e-15);
  EXPECT_LE((Vec3(E.row(0)) - Vec3(1, 2, 2) / 3).norm(), 1e-15);
  // R a = cos a - sin b and R b = sin a + cos b: R (a + i b) = e^(i theta) (a + i b).
  const Vec3 a = E.row(1), b = E.row(2);
  EXPECT_LE((Rm * a - (std::cos(0.8) * a - std::sin(0.8) * b)).norm(), 1e-15);
  EXPECT_LE((Rm * b - (std::sin(0.8) * a + std::cos(0.8) * b)).norm(), 1e-15);
}

TEST(Elements, OfVectorsAndMatrices) {
  EXPECT_EQ(num("[4, 5, 6][1]"), 5);
  EXPECT_EQ(num("[[1, 2, 3], [4, 5, 6], [7, 8, 9]][2, 0]"), 7);
  EXPECT_EQ(vec("[[1, 2, 3], [4, 5, 6], [7, 8, 9]][1]"), Vec3(4, 5, 6));
  EXPECT_EQ(num("[[1, 2, 3], [4, 5, 6], [7, 8, 9]][1][2]"), 6);
  EXPECT_EQ(num("rotation2d(pi / 2)[1, 0]"), 1);
}

TEST(Elements, Refusals) {
  auto message = [](const std::string& s) {
    try {
      eval(s);
    } catch (const SceneError& e) {
      return e.formatted();
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message("[4, 5, 6][3]"), "f.yaml:3:20: error: an index is a whole number from 0 to 2, this is 3.000000 in '[4, 5, 6][3]'");
  EXPECT_EQ(message("[4, 5, 6][0.5]"), "f.yaml:3:20: error: an index is a whole number from 0 to 2, this is 0.500000 in '[4, 5, 6][0.5]'");
  EXPECT_EQ(message("pi[0]"), "f.yaml:3:12: error: only a vector, a quaternion or a matrix has elements; this is a number in 'pi[0]'");
  EXPECT_EQ(message("[1, 2, 3][0, 1]"), "f.yaml:3:21: error: expected ']' in '[1, 2, 3][0, 1]'");
  EXPECT_EQ(message("rotation(quaternion(1, [1, 0, 0]))"),
            "f.yaml:3:10: error: rotation needs a unit quaternion (eq. 7.53); this one has norm 1.414214 in "
            "'rotation(quaternion(1, [1, 0, 0]))'");
  EXPECT_EQ(message("sphere_point(quaternion(rotation(ez, 1)))"),
            "f.yaml:3:10: error: sphere_point: the sphere of Fig. 7.2 shows quaternions with q4 = 0 (axes in the xy plane) "
            "in 'sphere_point(quaternion(rotation(ez, 1)))'");
  EXPECT_EQ(message("eigenvectors(rotation(ez, 0))"),
            "f.yaml:3:10: error: eigenvectors: every vector is an eigenvector of the identity (§ 25): it has no axis to "
            "single out in 'eigenvectors(rotation(ez, 0))'");
  EXPECT_EQ(message("quaternion([1, 0, 0])"),
            "f.yaml:3:10: error: quaternion takes a rotation matrix, or a scalar part and a vector part; found a vector in "
            "'quaternion([1, 0, 0])'");
  EXPECT_EQ(message("quaternion(ez, 1) + 1"), "f.yaml:3:10: error: expected a number, found a vector in 'quaternion(ez, 1) + 1'");
  EXPECT_EQ(message("conj([1, 0, 0])"), "f.yaml:3:10: error: conj needs a quaternion, found a vector in 'conj([1, 0, 0])'");
}

TEST(Labels, ShowQuaternionsAndElements) {
  Environment env;
  EXPECT_EQ(with_numbers("q = {= quaternion(rotation(ex, pi / 2)) : .4f}", env, Position{"f.yaml", 1, 1}),
            "q = (0.7071, 0.7071, 0.0000, 0.0000)");
  EXPECT_EQ(with_numbers("r_{12} = {= rotation(ez, pi / 2)[0, 1]}", env, Position{"f.yaml", 1, 1}), "r_{12} = -1");
}

TEST(UserFunctions, InExpressionsCurvesAndLoops) {
  const Figure f = load_scene_text(
      "let:\n"
      "  circle(t): 'cos(t) * ex + sin(t) * ey'\n"
      "  fact(n): 'if(n <= 1, 1, n * fact(n - 1))'\n"
      "  turn(R, v): 'R * v'\n"
      "  a: 'fact(5)'\n"
      "  P: {point: 'circle(pi / 2)'}\n"
      "draw:\n"
      "  - point: 'turn(rotation(ez, pi), circle(0))'\n"
      "  - curve: {point: 'circle(s) + [0, 0, s]', over: {s: [0, 1]}}\n",
      kFile);
  EXPECT_EQ(f.objects.size(), 2u);
  EXPECT_EQ(std::get<double>(*f.objects[0].second.field("value")), 120.0);
  EXPECT_LE((std::get<Vec3>(*f.objects[1].second.field("value")) - Vec3(0, 1, 0)).norm(), 1e-15);
  ASSERT_EQ(f.panels[0].points.size(), 1u);
  EXPECT_LE((f.panels[0].points[0].at - Vec3(-1, 0, 0)).norm(), 1e-15);
  ASSERT_FALSE(f.panels[0].lines.empty());
  EXPECT_LE((f.panels[0].lines[0].points.back() - Vec3(std::cos(1), std::sin(1), 1)).norm(), 1e-12);
}

TEST(UserFunctions, Refusals) {
  EXPECT_EQ(refusal("let:\n  sin(t): 't'\ndraw:\n  - point: [0, 0]\n"),
            kFile + ":2:3: error: 'sin' is a function of the language; name yours otherwise");
  EXPECT_EQ(refusal("let:\n  f(t): 't'\n  f(u): 'u'\ndraw:\n  - point: [0, 0]\n"), kFile + ":3:3: error: 'f' is defined twice");
  EXPECT_EQ(refusal("let:\n  f(t, t): 't'\ndraw:\n  - point: [0, 0]\n"), kFile + ":2:3: error: the parameter 't' is named twice");
  EXPECT_EQ(refusal("let:\n  f(1): '2'\ndraw:\n  - point: [0, 0]\n"),
            kFile + ":2:3: error: a function's parameters are names, f(t) or f(a, b); '1' is not one");
  EXPECT_EQ(refusal("let:\n  f(t): 't * ex'\ndraw:\n  - point: 'f(1, 2)'\n"),
            kFile + ":4:13: error: f takes 1 argument in 'f(1, 2)'");
  // An error in the body is reported where the body stands.
  EXPECT_EQ(refusal("let:\n  f(t): 't / (t - 1) * ex'\ndraw:\n  - point: 'f(1)'\n"),
            kFile + ":2:12: error: division by zero in 't / (t - 1) * ex'");
  EXPECT_NE(refusal("let:\n  f(t): 'f(t)'\ndraw:\n  - point: 'f(1)'\n").find(":2:10: error: expression nested deeper than"),
            std::string::npos);  // a function that calls itself without end
}

TEST(ColourExpressions, HsvMixAndPalette) {
  const Figure f = load_scene_text(
      "draw:\n"
      "  - for: {k: range(3)}\n"
      "    draw:\n"
      "      - vector: [1, 0, 0]\n"
      "        color: 'hsv(k / 3, 1, 1)'\n"
      "  - vector: [0, 1, 0]\n"
      "    color: 'mix(black, #ffffff, 0.25)'\n"
      "  - vector: [0, 0, 1]\n"
      "    color: 'palette(8)'\n",
      kFile);
  const auto& arrows = f.panels[0].arrows;
  ASSERT_EQ(arrows.size(), 5u);
  auto rgb = [](const Color& c) { return Vec3(c.r, c.g, c.b); };
  EXPECT_LE((rgb(arrows[0].color) - Vec3(1, 0, 0)).norm(), 1e-6);  // h = 0: red
  EXPECT_LE((rgb(arrows[1].color) - Vec3(0, 1, 0)).norm(), 1e-6);  // h = 1/3: green
  EXPECT_LE((rgb(arrows[2].color) - Vec3(0, 0, 1)).norm(), 1e-6);  // h = 2/3: blue
  EXPECT_LE((rgb(arrows[3].color) - Vec3(0.25, 0.25, 0.25)).norm(), 1e-6);
  const Color red = load_scene_text("draw:\n  - vector: [1, 0, 0]\n    color: red\n", kFile).panels[0].arrows[0].color;
  EXPECT_EQ(rgb(arrows[4].color), rgb(red));  // palette(8) cycles to palette(1), red
}

TEST(ColourExpressions, Refusals) {
  EXPECT_EQ(refusal("draw:\n  - vector: [1, 0, 0]\n    color: 'hsv(0, 2, 1)'\n"),
            kFile + ":3:20: error: a saturation is a number from 0 to 1, this is 2.000000");
  EXPECT_EQ(refusal("draw:\n  - vector: [1, 0, 0]\n    color: 'mix(blue, rde, 0.5)'\n"),
            kFile + ":3:23: error: unknown colour 'rde'; did you mean 'red'?");
  EXPECT_EQ(refusal("draw:\n  - vector: [1, 0, 0]\n    color: 'hvs(0, 1, 1)'\n"),
            kFile + ":3:13: error: unknown colour function 'hvs'; did you mean 'hsv'?");
  EXPECT_EQ(refusal("draw:\n  - vector: [1, 0, 0]\n    color: 'palette(0.5)'\n"),
            kFile + ":3:21: error: palette(k) takes a whole number k, this is 0.500000");
  EXPECT_EQ(refusal("draw:\n  - vector: [1, 0, 0]\n    color: 'mix(blue, red)'\n"), kFile + ":3:13: error: mix takes 3 arguments");
}

TEST(When, AnItemIsDrawnOnlyWhereItsConditionHolds) {
  const Figure f = load_scene_text(
      "draw:\n"
      "  - for: {k: range(4)}\n"
      "    draw:\n"
      "      - vector: '[1 / k, 0, 0]'\n"
      "        when: 'k != 0'\n"
      "      - point: [0, 0, 0]\n"
      "        when: 'k % 2 == 1'\n",
      kFile);
  EXPECT_EQ(f.panels[0].arrows.size(), 3u);  // k = 1, 2, 3: 1 / k is never read at k = 0
  EXPECT_EQ(f.panels[0].points.size(), 2u);  // k = 1, 3
  EXPECT_EQ(refusal("draw:\n  - vector: [1, 0, 0]\n    when: ex\n"), kFile + ":3:11: error: expected a number, found a vector");
}

TEST(ObjectKinds, HintsFromTheTable) {
  EXPECT_EQ(refusal("let:\n  m: {translation: [1, 0, 0]}\n"),
            kFile + ":2:7: error: unknown object 'translation'; a translation is a motion: {motion: 'translation([1, 0, 0])'}");
  EXPECT_EQ(refusal("let:\n  q: {quaternoin: [1, 0, 0, 0]}\n"),
            kFile + ":2:7: error: unknown object 'quaternoin'; a quaternion is a way to write a rotation: "
                    "{rotation: {quaternion: [q1, q2, q3, q4]}}");
}

}  // namespace
}  // namespace geofig::scene
