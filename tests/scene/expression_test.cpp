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

TEST(Expression, Numbers) {
  EXPECT_DOUBLE_EQ(num("pi/3"), std::numbers::pi / 3);
  EXPECT_DOUBLE_EQ(num("30 deg"), std::numbers::pi / 6);
  EXPECT_DOUBLE_EQ(num("2*cos(t)"), 2 * std::cos(0.5));
  EXPECT_DOUBLE_EQ(num("-2^2"), -4);
  EXPECT_DOUBLE_EQ(num("(1 + 2) * 3 - 4 / 2"), 7);
  EXPECT_DOUBLE_EQ(num("atan2(1, 1)"), std::numbers::pi / 4);
}

TEST(Expression, VectorsAndPaths) {
  EXPECT_EQ(vec("[1, 2]"), Vec3(1, 2, 0));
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
  EXPECT_EQ(vec("[-(x - beta.b1).y, (x - beta.b1).x]"), Vec3(-2, 0, 0));
  EXPECT_DOUBLE_EQ(num("(2 * x).z^2"), 36);
}

TEST(Expression, ErrorsNameTheColumnAndSuggest) {
  const SceneError e = error("2 * betta.b1");
  EXPECT_EQ(e.at().line, 3);
  EXPECT_EQ(e.at().column, 14);  // 10 + the offset of 'betta'
  EXPECT_NE(e.message().find("'betta' is not defined; did you mean 'beta'?"), std::string::npos) << e.message();
  EXPECT_NE(error("beta.b4").message().find("has no field 'b4'; did you mean 'b1'?"), std::string::npos);
  EXPECT_NE(error("sinn(1)").message().find("did you mean 'sin'?"), std::string::npos);
  EXPECT_NE(error("1e999").message().find("not finite"), std::string::npos);
  EXPECT_NE(error(".nan").message().find("not a number"), std::string::npos);
  EXPECT_NE(error("1/0").message().find("division by zero"), std::string::npos);
  EXPECT_NE(error("sqrt(-1)").message().find("not a finite number"), std::string::npos);
  EXPECT_NE(error("beta.b1 * beta.b2").message().find("use dot or cross"), std::string::npos);
  EXPECT_NE(error("[1, 2, 3, 4]").message().find("2 or 3 coordinates"), std::string::npos);
  EXPECT_EQ(error("beta").message().rfind("'beta' is basis; name one of its fields", 0), 0u);
  EXPECT_NE(error("(1 + 2).x").message().find("only a vector has components x, y and z"), std::string::npos);
  EXPECT_NE(error("(x).w").message().find("only a vector has components x, y and z"), std::string::npos);
}

}  // namespace
}  // namespace geofig::scene
