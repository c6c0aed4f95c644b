// Euler angles: a rotation as three turns about coordinate axes, in all
// twelve axis sequences, about rotating (intrinsic) or fixed (extrinsic) axes.
// The notes represent rotations by matrices, angle-axis, Euler vectors and
// quaternions (ch. 7); Euler angles are the parameters robot manipulators and
// textbooks (Siciliano et al., "Robotics", § 2.4; Craig, § 2.8) also use, and
// they are named here as there: the sequence of axes, e.g. ZYX, and whether
// each turn is about the axes as already turned (intrinsic, z-y'-x'') or
// about the fixed axes of the world (extrinsic).
#pragma once

#include <array>
#include <optional>
#include <string>

#include "geometry/types.h"

namespace geofig::geometry {

// Axes 0, 1, 2 = x, y, z. A sequence is Tait-Bryan (three different axes:
// xyz yzx zxy xzy zyx yxz) or proper Euler (first = last: xyx xzx yxy yzy zxz zyz).
struct EulerSequence {
  std::array<int, 3> axes;
  bool intrinsic = true;
};

// "zyx", "ZYX", "zxz"…: nullopt for anything else (two equal neighbours, other letters).
std::optional<EulerSequence> parse_euler_sequence(const std::string& name, bool intrinsic);

// The rotation about one coordinate axis (eq. 7.25 with v = e_axis).
Mat3 axis_rotation(int axis, double angle);

// Intrinsic (a, b, c) about axes (i, j, k): R = R_i(a) R_j(b) R_k(c), each
// turn about the axes the earlier ones produced. Extrinsic: R = R_k(c) R_j(b)
// R_i(a), the first turn applied first, about the fixed axes.
Mat3 rotation_from_euler(const EulerSequence& s, const std::array<double, 3>& angles);

struct EulerAngles {
  std::array<double, 3> angles;  // in the order of the sequence
  bool gimbal_lock;              // the middle angle at its singular value: a and c not unique
};

// The angles of R in a sequence: the middle angle in [-pi/2, pi/2]
// (Tait-Bryan) or [0, pi] (proper Euler), the others in (-pi, pi]. At gimbal
// lock (the first and last axes aligned) only their sum or difference is
// determined: the last angle of the sequence, c, is set to 0, whether the
// sequence is intrinsic or extrinsic. Precondition: R in SO(3).
EulerAngles euler_from_rotation(const EulerSequence& s, const Mat3& R);

}  // namespace geofig::geometry
