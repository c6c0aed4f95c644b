// Rigid motion by (R, o') in its alias and alibi forms (notes § 21-22, ch. 4).
#pragma once

#include "geometry/result.h"
#include "geometry/types.h"

namespace geofig::geometry {

// A rigid motion: R transforms coordinates from beta' to beta, and o' is the
// position vector of the moved origin O' in (O, beta) (eq. 4.3, 4.4).
struct Motion {
  Mat3 R;
  Vec3 o_prime;
};

// Checks R in SO(3) (eq. 4.24-4.26) and that o' is finite.
Result<Motion> make_motion(const Mat3& R, const Vec3& o_prime);

// Alias: the same point X in two coordinate systems, x_beta = R x'_beta' + o'_beta (eq. 4.4).
Vec3 alias_to_beta(const Motion& m, const Vec3& x_prime_in_beta_prime);

// Alias, inverted: x'_beta' = R^-1 (x_beta - o'_beta) (eq. 4.5), R^-1 = R^T (eq. 4.12).
Vec3 alias_to_beta_prime(const Motion& m, const Vec3& x_in_beta);

// Alibi: the point X moved with the body to Y, y_beta = R x_beta + o'_beta (eq. 4.7).
Vec3 alibi(const Motion& m, const Vec3& x_in_beta);

// The moved frame (O', beta'): origin o' and basis vectors the columns of R (eq. 4.3).
struct MovedFrame {
  Vec3 origin;
  Mat3 basis;
};
MovedFrame moved_frame(const Motion& m);

}  // namespace geofig::geometry
