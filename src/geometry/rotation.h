// The rotation matrix and its properties (notes § 23-28, ch. 5).
#pragma once

#include <array>
#include <complex>

#include "geometry/result.h"
#include "geometry/tolerance.h"
#include "geometry/types.h"

namespace geofig::geometry {

// The 2D rotation matrix [[a11, -a21], [a21, a11]] (eq. 4.10) for the angle
// theta, with a11 = cos theta and a21 = sin theta (the set square of Fig. 4.2).
Mat2 rotation_2d(double theta);

// How far a matrix is from SO(3): the residual of R^T R = I (eq. 4.24) and
// the determinant, which splits orthonormal matrices into rotations (+1) and
// reflections (-1, eq. 4.25, 4.26).
struct OrthonormalityReport {
  double orthonormality_residual;  // ||R^T R - I||_F
  double determinant;
};
OrthonormalityReport measure_orthonormality(const Mat3& R);

// Ok when R is in SO(3) within `tolerance`; otherwise an Error of kind
// not_orthonormal or reflection whose message gives the measured numbers.
Result<Mat3> check_rotation(const Mat3& R, double tolerance = kRotationTolerance);

// [r32-r23, r13-r31, r21-r12] (eq. 5.55), which equals 2 sin(theta) v
// (eq. 7.34): the axis's direction for 0 < theta < pi, however small theta.
Vec3 rotation_axis_vector(const Mat3& R);

// A unit vector of the rotation axis, the eigenvector for eigenvalue 1
// (§ 5.1.4): from [r32-r23, r13-r31, r21-r12] when R is not symmetric
// (eq. 5.55), else from the largest column of R + I (eq. 5.56). Fails for the
// identity, whose axis is not determined. Precondition: R in SO(3).
Result<Vec3> rotation_axis(const Mat3& R);

// The rotation angle theta in [0, pi] with cos theta = (trace R - 1) / 2
// (eq. 5.66), computed as atan2 of the sine (eq. 7.35) and the cosine so it
// stays accurate near 0 and pi. Precondition: R in SO(3).
double rotation_angle(const Mat3& R);

// The eigenvalues 1, cos theta + i sin theta, cos theta - i sin theta
// (§ 5.1.2 and eq. 5.62-5.66). Precondition: R in SO(3).
std::array<std::complex<double>, 3> rotation_eigenvalues(const Mat3& R);

}  // namespace geofig::geometry
