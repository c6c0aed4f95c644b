// The angle-axis representation [theta, v] of rotation (notes § 7.1, § 32-33).
#pragma once

#include <array>

#include "geometry/result.h"
#include "geometry/types.h"

namespace geofig::geometry {

// [theta, v] with ||v|| = 1 (eq. 7.26).
struct AngleAxis {
  double angle;
  Vec3 axis;
};

// A unit axis from a user-given direction; fails for the zero vector.
Result<Vec3> unit_axis(const Vec3& direction);

// The projections of eq. 7.7: [v]_∥ = v v^T and [v]_⊥ = I - v v^T.
Mat3 parallel_projector(const Vec3& v);
Mat3 perpendicular_projector(const Vec3& v);

// R = [v]_∥ + cos(theta) [v]_⊥ + sin(theta) [v]_× (eq. 7.17), equal to
// I + sin(theta) [v]_× + (1 - cos theta) [v]_×^2 (eq. 7.23) and written out
// in eq. 7.25. Precondition: ||v|| = 1.
Mat3 rotation_from_angle_axis(const AngleAxis& aa);

// The decomposition of x used by Fig. 7.1: x_∥ = [v]_∥ x, x_⊥ = [v]_⊥ x and
// x_× = v × x (eq. 7.1-7.6), and its image y = R x (eq. 7.12-7.14).
struct RodriguesConstruction {
  Vec3 x_parallel, x_perp, x_cross, y;
};
RodriguesConstruction rodrigues_construction(const AngleAxis& aa, const Vec3& x);

// The representations of R by [theta, v] with theta in (-pi, pi] (§ 33):
// the two pairs [+theta, +r/sin theta], [-theta, -r/sin theta] of eq. 7.38;
// for theta = pi the two pairs [pi, ±v1/||v1||] of eq. 7.29; for the identity,
// whose pairs [0, v] are infinitely many, `identity` is set and `pairs` holds
// [0, e_z] twice as a stand-in. Precondition: R in SO(3).
struct AngleAxisPairs {
  bool identity;
  std::array<AngleAxis, 2> pairs;  // pairs[0] has theta in [0, pi]
};
AngleAxisPairs angle_axis_from_rotation(const Mat3& R);

}  // namespace geofig::geometry
