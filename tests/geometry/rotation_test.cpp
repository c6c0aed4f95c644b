// Chapter 5: SO(3), the rotation axis, angle and eigenvalues.
#include <Eigen/Eigenvalues>
#include <algorithm>

#include "geometry/angle_axis.h"
#include "geometry/rotation.h"
#include "test_support.h"

namespace geofig::geometry {
namespace {
using test::near;

TEST(Rotation, TwoDimensionalRotationMatrix) {
  const Mat2 R = rotation_2d(test::kPi / 4);  // the set square of Fig. 4.2
  EXPECT_NEAR(R(0, 0), std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(R(1, 0), std::sqrt(0.5), 1e-15);
  EXPECT_TRUE(near(Mat2(R.transpose() * R), Mat2(Mat2::Identity()), 1e-15));  // eq. 4.11
  EXPECT_EQ(R(0, 1), -R(1, 0));  // eq. 4.10
}

TEST(Rotation, SO3TestTellsReflectionsApart) {
  Mat3 S = Mat3::Identity();
  S(2, 2) = -1;  // eq. 4.25
  auto r = check_rotation(S);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().kind, ErrorKind::reflection);
  EXPECT_NE(r.error().message.find("reflection"), std::string::npos);

  Mat3 typed;  // four-digit decimals, off by 7e-5
  typed << 0.7071, -0.7071, 0,
           0.7071, 0.7071, 0,
           0, 0, 1;
  auto t = check_rotation(typed);
  ASSERT_FALSE(t.ok());
  EXPECT_EQ(t.error().kind, ErrorKind::not_orthonormal);
  EXPECT_TRUE(check_rotation(typed, 1e-3).ok()) << "the tolerance is a stated parameter";
  EXPECT_TRUE(check_rotation(rotation_from_angle_axis({1.0, Vec3::UnitZ()})).ok());
  EXPECT_FALSE(check_rotation(2 * Mat3::Identity()).ok());
}

TEST(Rotation, AxisIsTheEigenvectorOfOne) {
  for (const AngleAxis& aa : test::battery()) {
    const Mat3 R = rotation_from_angle_axis(aa);
    auto axis = rotation_axis(R);
    if (std::abs(aa.angle) < 1e-12) {
      EXPECT_FALSE(axis.ok());
      continue;
    }
    ASSERT_TRUE(axis.ok()) << aa.angle;
    EXPECT_TRUE(near(Vec3(R * *axis), *axis, 1e-9));  // R v = v (§ 5.1.4)
    EXPECT_NEAR(std::abs(axis->dot(aa.axis)), 1.0, 1e-9);
  }
}

TEST(Rotation, SymmetricCaseUsesRPlusI) {
  // eq. 5.17: a rotation by pi about e_x is symmetric; eq. 5.55's vector is 0.
  Mat3 R = Mat3::Identity();
  R(1, 1) = R(2, 2) = -1;
  auto axis = rotation_axis(R);
  ASSERT_TRUE(axis.ok());
  EXPECT_NEAR(std::abs(axis->x()), 1.0, 1e-15);
  EXPECT_NEAR(rotation_angle(R), test::kPi, 1e-15);
}

TEST(Rotation, AngleFromTheTrace) {
  for (const AngleAxis& aa : test::battery()) {
    const Mat3 R = rotation_from_angle_axis(aa);
    const double theta = rotation_angle(R);
    EXPECT_NEAR(theta, std::abs(aa.angle), 1e-9);
    EXPECT_NEAR(std::cos(theta), 0.5 * (R.trace() - 1), 1e-12);  // eq. 5.66
  }
}

TEST(Rotation, EigenvaluesAgreeWithEigenSolver) {
  test::Random r;
  for (int i = 0; i < 50; ++i) {
    const Mat3 R = rotation_from_angle_axis({r.uniform(-3, 3), r.unit_vector()});
    auto ours = rotation_eigenvalues(R);
    Eigen::EigenSolver<Mat3> es(R);
    for (const auto& l : ours) {
      double best = 1e9;
      for (int k = 0; k < 3; ++k) best = std::min(best, std::abs(es.eigenvalues()(k) - l));
      EXPECT_LT(best, 1e-9);
      EXPECT_NEAR(std::abs(l), 1.0, 1e-15);  // § 5.1.2
    }
  }
}

}  // namespace
}  // namespace geofig::geometry
