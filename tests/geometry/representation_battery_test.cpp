// One property battery for every representation of rotation (ch. 7), fed the
// hard cases (theta = 0, 1e-8, pi - 1e-9, pi, -pi; coordinate and generic
// axes) and seeded random samples.
#include <Eigen/LU>

#include "geometry/angle_axis.h"
#include "geometry/euler_vector.h"
#include "geometry/quaternion.h"
#include "geometry/rotation.h"
#include "geometry/vector_product.h"
#include "test_support.h"

namespace geofig::geometry {
namespace {
using test::near;

class Battery : public ::testing::TestWithParam<AngleAxis> {};

std::string name(const ::testing::TestParamInfo<AngleAxis>& info) { return "case" + std::to_string(info.index); }

TEST_P(Battery, AngleAxisGivesARotation) {
  const Mat3 R = rotation_from_angle_axis(GetParam());
  EXPECT_TRUE(near(Mat3(R.transpose() * R), Mat3(Mat3::Identity()), 1e-14));  // eq. 7.18
  EXPECT_NEAR(R.determinant(), 1.0, 1e-14);
  // eq. 7.17 = eq. 7.23
  const Mat3 V = skew(GetParam().axis);
  const double t = GetParam().angle;
  EXPECT_TRUE(near(R, Mat3(Mat3::Identity() + std::sin(t) * V + (1 - std::cos(t)) * V * V), 1e-14));
  // eq. 7.25, one entry written out
  const Vec3& v = GetParam().axis;
  EXPECT_NEAR(R(0, 1), v(0) * v(1) * (1 - std::cos(t)) - v(2) * std::sin(t), 1e-14);
}

TEST_P(Battery, RoundTripThroughAngleAxis) {
  const Mat3 R = rotation_from_angle_axis(GetParam());
  const AngleAxisPairs p = angle_axis_from_rotation(R);
  if (std::abs(GetParam().angle) < 1e-12) {
    EXPECT_TRUE(p.identity);
    return;
  }
  ASSERT_FALSE(p.identity);
  for (const AngleAxis& aa : p.pairs) {  // both pairs of eq. 7.38 (or 7.29)
    EXPECT_TRUE(near(rotation_from_angle_axis(aa), R, 1e-9));
    EXPECT_GT(aa.angle, -test::kPi - 1e-15);
    EXPECT_LE(aa.angle, test::kPi);
  }
  // One of the pairs is the one we started from (theta in (-pi, pi]).
  const AngleAxis& g = GetParam();
  if (std::abs(g.angle) < test::kPi - 1e-6) {
    const bool found = (std::abs(p.pairs[0].angle - g.angle) < 1e-7 && (p.pairs[0].axis - g.axis).norm() < 1e-6) ||
                       (std::abs(p.pairs[1].angle - g.angle) < 1e-7 && (p.pairs[1].axis - g.axis).norm() < 1e-6);
    EXPECT_TRUE(found);
  }
}

TEST_P(Battery, ExpOfLogIsIdentityMap) {
  const Mat3 R = rotation_from_angle_axis(GetParam());
  const Vec3 e = log_rotation(R);
  EXPECT_LE(e.norm(), test::kPi + 1e-12);
  EXPECT_TRUE(near(exp_euler_vector(e), R, 1e-9));  // eq. 7.44
  // exp of theta v is the angle-axis matrix (eq. 7.51)
  EXPECT_TRUE(near(exp_euler_vector(GetParam().angle * GetParam().axis), R, 1e-13));
}

TEST_P(Battery, QuaternionRoundTrip) {
  const AngleAxis& aa = GetParam();
  const Mat3 R = rotation_from_angle_axis(aa);
  const Quaternion q = quaternion_from_angle_axis(aa);
  EXPECT_NEAR(q.norm(), 1.0, 1e-15);  // eq. 7.53
  EXPECT_TRUE(near(rotation_from_quaternion(q), R, 1e-13));   // eq. 7.62
  EXPECT_TRUE(near(rotation_from_quaternion(-q), R, 1e-13));  // q and -q
  const Quaternion back = quaternion_from_rotation(R);        // eq. 7.69
  EXPECT_GE(back(0), 0.0);
  EXPECT_NEAR(std::abs(back.dot(q)), 1.0, 1e-9);
  EXPECT_TRUE(near(rotation_from_quaternion(back), R, 1e-9));
}

TEST_P(Battery, QuaternionRotatesVectorsLikeR) {
  const Mat3 R = rotation_from_angle_axis(GetParam());
  const Quaternion q = quaternion_from_angle_axis(GetParam());
  test::Random r(99);
  for (int i = 0; i < 5; ++i) {
    const Vec3 x = r.vector();
    EXPECT_TRUE(near(rotate_by_quaternion(q, x), Vec3(R * x), 1e-12));  // eq. 7.117
  }
}

TEST_P(Battery, RodriguesConstructionIsOrthogonal) {
  const AngleAxis& aa = GetParam();
  const Vec3 x(0.4, -1.1, 0.9);
  const auto c = rodrigues_construction(aa, x);
  EXPECT_NEAR(c.x_parallel.dot(c.x_perp), 0.0, 1e-12);  // the basis of Fig. 7.1
  EXPECT_NEAR(c.x_perp.dot(c.x_cross), 0.0, 1e-12);
  EXPECT_NEAR(c.x_perp.norm(), c.x_cross.norm(), 1e-12);  // eq. 7.15, 7.16
  EXPECT_TRUE(near(c.y, Vec3(rotation_from_angle_axis(aa) * x), 1e-12));  // eq. 7.14
}

INSTANTIATE_TEST_SUITE_P(HardAndRandom, Battery, ::testing::ValuesIn(test::battery(60)), name);

TEST(QuaternionComposition, AgreesWithTheMatrixProduct) {
  test::Random r(21);
  for (int i = 0; i < 200; ++i) {
    const AngleAxis a{r.uniform(-test::kPi, test::kPi), r.unit_vector()};
    const AngleAxis b{r.uniform(-test::kPi, test::kPi), r.unit_vector()};
    const Quaternion p = quaternion_from_angle_axis(a), q = quaternion_from_angle_axis(b);
    // R21 = R2 R1 is represented by q21 = q p (§ 36, eq. 7.112)
    EXPECT_TRUE(near(rotation_from_quaternion(quaternion_product(q, p)),
                     Mat3(rotation_from_angle_axis(b) * rotation_from_angle_axis(a)), 1e-12));
  }
  // The identity composes neutrally, and q q^-1 = 1.
  const Quaternion q = quaternion_from_angle_axis({1.0, Vec3(1, 2, 3).normalized()});
  EXPECT_TRUE(near(quaternion_product(q, quaternion_conjugate(q)), Quaternion(1, 0, 0, 0), 1e-15));
}

TEST(QuaternionFromRotation, NearPiStaysAccurate) {
  for (double eps : {1e-3, 1e-6, 1e-9, 0.0}) {
    const AngleAxis aa{test::kPi - eps, Vec3(0.6, 0.0, 0.8)};
    const Mat3 R = rotation_from_angle_axis(aa);
    const Quaternion q = quaternion_from_rotation(R);
    EXPECT_TRUE(near(rotation_from_quaternion(q), R, 1e-12)) << eps;
    EXPECT_NEAR(std::abs(q.tail<3>().normalized().dot(aa.axis)), 1.0, 1e-12);
  }
}

}  // namespace
}  // namespace geofig::geometry
