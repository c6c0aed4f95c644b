// Euler angles in all twelve sequences, intrinsic and extrinsic, against an
// independent computation (Eigen's AngleAxis products), round trips away from
// and at gimbal lock; slerp's endpoints and constant angular speed.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "geometry/euler_angles.h"
#include "geometry/quaternion.h"
#include "geometry/rotation.h"
#include "test_support.h"

namespace geofig::geometry {
namespace {

using test::kPi;
using test::near;

const char* const kSequences[] = {"xyz", "yzx", "zxy", "xzy", "zyx", "yxz", "xyx", "xzx", "yxy", "yzy", "zxz", "zyz"};

Mat3 eigen_turn(int axis, double angle) { return Eigen::AngleAxisd(angle, Vec3::Unit(axis)).toRotationMatrix(); }

TEST(EulerAngles, MatricesAreTheProductsOfAxisTurns) {
  test::Random r(5);
  for (const char* name : kSequences) {
    for (bool intrinsic : {true, false}) {
      const auto s = parse_euler_sequence(name, intrinsic);
      ASSERT_TRUE(s) << name;
      for (int n = 0; n < 20; ++n) {
        const std::array<double, 3> a{r.uniform(-kPi, kPi), r.uniform(-kPi, kPi), r.uniform(-kPi, kPi)};
        const Mat3 A = eigen_turn(s->axes[0], a[0]), B = eigen_turn(s->axes[1], a[1]), C = eigen_turn(s->axes[2], a[2]);
        // Intrinsic: each turn about the axes already turned = post-multiplied;
        // extrinsic: each about the fixed axes = pre-multiplied.
        const Mat3 expected = intrinsic ? Mat3(A * B * C) : Mat3(C * B * A);
        EXPECT_TRUE(near(rotation_from_euler(*s, a), expected)) << name << (intrinsic ? " intrinsic" : " extrinsic");
      }
    }
  }
}

TEST(EulerAngles, RoundTripAwayFromGimbalLock) {
  test::Random r(6);
  for (const char* name : kSequences) {
    for (bool intrinsic : {true, false}) {
      const auto s = parse_euler_sequence(name, intrinsic);
      const bool proper = s->axes[0] == s->axes[2];
      for (int n = 0; n < 50; ++n) {
        const std::array<double, 3> a{r.uniform(-3.1, 3.1), proper ? r.uniform(0.05, kPi - 0.05) : r.uniform(-1.5, 1.5),
                                      r.uniform(-3.1, 3.1)};
        const EulerAngles e = euler_from_rotation(*s, rotation_from_euler(*s, a));
        EXPECT_FALSE(e.gimbal_lock);
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(e.angles[size_t(k)], a[size_t(k)], 1e-12) << name << " angle " << k;
      }
    }
  }
}

TEST(EulerAngles, AtGimbalLockTheRotationIsKept) {
  test::Random r(7);
  for (const char* name : kSequences) {
    for (bool intrinsic : {true, false}) {
      const auto s = parse_euler_sequence(name, intrinsic);
      const bool proper = s->axes[0] == s->axes[2];
      for (double b : proper ? std::vector<double>{0.0, kPi} : std::vector<double>{kPi / 2, -kPi / 2}) {
        const std::array<double, 3> a{r.uniform(-3, 3), b, r.uniform(-3, 3)};
        const Mat3 R = rotation_from_euler(*s, a);
        const EulerAngles e = euler_from_rotation(*s, R);
        EXPECT_TRUE(e.gimbal_lock) << name;
        EXPECT_NEAR(e.angles[1], b, 1e-12);
        EXPECT_TRUE(near(rotation_from_euler(*s, e.angles), R, 1e-12)) << name << " b " << b;
      }
    }
  }
}

TEST(EulerAngles, SequencesAreNamedByTheirAxes) {
  EXPECT_TRUE(parse_euler_sequence("ZYX", true));
  EXPECT_EQ(parse_euler_sequence("zxz", false)->axes, (std::array<int, 3>{2, 0, 2}));
  EXPECT_FALSE(parse_euler_sequence("zzx", true)) << "two turns about one axis in a row";
  EXPECT_FALSE(parse_euler_sequence("abc", true));
  EXPECT_FALSE(parse_euler_sequence("zy", true));
}

TEST(Slerp, EndpointsAndConstantAngularSpeed) {
  test::Random r(8);
  for (int n = 0; n < 100; ++n) {
    const Quaternion q0 = quaternion_from_angle_axis({r.uniform(-kPi, kPi), r.unit_vector()});
    const Quaternion q1 = quaternion_from_angle_axis({r.uniform(-kPi, kPi), r.unit_vector()});
    const Mat3 R0 = rotation_from_quaternion(q0), R1 = rotation_from_quaternion(q1);
    EXPECT_TRUE(near(rotation_from_quaternion(slerp(q0, q1, 0)), R0));
    EXPECT_TRUE(near(rotation_from_quaternion(slerp(q0, q1, 1)), R1));
    const double total = rotation_angle(R0.transpose() * R1);
    for (double t : {0.1, 0.25, 0.5, 0.8}) {
      const Mat3 Rt = rotation_from_quaternion(slerp(q0, q1, t));
      EXPECT_NEAR(rotation_angle(R0.transpose() * Rt), t * total, 1e-9) << "angle from the start grows linearly";
      // Equal steps turn by equal angles.
      const Mat3 Rs = rotation_from_quaternion(slerp(q0, q1, t + 0.1));
      EXPECT_NEAR(rotation_angle(Rt.transpose() * Rs), 0.1 * total, 1e-9);
    }
    // -q1 is the same rotation: slerp takes the shorter arc either way.
    EXPECT_TRUE(near(rotation_from_quaternion(slerp(q0, Quaternion(-q1), 0.3)), rotation_from_quaternion(slerp(q0, q1, 0.3))));
  }
}

}  // namespace
}  // namespace geofig::geometry
