// Composition, inversion and powers of motions against an independent
// computation: 4x4 homogeneous matrices built here with Eigen's Isometry3d.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "geometry/axis_of_motion.h"
#include "geometry/motion_algebra.h"
#include "test_support.h"

namespace geofig::geometry {
namespace {

using test::near;

Eigen::Isometry3d homogeneous(const Motion& m) {
  Eigen::Isometry3d h = Eigen::Isometry3d::Identity();
  h.linear() = m.R;
  h.translation() = m.o_prime;
  return h;
}

::testing::AssertionResult same(const Motion& a, const Eigen::Isometry3d& h, double tol = 1e-12) {
  if (!near(a.R, h.linear(), tol)) return near(a.R, h.linear(), tol);
  return near(a.o_prime, Vec3(h.translation()), tol);
}

std::vector<Motion> motions() {
  std::vector<Motion> out;
  test::Random r(11);
  for (const AngleAxis& aa : test::battery(60)) {
    out.push_back(Motion{rotation_from_angle_axis(aa), r.vector()});
  }
  out.push_back(Motion{Mat3::Identity(), Vec3(1, 2, 3)});   // a pure translation
  out.push_back(Motion{Mat3::Identity(), Vec3::Zero()});    // the identity
  return out;
}

TEST(MotionAlgebra, ComposeIsTheProductOfHomogeneousMatrices) {
  const auto ms = motions();
  for (size_t i = 0; i + 1 < ms.size(); ++i) {
    EXPECT_TRUE(same(compose(ms[i + 1], ms[i]), homogeneous(ms[i + 1]) * homogeneous(ms[i]))) << i;
    const Vec3 x(0.3, -1.1, 2.0);
    EXPECT_TRUE(near(alibi(compose(ms[i + 1], ms[i]), x), alibi(ms[i + 1], alibi(ms[i], x)))) << "m2 after m1, eq. 4.7 twice";
  }
}

TEST(MotionAlgebra, InverseUndoesTheMotion) {
  for (const Motion& m : motions()) {
    EXPECT_TRUE(same(inverse(m), homogeneous(m).inverse()));
    EXPECT_TRUE(same(compose(inverse(m), m), Eigen::Isometry3d::Identity()));
    const Vec3 x(1.5, 0.2, -0.7);
    EXPECT_TRUE(near(alibi(inverse(m), alibi(m, x)), x));
    EXPECT_TRUE(near(alibi(inverse(m), x), alias_to_beta_prime(m, x))) << "the alias of eq. 4.5";
  }
}

TEST(MotionAlgebra, WholePowersAreRepeatedComposition) {
  for (const Motion& m : motions()) {
    Eigen::Isometry3d h = Eigen::Isometry3d::Identity();
    for (long k = 0; k <= 7; ++k) {
      EXPECT_TRUE(same(power(m, k), h, 1e-11)) << "k = " << k;
      EXPECT_TRUE(same(power(m, -k), h.inverse(), 1e-11)) << "k = " << -k;
      h = homogeneous(m) * h;
    }
  }
}

TEST(MotionAlgebra, ScrewPowersInterpolateAlongTheAxisOfMotion) {
  for (const Motion& m : motions()) {
    const AxisOfMotion a = axis_of_motion(m);
    if (a.angle > test::kPi - 1e-6) continue;  // at pi the half turn has two square roots
    for (long k : {0L, 1L, 2L, 3L, -1L}) EXPECT_TRUE(same(screw_power(m, double(k)), homogeneous(power(m, k)), 1e-12)) << k;
    const Motion half = screw_power(m, 0.5);
    EXPECT_TRUE(same(compose(half, half), homogeneous(m), 1e-12)) << "two half steps are the motion";
    // Every point moves along a helix about the axis: its distance from the axis stays.
    if (a.angle < 1e-3) continue;  // the axis of a tiny turn is far away and ill-conditioned to find
    const Vec3 x(0.4, -0.3, 1.2);
    auto distance = [&](const Vec3& p) {
      const Vec3 d = p - a.point;
      return (d - d.dot(a.direction) * a.direction).norm();
    };
    for (double t : {0.1, 0.37, 1.5, 2.9}) EXPECT_NEAR(distance(alibi(screw_power(m, t), x)), distance(x), 1e-9);
  }
}

}  // namespace
}  // namespace geofig::geometry
