// Expressions of the scene language.
#include <gtest/gtest.h>

#include <numbers>

#include "scene/expression.h"

namespace geofig::scene {
namespace {

Environment env() {
  Environment e;
  e.params["t"] = 0.5;
  Record b;
  b.kind = "basis";
  b.set("b1", Vec3(1, 0, 0));
  b.set("b2", Vec3(1, 1, 0));
  e.objects["beta"] = b;
  Record p;
  p.kind = "point";
  p.main = "value";
  p.set("value", Vec3(1, 2, 3));
  e.objects["x"] = p;
  return e;
}

Value eval(const std::string& s) { return evaluate(s, env(), Position{"f.yaml", 3, 10}); }
double num(const std::string& s) { return std::get<double>(eval(s)); }
Vec3 vec(const std::string& s) { return std::get<Vec3>(eval(s)); }

SceneError error(const std::string& s) {
  try {
    eval(s);
  } catch (const SceneError& e) {
    return e;
  }
  ADD_FAILURE() << s << " was accepted";
  return SceneError({}, "");
}

// Whether evaluating `s` is refused with a message that contains `words`.
::testing::AssertionResult refused(const std::string& s, const std::string& words) {
  const std::string m = error(s).message();
  if (m.find(words) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << s << ": " << m;
}

TEST(Expression, Numbers) {
  EXPECT_DOUBLE_EQ(num("pi/3"), std::numbers::pi / 3);
  EXPECT_DOUBLE_EQ(num("30 deg"), std::numbers::pi / 6);
  EXPECT_DOUBLE_EQ(num("2*cos(t)"), 2 * std::cos(0.5));
  EXPECT_DOUBLE_EQ(num("-2^2"), -4);
  EXPECT_DOUBLE_EQ(num("(1 + 2) * 3 - 4 / 2"), 7);
  EXPECT_DOUBLE_EQ(num("atan2(1, 1)"), std::numbers::pi / 4);
}

TEST(Expression, VectorsAndPaths) {
  EXPECT_EQ(std::get<Vec2>(eval("[1, 2]")), Vec2(1, 2));  // a vector of the plane
  EXPECT_EQ(vec("[1, 2] + ez"), Vec3(1, 2, 1));             // in space: z = 0
  EXPECT_EQ(vec("beta.b1 + 0.5*beta.b2"), Vec3(1.5, 0.5, 0));
  EXPECT_EQ(vec("x"), Vec3(1, 2, 3));  // a point stands for its position
  EXPECT_DOUBLE_EQ(num("x.y"), 2);     // and has components
  EXPECT_DOUBLE_EQ(num("beta.b2.y"), 1);
  EXPECT_EQ(vec("cross(ex, ey)"), Vec3(0, 0, 1));
  EXPECT_DOUBLE_EQ(num("dot(beta.b2, beta.b2)"), 2);
  EXPECT_DOUBLE_EQ(num("norm([3, 4, 0])"), 5);
  // components of any vector value, not only of names
  EXPECT_DOUBLE_EQ(num("(x - beta.b2).y"), 1);
  EXPECT_DOUBLE_EQ(num("cross(ex, ey).z"), 1);
  EXPECT_DOUBLE_EQ(num("[4, 5, 6].z + 1"), 7);
  EXPECT_EQ(std::get<Vec2>(eval("[-(x - beta.b1).y, (x - beta.b1).x]")), Vec2(-2, 0));
  EXPECT_DOUBLE_EQ(num("(2 * x).z^2"), 36);
}

TEST(Expression, ErrorsNameTheColumnAndSuggest) {
  const SceneError e = error("2 * betta.b1");
  EXPECT_EQ(e.at().line, 3);
  EXPECT_EQ(e.at().column, 14);  // 10 + the offset of 'betta'
  EXPECT_NE(e.message().find("'betta' is not defined; did you mean 'beta'?"), std::string::npos) << e.message();
  EXPECT_TRUE(refused("beta.b4", "has no field 'b4'; did you mean 'b1'?"));
  EXPECT_TRUE(refused("sinn(1)", "did you mean 'sin'?"));
  EXPECT_TRUE(refused("1e999", "not finite"));
  EXPECT_TRUE(refused(".nan", "not a number"));
  EXPECT_TRUE(refused("1/0", "division by zero"));
  EXPECT_TRUE(refused("sqrt(-1)", "not a finite number"));
  EXPECT_TRUE(refused("beta.b1 * beta.b2", "use dot or cross"));
  EXPECT_TRUE(refused("[1, 2, 3, 4]", "2 or 3 coordinates"));
  EXPECT_EQ(error("beta").message().rfind("'beta' is basis; name one of its fields", 0), 0u);
  EXPECT_TRUE(refused("(1 + 2).x", "only a vector has components x, y and z"));
  EXPECT_TRUE(refused("(x).w", "only a vector has components x, y and z"));
}

// Each expression and the number it is, or the words of its refusal.
struct Evaluates { const char* expression; double value; const char* why = ""; };
struct Refuses { const char* expression; const char* words; };

void check(std::initializer_list<Evaluates> values, std::initializer_list<Refuses> refusals) {
  for (const Evaluates& e : values) EXPECT_DOUBLE_EQ(num(e.expression), e.value) << e.expression << " " << e.why;
  for (const Refuses& r : refusals) EXPECT_TRUE(refused(r.expression, r.words));
}

TEST(Expression, RoundingAndRemainders) {
  check({{"7 % 3", 1},
         {"-1 % 3", 2, "the sign of the divisor, so that k % n cycles for negative k"},
         {"mod(-7, 3)", 2},
         {"mod(7.5, -2)", -0.5},
         {"2 * 7 % 4", 2, "% binds as * and / do, left to right"},
         {"1 + 7 % 4", 4},
         {"floor(-2.5)", -3},
         {"ceil(-2.5)", -2},
         {"round(2.5)", 3},
         {"round(-2.5)", -3},
         {"sign(-0.2) + 10 * sign(0) + 100 * sign(t)", 99},
         {"clamp(t, 0, 0.25)", 0.25},
         {"clamp(-4, -1, 1)", -1}},
        {{"5 % 0", "remainder of a division by zero"},
         {"clamp(1, 2, 0)", "needs lo <= hi"},
         {"ex % 2", "expected a number, found a vector"},
         {"flor(1.5)", "did you mean 'floor'?"}});
}

// Invertibility by condition, not determinant (which scales as s^3).
TEST(Expression, InverseIsScaleFree) {
  const Mat3 small = std::get<Mat3>(eval("inverse([[1e-4, 0, 0], [0, 1e-4, 0], [0, 0, 1e-4]])"));
  EXPECT_DOUBLE_EQ(small(0, 0), 1e4);
  const Mat3 huge = std::get<Mat3>(eval("inverse([[1e200, 0, 0], [0, 1e200, 0], [0, 0, 1e200]])"));
  EXPECT_DOUBLE_EQ(huge(2, 2), 1e-200);
  EXPECT_DOUBLE_EQ(std::get<Mat3>(eval("[[1e-4, 0, 0], [0, 2e-4, 0], [0, 0, 1e-4]]^-2"))(1, 1), 2.5e7);
  const SceneError e = error("inverse([[1, 0, 0], [0, 1, 0], [0, 0, 1e-17]])");
  EXPECT_NE(e.message().find("inverse: the matrix is singular to working precision: its condition number is 1e+17, above 1e+10"),
            std::string::npos) << e.message();
  EXPECT_TRUE(refused("[[1, 0, 0], [0, 1, 0], [0, 0, 0]]^-1", "a negative power: the matrix is singular"));
}

TEST(Expression, DidYouMeanPrefersTheScenesOwnNames) {
  Environment e = env();
  e.params["phi"] = 1;
  e.params["k"] = 2;  // as a loop variable is
  Record h;
  h.kind = "point";
  h.main = "value";
  h.set("value", Vec3(0, 0, 0));
  e.objects["h"] = h;
  auto message = [&](const std::string& s) {
    try {
      evaluate(s, e, Position{"f.yaml", 1, 1});
    } catch (const SceneError& err) {
      return err.message();
    }
    return std::string("accepted");
  };
  EXPECT_NE(message("2 * ph").find("did you mean 'phi'?"), std::string::npos) << message("2 * ph");
  EXPECT_NE(message("j + 1").find("did you mean 'k'?"), std::string::npos) << message("j + 1");
}

TEST(Expression, ComparisonsAndConditions) {
  check({{"t < 1", 1},
         {"t >= 1", 0},
         {"1 + 1 == 2", 1, "+ binds tighter than =="},
         {"7 % 2 != 0", 1},
         {"(2 <= 2) + (3 > 2) + (2 > 3)", 2},
         {"if(t > 0.25, 10, 20)", 10},
         {"if(t > 0.75, 10, 20)", 20},
         {"if(0, 1 / 0, 3)", 3, "the branch not taken is not evaluated"},
         {"if(1, 4, sqrt(-1))", 4},
         {"2 * if(t, min(1, 2), (3)) + 1", 3}},
        {{"1 < 2 < 3", "comparisons do not chain"},
         {"if(1, 2)", "if takes 3 arguments"},
         {"if(1, 2, 3, 4)", "if takes 3 arguments"},
         {"if(ex, 2, 3)", "expected a number, found a vector"},
         {"ex < 1", "expected a number, found a vector"}});
  EXPECT_EQ(std::get<Vec2>(eval("if(t == 0.5, [1, 2], ex)")), Vec2(1, 2)) << "branches are any values";
}

TEST(Expression, TranslationIsAMotion) {
  const Motion m = std::get<Motion>(eval("translation([1, 2, 3])"));
  EXPECT_EQ(m.R, Mat3::Identity());
  EXPECT_EQ(m.o_prime, Vec3(1, 2, 3));
  EXPECT_EQ(vec("translation(ex) * x"), Vec3(2, 2, 3));
  EXPECT_EQ(vec("(translation(ey) * translation(ex))^3 * origin"), Vec3(3, 3, 0));
  EXPECT_TRUE(refused("translation(2)", "translation needs a vector"));
}

}  // namespace
}  // namespace geofig::scene
