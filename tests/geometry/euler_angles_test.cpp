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

// Near lock the middle angle comes from atan2 of its sine and cosine, so it
// reads back to rounding: 1e-8 short of pi/2 is not pi/2 (asin would give it).
TEST(EulerAngles, TheMiddleAngleNearLockKeepsItsDigits) {
  for (bool intrinsic : {true, false}) {
    const auto s = parse_euler_sequence("zyx", intrinsic);
    const std::array<double, 3> a{0.3, 1.5707963167948966, 0.4};
    const EulerAngles e = euler_from_rotation(*s, rotation_from_euler(*s, a));
    EXPECT_FALSE(e.gimbal_lock);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(e.angles[size_t(k)], a[size_t(k)], 1e-15) << "angle " << k;
  }
}

// At lock the last angle of the sequence is 0, extrinsic as intrinsic (the
// docs' convention and SciPy's Rotation.as_euler's). Reference, by hand:
// Rz(0.3) Ry(pi/2) Rx(0.4) = Ry(pi/2) [Ry(-pi/2) Rz(0.3) Ry(pi/2)] Rx(0.4),
// the bracket a turn about Ry(-pi/2) ez = -ex, Rx(-0.3); so the rotation is
// Ry(pi/2) Rx(0.1): extrinsic xyz (0.1, pi/2, 0), where c = 0.3, b = pi/2,
// a = 0.4 was given.
TEST(EulerAngles, AtLockTheLastAngleIsZeroExtrinsicToo) {
  const Mat3 R = eigen_turn(2, 0.3) * eigen_turn(1, kPi / 2) * eigen_turn(0, 0.4);
  const EulerAngles x = euler_from_rotation(*parse_euler_sequence("xyz", false), R);
  EXPECT_TRUE(x.gimbal_lock);
  EXPECT_NEAR(x.angles[0], 0.1, 1e-12);
  EXPECT_NEAR(x.angles[1], kPi / 2, 1e-12);
  EXPECT_EQ(x.angles[2], 0.0);
  // The same rotation read intrinsically, z-y'-x'': (0.3, pi/2, 0.4) is at
  // lock too and keeps its first angle, 0.3 - 0.4 = -0.1, with c = 0.
  const EulerAngles z = euler_from_rotation(*parse_euler_sequence("zyx", true), R);
  EXPECT_TRUE(z.gimbal_lock);
  EXPECT_NEAR(z.angles[0], -0.1, 1e-12);
  EXPECT_EQ(z.angles[2], 0.0);
  for (const char* name : kSequences) {
    for (bool intrinsic : {true, false}) {
      const auto s = parse_euler_sequence(name, intrinsic);
      const bool proper = s->axes[0] == s->axes[2];
      const Mat3 L = rotation_from_euler(*s, {0.7, proper ? kPi : -kPi / 2, -1.1});
      const EulerAngles e = euler_from_rotation(*s, L);
      EXPECT_TRUE(e.gimbal_lock) << name;
      EXPECT_EQ(e.angles[2], 0.0) << name << (intrinsic ? " intrinsic" : " extrinsic");
      EXPECT_TRUE(near(rotation_from_euler(*s, e.angles), L, 1e-12)) << name;
    }
  }
}

// Extrapolation is legitimate (a turn continued), and far out the result is
// still a rotation: the product form is normalised.
TEST(Slerp, FarExtrapolationIsARotation) {
  const Quaternion q0 = quaternion_from_angle_axis({0.2, Vec3(1, 2, 3).normalized()});
  const Quaternion q1 = quaternion_from_angle_axis({1.3, Vec3(-1, 0.5, 2).normalized()});
  for (double t : {1e10, -1e10, 12345.678}) {
    const Quaternion q = slerp(q0, q1, t);
    EXPECT_NEAR(q.norm(), 1.0, 1e-15) << t;
    const Mat3 S = rotation_from_quaternion(q);
    EXPECT_LT((S.transpose() * S - Mat3::Identity()).norm(), 1e-12) << t;
  }
  // Within reach of rounding it continues the turn: t = 3 is the step 0 -> 1 three times.
  const Quaternion d = quaternion_product(quaternion_conjugate(q0), q1);
  const Quaternion three = quaternion_product(q0, quaternion_product(d, quaternion_product(d, d)));
  EXPECT_TRUE(near(rotation_from_quaternion(slerp(q0, q1, 3)), rotation_from_quaternion(three), 1e-14));
}

}  // namespace
}  // namespace geofig::geometry
