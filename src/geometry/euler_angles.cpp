#include "geometry/euler_angles.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <numbers>

namespace geofig::geometry {

std::optional<EulerSequence> parse_euler_sequence(const std::string& name, bool intrinsic) {
  if (name.size() != 3) return std::nullopt;
  EulerSequence s;
  s.intrinsic = intrinsic;
  for (int n = 0; n < 3; ++n) {
    const char c = char(std::tolower(static_cast<unsigned char>(name[size_t(n)])));
    if (c < 'x' || c > 'z') return std::nullopt;
    s.axes[size_t(n)] = c - 'x';
  }
  if (s.axes[0] == s.axes[1] || s.axes[1] == s.axes[2]) return std::nullopt;
  return s;
}

Mat3 axis_rotation(int axis, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  const int i1 = (axis + 1) % 3, i2 = (axis + 2) % 3;  // (axis, i1, i2) cyclic
  Mat3 R = Mat3::Zero();
  R(axis, axis) = 1;
  R(i1, i1) = c;
  R(i2, i2) = c;
  R(i2, i1) = s;
  R(i1, i2) = -s;
  return R;
}

Mat3 rotation_from_euler(const EulerSequence& s, const std::array<double, 3>& a) {
  const Mat3 R1 = axis_rotation(s.axes[0], a[0]), R2 = axis_rotation(s.axes[1], a[1]), R3 = axis_rotation(s.axes[2], a[2]);
  return s.intrinsic ? Mat3(R1 * R2 * R3) : Mat3(R3 * R2 * R1);
}

namespace {

constexpr double kHalfPi = std::numbers::pi / 2;

// +1 for a cyclic (i, j, k), -1 for an anti-cyclic one.
double parity(int i, int j) { return (j - i + 3) % 3 == 1 ? 1.0 : -1.0; }

// The angle of a rotation M about axis i (M = R_i(a)).
double angle_about(int i, const Mat3& M) {
  const int i1 = (i + 1) % 3, i2 = (i + 2) % 3;
  return std::atan2(M(i2, i1), M(i1, i1));
}

// Which of the outer angles gimbal lock sets to 0.
enum class ZeroAtLock { first, last };

// Intrinsic angles about (i, j, k) of R = R_i(a) R_j(b) R_k(c).
EulerAngles intrinsic_angles(int i, int j, int k, const Mat3& R, ZeroAtLock zero) {
  EulerAngles e{};
  constexpr double kLock = 1e-12;
  if (i != k) {  // Tait-Bryan: R(i, k) = eps sin b with eps the parity of (i, j, k)
    const double eps = parity(i, j);
    const double sb = eps * R(i, k);
    const double cb = std::hypot(R(i, i), R(i, j));
    // b from its sine and cosine, not asin(sb): near b = pi/2 the arcsine
    // loses half the digits (d asin / ds grows like 1 / cos b); atan2 keeps b
    // to rounding, 1.5707963167948966 read back as itself, not as pi/2.
    const double b = std::atan2(sb, cb);
    if (cb > kLock) {
      e.angles = {std::atan2(-eps * R(j, k), R(k, k)), b, std::atan2(-eps * R(i, j), R(i, i))};
      e.gimbal_lock = false;
      return e;
    }
    e.angles[1] = sb > 0 ? kHalfPi : -kHalfPi;
  } else {  // proper Euler about (i, j, i), m the third axis: R(i, i) = cos b
    const int m = 3 - i - j;
    const double eps = parity(i, j);
    const double sb = std::hypot(R(i, j), R(i, m));
    if (sb > kLock) {
      e.angles = {std::atan2(R(j, i), -eps * R(m, i)), std::atan2(sb, R(i, i)), std::atan2(R(i, j), eps * R(i, m))};
      e.gimbal_lock = false;
      return e;
    }
    e.angles[1] = R(i, i) > 0 ? 0.0 : std::numbers::pi;
  }
  // Gimbal lock: the first and last axes are aligned and only one turn about
  // them is determined. With c = 0 it is a, the turn left about axis i once
  // the middle turn is undone: R R_j(b)^T = R_i(a); with a = 0 it is c, from
  // R_j(b)^T R = R_k(c).
  e.gimbal_lock = true;
  const Mat3 middle = axis_rotation(j, e.angles[1]);
  if (zero == ZeroAtLock::last) {
    e.angles[2] = 0;
    e.angles[0] = angle_about(i, R * middle.transpose());
  } else {
    e.angles[0] = 0;
    e.angles[2] = angle_about(k, middle.transpose() * R);
  }
  return e;
}

}  // namespace

EulerAngles euler_from_rotation(const EulerSequence& s, const Mat3& R) {
  if (s.intrinsic) return intrinsic_angles(s.axes[0], s.axes[1], s.axes[2], R, ZeroAtLock::last);
  // Extrinsic (a, b, c) about (i, j, k) is intrinsic (c, b, a) about (k, j, i);
  // at lock the extrinsic sequence's last angle, c, is the one set to 0, as
  // for intrinsic sequences (and SciPy's Rotation.as_euler, both ways).
  EulerAngles e = intrinsic_angles(s.axes[2], s.axes[1], s.axes[0], R, ZeroAtLock::first);
  std::swap(e.angles[0], e.angles[2]);
  return e;
}

}  // namespace geofig::geometry
