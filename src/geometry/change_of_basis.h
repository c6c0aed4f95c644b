// Change of coordinates induced by a change of basis (notes § 2-3, eq. 2.2-2.17).
#pragma once

#include "geometry/result.h"
#include "geometry/types.h"

namespace geofig::geometry {

// The matrix A transforming coordinates of a vector from basis beta to basis
// beta' (eq. 2.8: x_beta' = A x_beta). Its columns are the coordinates of the
// vectors of beta in beta' (eq. 2.9), so beta = beta' A (eq. 2.14) and
// A = beta'^-1 beta. Both bases are given by their coordinates in the standard
// basis sigma. Fails when either is not a basis.
Result<MatX> coordinate_transform(const BasisMatrix& beta, const BasisMatrix& beta_prime);

// x_beta' = A x_beta (eq. 2.7, 2.8).
VecX transform_coordinates(const MatX& A, const VecX& x_in_beta);

// The basis beta' = beta A^-1 (eq. 2.15); equivalently each b'_i is the
// combination of the b_j with the i-th row of A^-T (eq. 2.16, 2.17).
// Precondition: A invertible.
BasisMatrix primed_basis(const BasisMatrix& beta, const MatX& A);

}  // namespace geofig::geometry
