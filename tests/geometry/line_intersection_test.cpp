// Where two lines meet (§ 3.1): the step of the ruler constructions.
#include "geometry/line_intersection.h"

#include <cmath>

#include "test_support.h"

namespace geofig::geometry {
namespace {

TEST(LineIntersection, ProductOfGeometricScalarsBySimilarTriangles) {
  // Fig. 3.2(b): 1 and b on one line through 0, a on another at an acute
  // angle; the parallel to (1, a) through b meets the line of a at ab.
  const Vec3 zero(0, 0, 0), along_one(1, 0, 0), along_a(std::cos(0.6), std::sin(0.6), 0);
  for (const double a : {0.5, 1.0, 1.7}) {
    for (const double b : {0.25, 1.0, 2.3}) {
      const Vec3 one = zero + along_one, a_end = zero + a * along_a, b_end = zero + b * along_one;
      const auto ab = intersect(Line{b_end, a_end - one}, Line{zero, along_a});
      ASSERT_TRUE(ab.ok()) << ab.error().message;
      EXPECT_NEAR((ab->point - zero).norm(), a * b, 1e-12) << a << " " << b;
      EXPECT_NEAR(ab->t, a * b, 1e-12);
      EXPECT_NEAR(ab->s, b, 1e-12);  // from b along (a - 1): b (a_end - one) + b one = b a_end
    }
  }
}

TEST(LineIntersection, LinesOfSpaceThatMeet) {
  test::Random r(11);
  for (int i = 0; i < 50; ++i) {
    const Vec3 x = r.vector(), u = r.vector(), v = r.vector();
    const Vec3 p = x - 0.7 * u, q = x + 1.3 * v;
    const auto m = intersect(Line{p, u}, Line{q, v});
    ASSERT_TRUE(m.ok()) << m.error().message;
    EXPECT_TRUE(test::near(m->point, x, 1e-9));
    EXPECT_NEAR(m->s, 0.7, 1e-9);
    EXPECT_NEAR(m->t, -1.3, 1e-9);
  }
}

TEST(LineIntersection, RefusesParallelSkewAndDegenerateLines) {
  const Line x_axis{Vec3(0, 0, 0), Vec3(1, 0, 0)};
  const auto parallel = intersect(x_axis, Line{Vec3(0, 1, 0), Vec3(-2, 0, 0)});
  ASSERT_FALSE(parallel.ok());
  EXPECT_EQ(parallel.error().message, "the two lines are parallel: they do not meet in one point");
  EXPECT_FALSE(intersect(x_axis, x_axis).ok()) << "one line twice has no single common point";
  const auto skew = intersect(x_axis, Line{Vec3(0, 0, 1), Vec3(0, 1, 0)});
  ASSERT_FALSE(skew.ok());
  EXPECT_EQ(skew.error().message, "the two lines are skew: they pass each other without meeting");
  const auto zero = intersect(x_axis, Line{Vec3(1, 1, 0), Vec3(0, 0, 0)});
  ASSERT_FALSE(zero.ok());
  EXPECT_EQ(zero.error().kind, ErrorKind::zero_vector);
}

}  // namespace
}  // namespace geofig::geometry
