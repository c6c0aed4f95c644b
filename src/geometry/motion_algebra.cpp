#include "geometry/motion_algebra.h"

#include <cmath>

#include "geometry/angle_axis.h"
#include "geometry/rotation.h"

namespace geofig::geometry {

Motion compose(const Motion& m2, const Motion& m1) {
  return Motion{m2.R * m1.R, m2.R * m1.o_prime + m2.o_prime};
}

Motion inverse(const Motion& m) {
  const Mat3 Rt = m.R.transpose();
  return Motion{Rt, -Rt * m.o_prime};
}

Motion power(const Motion& m, long k) {
  Motion base = k < 0 ? inverse(m) : m;
  unsigned long n = k < 0 ? 0ul - static_cast<unsigned long>(k) : static_cast<unsigned long>(k);
  Motion result{Mat3::Identity(), Vec3::Zero()};
  while (n > 0) {
    if (n & 1ul) result = compose(base, result);
    base = compose(base, base);
    n >>= 1;
  }
  return result;
}

Motion screw_power(const Motion& m, double t) {
  const auto r = rotation_axis(m.R);
  if (!r) return Motion{Mat3::Identity(), Vec3(t * m.o_prime)};  // R = I: a translation (or the identity)
  const double angle = rotation_angle(m.R);
  // The motion turns by `angle` about the axis of motion a (through P, along r)
  // and slides d = o'.r along it (§ 29-31): m^t turns by t*angle and slides t*d.
  // Its translation is t d r + (I - R_t) P with (I - R) P = o'_sigma (§ 30);
  // on sigma, (I - R_t)(I - R)^-1 is the turn by (t - 1) angle / 2 scaled by
  // sin(t angle / 2) / sin(angle / 2), which tends to t as the angle does, so
  // no P (ill-conditioned for small angles) is needed.
  const Vec3& v = *r;
  const double d = v.dot(m.o_prime);
  const Vec3 o_sigma = m.o_prime - d * v;
  const double half = 0.5 * angle;
  const double scale = std::abs(half) < 1e-4 ? t * (1 + (1 - t * t) * half * half / 6)
                                             : std::sin(t * half) / std::sin(half);
  const Mat3 Rt = rotation_from_angle_axis({t * angle, v});
  const Mat3 turn = rotation_from_angle_axis({(t - 1) * half, v});
  return Motion{Rt, Vec3(t * d * v + scale * (turn * o_sigma))};
}

}  // namespace geofig::geometry
