#include "geometry/vector_product.h"

#include <Eigen/LU>

namespace geofig::geometry {

Vec3 cross(const Vec3& x, const Vec3& y) {
  // eq. 2.44, written out so the sign of the middle minor matches the notes.
  return Vec3(x(1) * y(2) - x(2) * y(1),
              -x(0) * y(2) + x(2) * y(0),
              x(0) * y(1) - x(1) * y(0));
}

Mat3 skew(const Vec3& x) {
  Mat3 m;
  m << 0.0, -x(2), x(1),
       x(2), 0.0, -x(0),
       -x(1), x(0), 0.0;  // eq. 2.49
  return m;
}

namespace {
// A^-T / |A^-T|, the factor of eq. 2.47 and 2.53 (|A^-T| = 1/|A|).
Mat3 cofactor_factor(const Mat3& A) {
  const Mat3 inv_t = A.inverse().transpose();
  return inv_t / inv_t.determinant();
}
}  // namespace

Vec3 cross_after_change_of_basis(const Mat3& A, const Vec3& x_in_beta, const Vec3& y_in_beta) {
  return cofactor_factor(A) * cross(x_in_beta, y_in_beta);  // eq. 2.47
}

Mat3 skew_after_change_of_basis(const Mat3& A, const Vec3& x_in_beta) {
  return cofactor_factor(A) * skew(x_in_beta);  // eq. 2.53
}

}  // namespace geofig::geometry
