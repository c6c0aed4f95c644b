// Refusals: each reported as an Error the scene layer turns into a message.
#include "geometry/angle_axis.h"
#include "geometry/change_of_basis.h"
#include "geometry/dual_basis.h"
#include "geometry/independence.h"
#include "geometry/motion.h"
#include "geometry/quaternion.h"
#include "geometry/rotation.h"
#include "test_support.h"

namespace geofig::geometry {
namespace {

TEST(Refusals, SingularBasisHasNoDualBasis) {
  MatX B(3, 3);
  B << 1, 0, 1,
       0, 1, 1,
       0, 0, 0;  // b3 = b1 + b2
  auto d = dual_basis(B);
  ASSERT_FALSE(d.ok());
  EXPECT_EQ(d.error().kind, ErrorKind::singular_basis);
  EXPECT_NE(d.error().message.find("not independent"), std::string::npos) << d.error().message;
  EXPECT_NE(d.error().message.find("no dual basis"), std::string::npos) << d.error().message;
  EXPECT_FALSE(coordinate_transform(B, MatX::Identity(3, 3)).ok());
  // Independence does not depend on scale: a tiny but independent basis is fine.
  EXPECT_TRUE(dual_basis(MatX(1e-8 * MatX::Identity(3, 3))).ok());
}

TEST(Refusals, NonSquareBasis) {
  auto d = dual_basis(MatX::Identity(3, 2));
  ASSERT_FALSE(d.ok());
  EXPECT_EQ(d.error().kind, ErrorKind::dimension_mismatch);
}

TEST(Refusals, ReflectionIsNotARotation) {
  Mat3 S = Mat3::Identity();
  S(0, 0) = -1;
  auto m = make_motion(S, Vec3::Zero());
  ASSERT_FALSE(m.ok());
  EXPECT_EQ(m.error().kind, ErrorKind::reflection);
  EXPECT_NE(m.error().message.find("det R = -1"), std::string::npos) << m.error().message;
}

TEST(Refusals, ZeroAxisHasNoDirection) {
  auto a = unit_axis(Vec3::Zero());
  ASSERT_FALSE(a.ok());
  EXPECT_EQ(a.error().kind, ErrorKind::zero_vector);
  EXPECT_NE(a.error().message.find("zero vector"), std::string::npos);
  EXPECT_FALSE(unit_axis(Vec3(std::nan(""), 0, 0)).ok());
  EXPECT_FALSE(unit_quaternion(Vec4::Zero()).ok());
  EXPECT_TRUE(unit_axis(Vec3(0, 0, 2)).ok());
}

TEST(Refusals, NonFiniteMatrices) {
  Mat3 R = Mat3::Identity();
  R(1, 2) = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(check_rotation(R).ok());
  MatX B = MatX::Identity(2, 2);
  B(0, 1) = std::nan("");
  EXPECT_FALSE(dual_basis(B).ok());
}

// Invertibility is a question of condition, not of scale: the determinant of
// 1e-4 I is 1e-12 and that of 1e200 I overflows, yet both invert exactly.
TEST(Refusals, InverseByConditionNumberNotDeterminant) {
  const auto small = checked_inverse(MatX(1e-4 * MatX::Identity(3, 3)));
  ASSERT_TRUE(small.ok()) << small.error().message;
  EXPECT_TRUE(test::near(*small, MatX(1e4 * MatX::Identity(3, 3)), 1e-8));
  const auto huge = checked_inverse(MatX(1e200 * MatX::Identity(3, 3)));
  ASSERT_TRUE(huge.ok()) << huge.error().message;
  EXPECT_EQ((*huge)(0, 0), 1e-200);
  EXPECT_EQ((*huge)(1, 0), 0.0);
  MatX A(3, 3);
  A << 1, 2, 3,
       4, 5, 6,
       7, 8, 9.000000001;  // condition about 2e11 beyond it, 1e10 at the limit
  EXPECT_GT(condition_number(A), 1e10);
  MatX C = MatX::Identity(3, 3);
  C(2, 2) = 1e-17;  // condition 1e17
  EXPECT_DOUBLE_EQ(condition_number(C), 1e17);
  const auto refused = checked_inverse(C);
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error().kind, ErrorKind::singular_basis);
  EXPECT_NE(refused.error().message.find("condition number is 1e+17"), std::string::npos) << refused.error().message;
  EXPECT_FALSE(checked_inverse(MatX::Zero(3, 3)).ok());
  MatX rank2(3, 3);
  rank2 << 1, 0, 1, 0, 1, 1, 0, 0, 0;
  EXPECT_FALSE(checked_inverse(rank2).ok());
}

}  // namespace
}  // namespace geofig::geometry
