#include "geometry/quaternion.h"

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

Quaternion slerp(const Quaternion& q0, const Quaternion& q1, double t) {
  // The product form q0 d^t with d = q0^-1 q1 (eq. 7.114): d = [cos w, sin w u]
  // is the turn from q0 to q1, and d^t = [cos tw, sin tw u]. Its angle w is
  // atan2 of the vector part's norm and the scalar part, accurate to rounding
  // for every w (acos of <q0, q1> loses half the digits near 0), so t w is
  // right even for t far outside [0, 1]; the product is normalised, so the
  // result is a rotation to rounding however large t is (1e10 included).
  Quaternion d = quaternion_product(quaternion_conjugate(q0), q1);
  if (d(0) < 0) d = -d;  // -q1 is the same rotation, on the shorter arc
  const double s = d.tail<3>().norm();
  if (s == 0.0) return Quaternion(q0.normalized());
  const double w = std::atan2(s, d(0));
  const Vec3 u = d.tail<3>() / s;
  const Vec3 v = std::sin(t * w) * u;
  const Quaternion dt(std::cos(t * w), v(0), v(1), v(2));
  return Quaternion(quaternion_product(q0, dt).normalized());
}

Quaternion quaternion_conjugate(const Quaternion& q) { return Quaternion(q(0), -q(1), -q(2), -q(3)); }

Vec3 rotate_by_quaternion(const Quaternion& q, const Vec3& x) {
  const Quaternion p(0.0, x(0), x(1), x(2));  // eq. 7.115
  const Quaternion r = quaternion_product(quaternion_product(q, p), quaternion_conjugate(q));  // eq. 7.116
  return r.tail<3>();  // eq. 7.117
}

}  // namespace geofig::geometry
