// Whether the columns of a matrix are linearly independent (a basis, § 1).
#pragma once

#include "geometry/result.h"
#include "geometry/types.h"

namespace geofig::geometry {

// Ok when `basis` is square and its columns are independent within
// kIndependenceTolerance; otherwise an Error of kind singular_basis saying so.
// `what` names the matrix in the message ("basis", "beta'").
Result<bool> check_basis(const BasisMatrix& basis, const char* what = "basis");

}  // namespace geofig::geometry
