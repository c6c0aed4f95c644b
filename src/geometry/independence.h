// Whether the columns of a matrix are linearly independent (a basis, § 1).
#pragma once

#include "geometry/result.h"
#include "geometry/types.h"

namespace geofig::geometry {

// Ok when `basis` is square and its columns are independent within
// kIndependenceTolerance; otherwise an Error of kind singular_basis saying so.
// `what` names the matrix in the message ("basis", "beta'").
Result<bool> check_basis(const BasisMatrix& basis, const char* what = "basis");

// The ratio of the largest to the smallest singular value of a square M:
// 1 for a rotation, infinite for a singular matrix, and the same for M and
// s M whatever the scale s (the determinant, s^n det M, is not).
double condition_number(const MatX& M);

// M^-1 when M is square, finite and its condition number at most
// 1 / kIndependenceTolerance: 1e-4 I and 1e200 I have inverses, a matrix of
// condition 1e17 has none worth the name (its inverse times M is not I to
// one digit). Otherwise an Error of kind singular_basis naming the condition
// number. `what` names the matrix in the message.
Result<MatX> checked_inverse(const MatX& M, const char* what = "the matrix");

}  // namespace geofig::geometry
