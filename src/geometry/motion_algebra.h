// Composing, inverting and interpolating rigid motions m(x) = R x + o'
// (the alibi form, eq. 4.7), and the rotations among them.
#pragma once

#include "geometry/motion.h"
#include "geometry/types.h"

namespace geofig::geometry {

// m2 after m1: x -> R2 (R1 x + o1') + o2' = (R2 R1) x + (R2 o1' + o2'),
// eq. 4.7 applied twice. Rotations compose the same way, R21 = R2 R1 (§ 36).
Motion compose(const Motion& m2, const Motion& m1);

// The motion that undoes m: x = R^T (y - o'), eq. 4.5 with R^-1 = R^T (eq. 4.12),
// i.e. (R^T, -R^T o').
Motion inverse(const Motion& m);

// m composed with itself k times; k < 0 is the inverse's power, k = 0 the identity.
// Exact: repeated composition by squaring.
Motion power(const Motion& m, long k);

// m^t for any real t: every motion is a rotation about its axis of motion
// followed by a translation along it (§ 29-31, Fig. 6.1(a)); m^t turns by
// t times the angle about the same axis and slides t times as far along it,
// so t -> m^t(x) is the helix of x about the screw axis. Equal to power() at
// whole t (to rounding). For t whole, prefer power().
Motion screw_power(const Motion& m, double t);

}  // namespace geofig::geometry
