#include "geometry/quaternion.h"

#include <algorithm>

#include <cmath>

#include "geometry/tolerance.h"

namespace geofig::geometry {

Result<Quaternion> unit_quaternion(const Quaternion& q) {
  if (!q.allFinite()) return make_error(ErrorKind::not_unit, "the quaternion has a NaN or infinite component");
  const double n = q.norm();
  if (n < kZeroLength) return make_error(ErrorKind::zero_vector, "the zero quaternion is no rotation");
  return Quaternion(q / n);
}

Quaternion quaternion_from_angle_axis(const AngleAxis& aa) {
  const double h = 0.5 * aa.angle;
  const Vec3 s = std::sin(h) * aa.axis;
  return Quaternion(std::cos(h), s(0), s(1), s(2));  // eq. 7.52
}

Mat3 rotation_from_quaternion(const Quaternion& q) {
  const double q1 = q(0), q2 = q(1), q3 = q(2), q4 = q(3);
  Mat3 R;
  R << q1 * q1 + q2 * q2 - q3 * q3 - q4 * q4, 2 * (q2 * q3 - q1 * q4), 2 * (q2 * q4 + q1 * q3),
       2 * (q2 * q3 + q1 * q4), q1 * q1 - q2 * q2 + q3 * q3 - q4 * q4, 2 * (q3 * q4 - q1 * q2),
       2 * (q2 * q4 - q1 * q3), 2 * (q3 * q4 + q1 * q2), q1 * q1 - q2 * q2 - q3 * q3 + q4 * q4;  // eq. 7.62
  return R;
}

Quaternion quaternion_from_rotation(const Mat3& R) {
  const double t = R.trace();
  Quaternion q;
  if (t + 1.0 > 0.5) {
    // eq. 7.69 with s = +1: q1 = sqrt(trace R + 1) / 2 is well away from zero.
    const double r = std::sqrt(t + 1.0);
    q << 0.5 * r, (R(2, 1) - R(1, 2)) / (2 * r), (R(0, 2) - R(2, 0)) / (2 * r), (R(1, 0) - R(0, 1)) / (2 * r);
  } else {
    // Near theta = pi: the diagonal of eq. 7.62 gives 4 q_k^2 = 1 + 2 R_kk - trace R
    // (for k = 2, 3, 4), and the off-diagonal sums and differences give the rest.
    Eigen::Index k = 0;
    R.diagonal().maxCoeff(&k);
    const Eigen::Index i = k, j = (k + 1) % 3, l = (k + 2) % 3;
    const double r = std::sqrt(1.0 + 2.0 * R(i, i) - t);  // = 2 |q_{i+2}|
    Vec3 v;
    v(i) = 0.5 * r;
    v(j) = (R(j, i) + R(i, j)) / (2 * r);
    v(l) = (R(l, i) + R(i, l)) / (2 * r);
    const double q1 = (R(l, j) - R(j, l)) / (2 * r);
    q << q1, v(0), v(1), v(2);
    if (q1 < 0.0) q = -q;  // the same rotation; keep q1 >= 0 as eq. 7.69's + branch does
  }
  return q;
}

Quaternion quaternion_product(const Quaternion& q, const Quaternion& p) {
  Eigen::Matrix4d Q;
  Q << q(0), -q(1), -q(2), -q(3),
       q(1), q(0), -q(3), q(2),
       q(2), q(3), q(0), -q(1),
       q(3), -q(2), q(1), q(0);  // eq. 7.114
  return Q * p;
}

Quaternion slerp(const Quaternion& q0, const Quaternion& q1_in, double t) {
  Quaternion q1 = q1_in;
  double c = q0.dot(q1);
  if (c < 0) {  // -q1 is the same rotation, on the shorter arc
    q1 = -q1;
    c = -c;
  }
  c = std::min(c, 1.0);
  const double w = std::acos(c);
  if (w < 1e-6) {  // nearly equal: the chord, normalised, agrees to O(w^3)
    return Quaternion(((1 - t) * q0 + t * q1).normalized());
  }
  const double s = std::sin(w);
  return Quaternion((std::sin((1 - t) * w) / s) * q0 + (std::sin(t * w) / s) * q1);
}

Quaternion quaternion_conjugate(const Quaternion& q) { return Quaternion(q(0), -q(1), -q(2), -q(3)); }

Vec3 rotate_by_quaternion(const Quaternion& q, const Vec3& x) {
  const Quaternion p(0.0, x(0), x(1), x(2));  // eq. 7.115
  const Quaternion r = quaternion_product(quaternion_product(q, p), quaternion_conjugate(q));  // eq. 7.116
  return r.tail<3>();  // eq. 7.117
}

}  // namespace geofig::geometry
