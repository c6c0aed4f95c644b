// Unit quaternions q = [cos(theta/2), v sin(theta/2)] (notes § 7.3, § 34-37).
// Components are numbered as in the notes: q(0) = q1 is the scalar part.
#pragma once

#include "geometry/angle_axis.h"
#include "geometry/result.h"
#include "geometry/types.h"

namespace geofig::geometry {

using Quaternion = Vec4;  // [q1 q2 q3 q4], q1 scalar

// Normalises a user-given quaternion; fails for zero or non-finite.
Result<Quaternion> unit_quaternion(const Quaternion& q);

// q from [theta, v] (eq. 7.52).
Quaternion quaternion_from_angle_axis(const AngleAxis& aa);

// R(q), second-order polynomials in q (eq. 7.62). Precondition: ||q|| = 1.
Mat3 rotation_from_quaternion(const Quaternion& q);

// The quaternion of R with q1 >= 0 (§ 35): eq. 7.69 where trace R + 1 is not
// small; otherwise (theta near pi, where eq. 7.69 divides by almost zero) the
// same relations solved for the largest of |q2|, |q3|, |q4| from the diagonal
// of eq. 7.62. -q is the same rotation. Precondition: R in SO(3).
Quaternion quaternion_from_rotation(const Mat3& R);

// The product q p with R(q p) = R(q) R(p) (eq. 7.112-7.114).
Quaternion quaternion_product(const Quaternion& q, const Quaternion& p);

// The conjugate [q1, -q2, -q3, -q4], the inverse of a unit quaternion.
Quaternion quaternion_conjugate(const Quaternion& q);

// Spherical linear interpolation from q0 (t = 0) to q1 (t = 1) along the
// shorter great arc of the unit sphere (q1 is replaced by -q1, the same
// rotation, when <q0, q1> < 0): the rotation turns at a constant angular
// speed about a fixed axis. The product form q0 (q0^-1 q1)^t of eq. 7.114,
// normalised: a unit quaternion for every t, extrapolation included.
Quaternion slerp(const Quaternion& q0, const Quaternion& q1, double t);

// R(q) x computed as q p(x) q^-1 with p(x) = [0, x] (eq. 7.115-7.117).
Vec3 rotate_by_quaternion(const Quaternion& q, const Vec3& x);

}  // namespace geofig::geometry
