#include "geometry/motion_algebra.h"

#include <cmath>

#include "geometry/angle_axis.h"
#include "geometry/rotation.h"

namespace geofig::geometry {

namespace {

// sin(t h) / sin(h), the scale of the screw's translation across its axis.
// The quotient is accurate for every h != 0 (both sines keep their relative
// precision however small h is); its series t (1 + (1 - t^2) h^2 / 6) is
// used only where both h and t h are below 1e-4, where the first neglected
// terms, of order (t h)^4 / 120 and h^4, are below 1e-18. Near h = 0 a large
// t leaves that range: at h = 9.5e-5, t = 1000.5 the series is off by 7e-7.
double screw_scale(double t, double h) {
  if (std::abs(h) < 1e-4 && std::abs(t * h) < 1e-4) return t * (1 + (1 - t * t) * h * h / 6);
  return std::sin(t * h) / std::sin(h);
}

}  // namespace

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
  const double angle = rotation_angle(m.R);
  if (angle == 0.0) return Motion{Mat3::Identity(), Vec3(t * m.o_prime)};  // R = I: a translation (or the identity)
  // A turn too small for rotation_axis (below 1e-12) still has its axis, the
  // direction of [r32-r23, r13-r31, r21-r12] = 2 sin(angle) v (eq. 5.55,
  // 7.34), and over a large t its effect is not small: the motion is no pure
  // translation until the angle is exactly 0.
  const auto r = rotation_axis(m.R);
  const Vec3 v = r ? *r : Vec3(rotation_axis_vector(m.R).normalized());
  // The motion turns by `angle` about the axis of motion a (through P, along v)
  // and slides d = o'.v along it (§ 29-31): m^t turns by t*angle and slides t*d.
  // Its translation is t d v + (I - R_t) P with (I - R) P = o'_sigma (§ 30);
  // on sigma, (I - R_t)(I - R)^-1 is the turn by (t - 1) angle / 2 scaled by
  // sin(t angle / 2) / sin(angle / 2), which tends to t as the angle does, so
  // no P (ill-conditioned for small angles) is needed.
  const double d = v.dot(m.o_prime);
  const Vec3 o_sigma = m.o_prime - d * v;
  const double half = 0.5 * angle;
  return Motion{rotation_from_angle_axis({t * angle, v}),
                Vec3(t * d * v + screw_scale(t, half) * (rotation_from_angle_axis({(t - 1) * half, v}) * o_sigma))};
}

}  // namespace geofig::geometry
