// Chapter 2: change of basis, the vector product and the dual basis.
#include <Eigen/LU>

#include "geometry/change_of_basis.h"
#include "geometry/dual_basis.h"
#include "geometry/rotation.h"
#include "geometry/vector_product.h"
#include "test_support.h"

namespace geofig::geometry {
namespace {
using test::near;

TEST(VectorProduct, SolvesTheSystemOfEq238) {
  test::Random r;
  for (int i = 0; i < 100; ++i) {
    const Vec3 x = r.vector(), y = r.vector();
    const Vec3 w = cross(x, y);
    EXPECT_NEAR(x.dot(w), 0.0, 1e-12);  // eq. 2.43
    EXPECT_NEAR(y.dot(w), 0.0, 1e-12);
    EXPECT_TRUE(near(w, x.cross(y), 1e-12));
    EXPECT_TRUE(near(Vec3(skew(x) * y), w, 1e-12));  // eq. 2.50
    EXPECT_TRUE(near(Mat3(skew(x).transpose()), Mat3(-skew(x))));  // eq. 2.51
    // eq. 2.46: z^T (x × y) is the determinant of [x^T; y^T; z^T]
    const Vec3 z = r.vector();
    Mat3 rows;
    rows << x.transpose(), y.transpose(), z.transpose();
    EXPECT_NEAR(z.dot(w), rows.determinant(), 1e-10);
  }
}

TEST(VectorProduct, LawUnderChangeOfBasis) {
  test::Random r(3);
  for (int i = 0; i < 100; ++i) {
    const Mat3 A = r.matrix();
    if (std::abs(A.determinant()) < 0.05) continue;
    const Vec3 x = r.vector(), y = r.vector();
    // eq. 2.47: (A x) × (A y) = A^-T / |A^-T| (x × y)
    EXPECT_TRUE(near(cross(A * x, A * y), cross_after_change_of_basis(A, x, y), 1e-9));
    // eq. 2.53: [A x]_× A = A^-T / |A^-T| [x]_×, for random A
    EXPECT_TRUE(near(Mat3(skew(A * x) * A), skew_after_change_of_basis(A, x), 1e-9));
  }
}

TEST(DualBasis, IsBiorthogonalToTheBasis) {
  test::Random r(5);
  for (int i = 0; i < 100; ++i) {
    const Mat3 gamma = r.matrix();
    if (std::abs(gamma.determinant()) < 0.05) continue;
    auto dual = dual_basis(gamma);
    ASSERT_TRUE(dual.ok());
    // gamma*^T gamma = I (eq. 2.78): each dual vector is perpendicular to the
    // other two basis vectors and has unit product with its own.
    EXPECT_TRUE(near(MatX(dual->transpose() * gamma), MatX(Mat3::Identity()), 1e-9));
  }
}

TEST(DualBasis, WorksInTwoDimensions) {
  MatX b(2, 2);
  b << 1, 1,
       0, 2;
  auto d = dual_basis(b);
  ASSERT_TRUE(d.ok());
  EXPECT_TRUE(near(MatX(d->transpose() * b), MatX(Mat2::Identity())));  // § 14
}

TEST(DualBasis, EvaluatesLinearFunctions) {
  test::Random r(11);
  const Mat3 beta = r.matrix();
  const MatX beta_star = *dual_basis(beta);
  const Vec3 h_sigma = r.vector();  // a linear function by its coordinates in sigma*
  const Vec3 x_beta = r.vector();
  const Vec3 x_sigma = beta * x_beta;
  // Coordinates of h in beta*: h_sigma* = beta* h_beta*.
  const VecX h_in_dual = beta_star.partialPivLu().solve(VecX(h_sigma));
  EXPECT_NEAR(evaluate_linear_function(h_in_dual, x_beta), h_sigma.dot(x_sigma), 1e-9);  // eq. 2.64
  // eq. 2.65 with a basis of L* that is not dual to beta (sigma* itself here)
  EXPECT_NEAR(evaluate_linear_function(h_sigma, MatX(Mat3::Identity()), beta, x_beta), h_sigma.dot(x_sigma), 1e-9);
}

TEST(DualBasis, CoordinatesTransformByTheInverseTranspose) {
  test::Random r(13);
  const Mat3 beta = r.matrix(), beta_prime = r.matrix();
  const MatX A = *coordinate_transform(beta, beta_prime);  // x_beta' = A x_beta
  const Vec3 h_sigma = r.vector();
  const VecX h_dual = dual_basis(beta)->partialPivLu().solve(VecX(h_sigma));
  const VecX h_dual_prime = dual_basis(beta_prime)->partialPivLu().solve(VecX(h_sigma));
  EXPECT_TRUE(near(dual_coordinates_to_unprimed(A, h_dual_prime), h_dual, 1e-9));  // eq. 2.70
  EXPECT_TRUE(near(dual_coordinates_to_primed(A, h_dual), h_dual_prime, 1e-9));    // eq. 2.72
  // The value does not depend on the basis (eq. 2.67).
  const Vec3 x_beta = r.vector();
  EXPECT_NEAR(evaluate_linear_function(h_dual, x_beta),
              evaluate_linear_function(h_dual_prime, transform_coordinates(A, x_beta)), 1e-9);
}

TEST(DualBasis, Section12RotationsTransformLikeTheirDual) {
  test::Random r(17);
  EXPECT_TRUE(transforms_like_its_dual(MatX(rotation_2d(0.7))));
  EXPECT_TRUE(transforms_like_its_dual(MatX(Mat3::Identity())));
  MatX A(3, 3);
  A << 1, 1, -1,
       0, -1, 0,
       0, 1, 1;  // the A of § 4 is no rotation
  EXPECT_FALSE(transforms_like_its_dual(A));
  EXPECT_FALSE(transforms_like_its_dual(MatX(2.0 * Mat3::Identity())));
}

}  // namespace
}  // namespace geofig::geometry
