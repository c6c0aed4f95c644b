#include "geometry/rotation.h"

#include <cmath>
#include <sstream>

#include "geometry/tolerance.h"

namespace geofig::geometry {

Mat2 rotation_2d(double theta) {
  const double a11 = std::cos(theta), a21 = std::sin(theta);
  Mat2 R;
  R << a11, -a21,
       a21, a11;  // eq. 4.10
  return R;
}

OrthonormalityReport measure_orthonormality(const Mat3& R) {
  return {(R.transpose() * R - Mat3::Identity()).norm(), R.determinant()};
}

Result<Mat3> check_rotation(const Mat3& R, double tolerance) {
  if (!R.allFinite()) return make_error(ErrorKind::not_orthonormal, "the matrix has a NaN or infinite entry");
  const auto rep = measure_orthonormality(R);
  std::ostringstream m;
  m.precision(3);
  if (rep.orthonormality_residual > tolerance) {
    m << "not a rotation: R^T R differs from I by " << rep.orthonormality_residual
      << " (tolerance " << tolerance << ")";
    return make_error(ErrorKind::not_orthonormal, m.str());
  }
  if (rep.determinant < 0.0) {
    m << "not a rotation but a reflection: R^T R = I but det R = " << rep.determinant;
    return make_error(ErrorKind::reflection, m.str());
  }
  if (std::abs(rep.determinant - 1.0) > tolerance) {
    m << "not a rotation: det R = " << rep.determinant << " (tolerance " << tolerance << ")";
    return make_error(ErrorKind::not_orthonormal, m.str());
  }
  return R;
}

Vec3 rotation_axis_vector(const Mat3& R) {
  return Vec3(R(2, 1) - R(1, 2), R(0, 2) - R(2, 0), R(1, 0) - R(0, 1));  // eq. 5.55
}

double rotation_angle(const Mat3& R) {
  const double cos_theta = 0.5 * (R.trace() - 1.0);                  // eq. 5.66
  const double sin_theta = 0.5 * rotation_axis_vector(R).norm();  // eq. 7.35
  return std::atan2(sin_theta, cos_theta);
}

Result<Vec3> rotation_axis(const Mat3& R) {
  const Vec3 w = rotation_axis_vector(R);
  const double theta = rotation_angle(R);
  if (theta < kZeroLength) return make_error(ErrorKind::zero_vector, "the identity has no unique rotation axis");
  // For theta <= pi/2 the vector of eq. 5.55 is accurate. Beyond, it vanishes
  // like sin(theta) towards pi, while the symmetric part
  // R + R^T - 2 cos(theta) I = 2 (1 - cos theta) v v^T does not (eq. 7.21 and
  // 7.27); for a symmetric R it is eq. 5.56's R + I up to a factor.
  if (std::cos(theta) >= 0.0) return Vec3(w.normalized());
  const Mat3 vvT = (0.5 * (R + R.transpose()) - std::cos(theta) * Mat3::Identity()) / (1.0 - std::cos(theta));
  Eigen::Index k = 0;
  vvT.diagonal().maxCoeff(&k);
  Vec3 v = vvT.col(k).normalized();
  if (v.dot(w) < 0.0) v = -v;  // the sign that makes sin(theta) v = w / 2 with theta >= 0
  return v;
}

std::array<std::complex<double>, 3> rotation_eigenvalues(const Mat3& R) {
  const double theta = rotation_angle(R);
  return {std::complex<double>(1.0, 0.0), std::polar(1.0, theta), std::polar(1.0, -theta)};
}

}  // namespace geofig::geometry
