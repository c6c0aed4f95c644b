// The vector product in R^3 (notes § 7-9, eq. 2.38-2.53).
#pragma once

#include "geometry/types.h"

namespace geofig::geometry {

// x × y, the vector of 2×2 minors that solves [x^T; y^T] z = 0 (eq. 2.44).
Vec3 cross(const Vec3& x, const Vec3& y);

// [x]_×, the matrix with [x]_× y = x × y (eq. 2.49, 2.50); [x]_×^T = -[x]_×.
Mat3 skew(const Vec3& x);

// The right-hand side of eq. 2.47: the vector product of A x and A y computed
// from the coordinates in the old basis, A^-T / |A^-T| (x_beta × y_beta).
// Precondition: A invertible.
Vec3 cross_after_change_of_basis(const Mat3& A, const Vec3& x_in_beta, const Vec3& y_in_beta);

// The right-hand side of eq. 2.53: A^-T / |A^-T| [x_beta]_×, which equals
// [A x_beta]_× A. Precondition: A invertible.
Mat3 skew_after_change_of_basis(const Mat3& A, const Vec3& x_in_beta);

}  // namespace geofig::geometry
