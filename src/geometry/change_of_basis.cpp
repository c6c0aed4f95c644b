#include "geometry/change_of_basis.h"

#include <Eigen/LU>
#include <cassert>

#include "geometry/independence.h"

namespace geofig::geometry {

Result<MatX> coordinate_transform(const BasisMatrix& beta, const BasisMatrix& beta_prime) {
  if (auto ok = check_basis(beta, "beta"); !ok) return ok.error();
  if (auto ok = check_basis(beta_prime, "beta'"); !ok) return ok.error();
  if (beta.rows() != beta_prime.rows()) {
    return make_error(ErrorKind::dimension_mismatch, "beta and beta' span spaces of different dimension");
  }
  // beta = beta' A (eq. 2.14): solve rather than invert.
  return MatX(beta_prime.partialPivLu().solve(beta));
}

VecX transform_coordinates(const MatX& A, const VecX& x_in_beta) {
  assert(A.cols() == x_in_beta.size());
  return A * x_in_beta;
}

BasisMatrix primed_basis(const BasisMatrix& beta, const MatX& A) {
  assert(A.rows() == A.cols() && beta.cols() == A.rows());
  // Eq. 2.16 reads [b'_1; b'_2; b'_3] = A^-T [b_1; b_2; b_3] with vectors as
  // entries; with vectors as columns that is beta' = beta (A^-T)^T = beta A^-1.
  return beta * A.inverse();
}

}  // namespace geofig::geometry
