// The axis of motion of m(x) = R x + o' (notes ch. 6, § 29-31).
#pragma once

#include "geometry/motion.h"
#include "geometry/types.h"

namespace geofig::geometry {

// The four cases of § 29 for equation 6.3, (R - I)((R - I) x + o') = 0.
enum class AxisOfMotionCase {
  identity,             // (i) R = I and o' = 0: every point is fixed, no axis is singled out
  pure_translation,     // (i) R = I, o' != 0: every line parallel to o' is an axis
  rotation_about_origin,// (ii) R != I, o' = 0: the axis is the rotation axis r through O
  pure_rotation,        // (iii) o' != 0 in the span of R - I: a rotation about a parallel to r
  screw,                // (iv) o' not in the span of R - I: rotation about a, then translation along it
};

const char* to_string(AxisOfMotionCase c);

// The geometry of Fig. 6.2: the rotation axis r (a unit vector through O),
// the plane sigma through O perpendicular to r, the axis of motion a through
// P in sigma with direction r, P' = R P (rotated in sigma) and P'' = P' + o'
// (translated back onto a), o' split into o'_r along r and o'_sigma in sigma.
// The motion is the rotation about a by `angle` followed by the translation
// `translation` = o'_r . r along it (Fig. 6.1(a)).
//
// For the pure translation, `direction` is o'/||o'|| and `point` is O (one of
// the axes); for the identity, `direction` is e_z and `point` O, both stand-ins.
struct AxisOfMotion {
  AxisOfMotionCase kind;
  Vec3 direction;    // unit vector of a (and of r)
  Vec3 point;        // P: the point of a in sigma
  Vec3 P_rotated;    // P' = R P
  Vec3 P_moved;      // P'' = m(P) = P' + o', on a
  Vec3 o_prime_r;    // component of o' along r
  Vec3 o_prime_sigma;// component of o' in sigma
  double angle;      // rotation angle about a, in [0, pi]
  double translation;// signed length of the translation along `direction`
};

// Precondition: m.R in SO(3) (make_motion checks it).
AxisOfMotion axis_of_motion(const Motion& m);

}  // namespace geofig::geometry
