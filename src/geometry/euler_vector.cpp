#include "geometry/euler_vector.h"

#include <cmath>

#include "geometry/angle_axis.h"
#include "geometry/vector_product.h"

namespace geofig::geometry {

Mat3 exp_euler_vector(const Vec3& e) {
  const double theta = e.stableNorm();  // [1e155, 0, 0]: no overflowed square
  if (theta > 1e6) {
    // Huge angles: [e]_x^2 would overflow; with the unit axis v = e / theta the
    // same R is I + sin(theta) [v]_x + (1 - cos theta) [v]_x^2 (eq. 7.23).
    return rotation_from_angle_axis({theta, Vec3(e / theta)});
  }
  const Mat3 E = skew(e);
  // eq. 7.51 with [v]_× = [e]_× / theta: sin(theta)/theta and
  // (1 - cos theta)/theta^2 multiply [e]_× and [e]_×^2. Both are even series
  // in theta (eq. 7.41, 7.42); three terms suffice below 1e-4.
  double a, b;
  if (theta < 1e-4) {
    const double t2 = theta * theta;
    a = 1.0 - t2 / 6.0 + t2 * t2 / 120.0;
    b = 0.5 - t2 / 24.0 + t2 * t2 / 720.0;
  } else {
    a = std::sin(theta) / theta;
    b = (1.0 - std::cos(theta)) / (theta * theta);
  }
  return Mat3::Identity() + a * E + b * E * E;
}

Vec3 log_rotation(const Mat3& R) {
  const AngleAxisPairs p = angle_axis_from_rotation(R);
  if (p.identity) return Vec3::Zero();
  return p.pairs[0].angle * p.pairs[0].axis;  // eq. 7.39
}

}  // namespace geofig::geometry
