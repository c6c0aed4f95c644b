// The Euler vector e = theta v and the exponential map (notes § 7.2).
#pragma once

#include "geometry/types.h"

namespace geofig::geometry {

// R = exp [e]_× = I + sin||e|| [e/||e||]_× + (1 - cos||e||) [e/||e||]_×^2
// (eq. 7.44, 7.51). Uses the series of eq. 7.40-7.42 near e = 0, where the
// closed form divides by zero.
Mat3 exp_euler_vector(const Vec3& e);

// The inverse: the Euler vector theta v with theta in [0, pi] (eq. 7.39 with
// § 33). The identity gives 0; a rotation by pi gives one of its two vectors
// ±pi v, which are the same rotation. Precondition: R in SO(3).
Vec3 log_rotation(const Mat3& R);

}  // namespace geofig::geometry
