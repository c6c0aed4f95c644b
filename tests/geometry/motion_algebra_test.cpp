// Composition, inversion and powers of motions against an independent
// computation: 4x4 homogeneous matrices built here with Eigen's Isometry3d.
#include <gtest/gtest.h>

#include <iomanip>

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

// The hard points of m^t: a small angle with a large t, and an angle below
// rotation_axis's 1e-12. References: the 4x4 homogeneous matrix H of the same
// doubles (cos and sin of the angle as the core rounds them), m^t =
// expm(t logm(H)) in mpmath at 50 digits:
//   import mpmath as mp; mp.mp.dps = 50; c, s = math.cos(a), math.sin(a)
//   H = mp.matrix([[c, -s, 0, 1], [s, c, 0, 0], [0, 0, 1, 0.5], [0, 0, 0, 1]])
//   mp.expm(t * mp.logm(H))[0:3, 3]
::testing::AssertionResult relatively_near(const Vec3& got, const Vec3& want, double tol) {
  if ((got - want).norm() <= tol * want.norm()) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << std::setprecision(17) << "got " << got.transpose() << ", want " << want.transpose();
}

TEST(MotionAlgebra, ScrewPowersOfSmallTurnsAtLargeT) {
  const Motion m{rotation_from_angle_axis({1.9e-4, Vec3::UnitZ()}), Vec3(1, 0, 0.5)};
  // a = 1.9e-4, t = 1000.5: t a / 2 = 0.095, where the series in the half
  // angle alone is off by 7e-7.
  EXPECT_TRUE(relatively_near(screw_power(m, 1000.5).o_prime,
                              Vec3(994.4941855819813118158639, 94.71452840683361153025751, 500.25), 1e-12));
  EXPECT_TRUE(relatively_near(screw_power(m, 3.0).o_prime,
                              Vec3(2.999999909750000942751441, 0.000569999989711500084972545, 1.5), 1e-14));
  EXPECT_TRUE(relatively_near(screw_power(m, 0.5).o_prime,
                              Vec3(0.4999999999999999991814847, -0.00002375000001786197962691658, 0.25), 1e-14));
  // a = 1e-13 (cos a rounds to 1): not a pure translation; o' keeps its 5e-8 across.
  const Motion tiny{rotation_from_angle_axis({1e-13, Vec3::UnitZ()}), Vec3(1, 0, 0.5)};
  const Vec3 o = screw_power(tiny, 1000.5).o_prime;
  EXPECT_TRUE(relatively_near(o, Vec3(1000.499999999999999998336, 4.99999875000000015186454e-8, 500.25), 1e-14));
  EXPECT_NEAR(o.y(), 4.99999875000000015186454e-8, 1e-12 * 5e-8) << "the small component, to 1e-12 of itself";
}

}  // namespace
}  // namespace geofig::geometry
