// Chapter 6: the axis of motion in all four cases of § 29.
#include "geometry/angle_axis.h"
#include "geometry/axis_of_motion.h"
#include "test_support.h"

namespace geofig::geometry {
namespace {
using test::near;

Motion motion(const AngleAxis& aa, const Vec3& o) { return *make_motion(rotation_from_angle_axis(aa), o); }

// Points x on the axis satisfy z - y = y - x with y = m(x), z = m(y) (eq. 6.1).
void expect_axis_properties(const Motion& m, const AxisOfMotion& a) {
  for (double s : {-2.0, 0.0, 0.7, 3.0}) {
    const Vec3 x = a.point + s * a.direction;
    const Vec3 y = alibi(m, x), z = alibi(m, y);
    EXPECT_TRUE(near(Vec3(z - y), Vec3(y - x), 1e-9));
    // x stays on the line a after the motion: m(x) - x is along a.
    EXPECT_NEAR((y - x).cross(a.direction).norm(), 0.0, 1e-9);
    EXPECT_NEAR((y - x).dot(a.direction), a.translation, 1e-9);
  }
}

TEST(AxisOfMotion, CaseIdentity) {
  const auto a = axis_of_motion(motion({0.0, Vec3::UnitZ()}, Vec3::Zero()));
  EXPECT_EQ(a.kind, AxisOfMotionCase::identity);
}

TEST(AxisOfMotion, CasePureTranslation) {
  const Motion m = motion({0.0, Vec3::UnitZ()}, Vec3(1, 2, 2));
  const auto a = axis_of_motion(m);
  EXPECT_EQ(a.kind, AxisOfMotionCase::pure_translation);
  EXPECT_TRUE(near(a.direction, Vec3(1, 2, 2) / 3.0, 1e-15));
  EXPECT_NEAR(a.translation, 3.0, 1e-15);
  expect_axis_properties(m, a);
}

TEST(AxisOfMotion, CaseRotationAboutOrigin) {
  const Motion m = motion({1.1, Vec3(1, 1, 0).normalized()}, Vec3::Zero());
  const auto a = axis_of_motion(m);
  EXPECT_EQ(a.kind, AxisOfMotionCase::rotation_about_origin);
  EXPECT_TRUE(near(a.point, Vec3::Zero(), 1e-12));
  EXPECT_NEAR(a.translation, 0.0, 1e-15);
  expect_axis_properties(m, a);
}

TEST(AxisOfMotion, CasePureRotationOffTheOrigin) {
  // o' perpendicular to the rotation axis is in the span of R - I (case iii).
  const Motion m = motion({test::kPi / 2, Vec3::UnitZ()}, Vec3(2, 0, 0));
  const auto a = axis_of_motion(m);
  EXPECT_EQ(a.kind, AxisOfMotionCase::pure_rotation);
  EXPECT_NEAR(a.translation, 0.0, 1e-12);
  // A quarter turn about z taking the origin to (2, 0, 0) turns about (1, 1):
  // R (1, 1) + (2, 0) = (-1, 1) + (2, 0) = (1, 1).
  EXPECT_TRUE(near(a.point, Vec3(1, 1, 0), 1e-12));
  expect_axis_properties(m, a);
}

TEST(AxisOfMotion, CaseScrewFigure62) {
  test::Random r(8);
  for (int i = 0; i < 100; ++i) {
    const Motion m = motion({r.uniform(0.05, 3.1), r.unit_vector()}, r.vector());
    const auto a = axis_of_motion(m);
    ASSERT_EQ(a.kind, AxisOfMotionCase::screw);
    expect_axis_properties(m, a);
    // a is parallel to the rotation axis r (§ 31): R direction = direction.
    EXPECT_TRUE(near(Vec3(m.R * a.direction), a.direction, 1e-9));
    // P lies in sigma (perpendicular to r through O); P' = R P also lies in sigma.
    EXPECT_NEAR(a.point.dot(a.direction), 0.0, 1e-9);
    EXPECT_NEAR(a.P_rotated.dot(a.direction), 0.0, 1e-9);
    // o' = o'_r + o'_sigma with o'_r along r and o'_sigma in sigma.
    EXPECT_TRUE(near(Vec3(a.o_prime_r + a.o_prime_sigma), m.o_prime, 1e-12));
    EXPECT_NEAR(a.o_prime_sigma.dot(a.direction), 0.0, 1e-12);
    // P'' = P' + o' is back on a, displaced by the translation along a.
    EXPECT_TRUE(near(a.P_moved, Vec3(a.point + a.translation * a.direction), 1e-9));
    // P and P' are equally far from O: P' is P rotated in sigma.
    EXPECT_NEAR(a.point.norm(), a.P_rotated.norm(), 1e-9);
  }
}

}  // namespace
}  // namespace geofig::geometry
