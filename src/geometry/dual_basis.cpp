#include "geometry/dual_basis.h"

#include <Eigen/LU>
#include <cassert>

#include "geometry/independence.h"

namespace geofig::geometry {

Result<MatX> dual_basis(const BasisMatrix& gamma) {
  if (auto ok = check_basis(gamma, "the basis"); !ok) {
    return make_error(ok.error().kind, ok.error().message + "; it has no dual basis");
  }
  return MatX(gamma.inverse().transpose());  // eq. 2.79
}

double evaluate_linear_function(const VecX& h_in_dual, const VecX& x_in_beta) {
  assert(h_in_dual.size() == x_in_beta.size());
  return h_in_dual.dot(x_in_beta);  // eq. 2.64
}

double evaluate_linear_function(const VecX& h_in_beta_bar, const BasisMatrix& beta_bar,
                                const BasisMatrix& beta, const VecX& x_in_beta) {
  const MatX pairing = beta_bar.transpose() * beta;  // [b̄_i(b_j)], eq. 2.61 with 2.64
  return h_in_beta_bar.dot(pairing * x_in_beta);     // eq. 2.65
}

VecX dual_coordinates_to_unprimed(const MatX& A, const VecX& h_in_dual_prime) {
  return A.transpose() * h_in_dual_prime;  // eq. 2.70
}

VecX dual_coordinates_to_primed(const MatX& A, const VecX& h_in_dual) {
  // eq. 2.72; solve A^T y = h instead of forming A^-T.
  return A.transpose().partialPivLu().solve(h_in_dual);
}

bool transforms_like_its_dual(const MatX& A, double tolerance) {
  if (A.rows() != A.cols()) return false;
  const MatX I = MatX::Identity(A.rows(), A.cols());
  return (A.transpose() * A - I).norm() <= tolerance;  // eq. 2.76
}

}  // namespace geofig::geometry
