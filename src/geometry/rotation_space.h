// The topology of the space of rotations, for axes in the xy plane
// (notes § 7.4, Fig. 7.2): where a rotation lands in each diagram, and which
// points of a diagram are the same rotation.
#pragma once

#include "geometry/angle_axis.h"
#include "geometry/quaternion.h"
#include "geometry/types.h"

namespace geofig::geometry {

enum class RotationDiagram {
  cylinder,  // [theta, v] -> (v1, v2, theta): radius 1, height theta in (-pi, pi]
  cone,      // [theta, theta v] -> (theta v1, theta v2, theta): the double cone
  disc,      // the Euler vector theta v -> (theta v1, theta v2, 0): radius pi
  sphere,    // the unit quaternion -> (q2, q3, q1): q1 >= 0 is the upper hemisphere
};

const char* to_string(RotationDiagram d);

// The point of [theta, v] in a diagram. Preconditions: ||v|| = 1, v3 = 0
// (the diagrams of § 7.4 show axes in the xy plane) and theta in (-pi, pi].
// The sphere diagram places the quaternion of eq. 7.52, which for theta in
// (-pi, pi] has q1 >= 0: both halves of the cone land on the upper hemisphere.
Vec3 diagram_point(RotationDiagram d, const AngleAxis& aa);

// The antipode of a sphere-diagram point, -q: the lower (green) hemisphere.
Vec3 antipode(const Vec3& sphere_point);

// The unit quaternion of the rotation a diagram point stands for (the
// inverse of diagram_point up to the sign of q).
Quaternion diagram_point_rotation(RotationDiagram d, const Vec3& p);

// Whether two points of one diagram are the same rotation: on the cylinder
// every point of the middle circle (theta = 0) is the identity and opposite
// points of the top rim (theta = pi) are one rotation, which the bottom rim
// (theta -> -pi) approaches; on the cone the two halves [theta, v] and
// [-theta, -v] meet; on the disc, opposite boundary points (pi v, -pi v); on
// the sphere, antipodes q and -q. Decided by comparing the rotations
// themselves, |<q_a, q_b>| = 1, so no case is special-cased.
bool same_rotation(RotationDiagram d, const Vec3& a, const Vec3& b, double tolerance = 1e-9);

// One representative quaternion per rotation (q1 > 0, or the first non-zero
// component positive when q1 = 0), so equal rotations share a key (and a colour).
Quaternion canonical_quaternion(const Quaternion& q);

}  // namespace geofig::geometry
