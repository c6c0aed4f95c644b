// The eigenvalues and eigenvectors of R (§ 5.1.2-5.1.3) against Eigen's
// general eigensolver, an independent computation that knows nothing of
// rotations: its spectrum of R is {1, cos(theta) +- i sin(theta)}.
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <complex>

#include "geometry/angle_axis.h"
#include "geometry/rotation.h"
#include "geometry/rotation_eigen.h"
#include "test_support.h"

namespace geofig::geometry {
namespace {

using C = std::complex<double>;

// Whether `z` is among `spectrum` within `tol`.
bool among(C z, const Eigen::Vector3cd& spectrum, double tol) {
  for (int k = 0; k < 3; ++k) {
    if (std::abs(spectrum(k) - z) <= tol) return true;
  }
  return false;
}

TEST(RotationEigen, EigenvaluesAgainstTheGeneralSolver) {
  test::Random r(512);
  for (int i = 0; i < 300; ++i) {
    const double theta = i < 2 ? (i == 0 ? 1e-9 : test::kPi - 1e-9) : r.uniform(-test::kPi, test::kPi);
    const Mat3 R = rotation_from_angle_axis({theta, r.unit_vector()});
    const auto lambda = rotation_eigenvalues(R);
    const Eigen::EigenSolver<Mat3> solver(R);
    for (const C& l : lambda) {
      EXPECT_TRUE(among(l, solver.eigenvalues(), 1e-7)) << l << " for theta " << theta;
      EXPECT_NEAR(std::abs(l), 1.0, 1e-15);  // eq. 5.10
    }
    EXPECT_EQ(lambda[0], C(1.0, 0.0));
    EXPECT_NEAR(lambda[1].real(), std::cos(std::abs(theta)), 1e-12);
    EXPECT_NEAR(lambda[1].imag(), std::sin(std::abs(theta)), 1e-12);
    EXPECT_EQ(lambda[2], std::conj(lambda[1]));
  }
}

TEST(RotationEigen, EigenvectorsSatisfyTheirEquations) {
  test::Random r(513);
  for (int i = 0; i < 300; ++i) {
    const double theta = i == 0 ? test::kPi : r.uniform(-test::kPi, test::kPi);
    const Vec3 axis = r.unit_vector();
    const Mat3 R = rotation_from_angle_axis({theta, axis});
    const auto e = rotation_eigenvectors(R);
    ASSERT_TRUE(e.ok());
    const auto lambda = rotation_eigenvalues(R);
    EXPECT_TRUE(test::near(R * e->v, e->v, 1e-12));                          // eq. 5.7 for lambda1 = 1
    const Eigen::Vector3cd w = e->a.cast<C>() + C(0, 1) * e->b.cast<C>();   // a + i b
    EXPECT_LE((R.cast<C>() * w - lambda[1] * w).norm(), 1e-12);
    EXPECT_LE((R.cast<C>() * w.conjugate() - lambda[2] * w.conjugate()).norm(), 1e-12);
    EXPECT_NEAR(std::abs(e->v.dot(axis)), 1.0, 1e-12);
    EXPECT_NEAR(e->a.dot(e->v), 0.0, 1e-15);
    EXPECT_NEAR(e->a.norm(), 1.0, 1e-15);
  }
}

TEST(RotationEigen, TheIdentityHasNoAxisToSingleOut) {
  EXPECT_FALSE(rotation_eigenvectors(Mat3::Identity()).ok());
  const auto lambda = rotation_eigenvalues(Mat3::Identity());
  for (const C& l : lambda) EXPECT_EQ(l, C(1.0, 0.0));  // § 25
}

}  // namespace
}  // namespace geofig::geometry
