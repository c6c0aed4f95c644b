// The dual space and the dual basis (notes § 10-14, eq. 2.54-2.79).
#pragma once

#include "geometry/result.h"
#include "geometry/types.h"

namespace geofig::geometry {

// Coordinates of the dual basis gamma* in sigma*, from those of gamma in
// sigma: gamma*_sigma* = gamma_sigma^-T (eq. 2.79), so that the i-th dual
// vector is perpendicular to every other basis vector and c*_i . c_j = δ_ij
// (eq. 2.77, 2.78). Works in any dimension (§ 14). Fails for a dependent basis.
Result<MatX> dual_basis(const BasisMatrix& gamma);

// The value h(x) of a linear function from its coordinates in the dual basis
// and x's coordinates in the basis: h_beta*^T x_beta (eq. 2.64).
double evaluate_linear_function(const VecX& h_in_dual, const VecX& x_in_beta);

// The general form eq. 2.65 for a basis beta_bar of L* that need not be dual
// to beta: h(x) = h_beta_bar^T [b̄_i(b_j)] x_beta. Both bases are given in
// sigma / sigma* coordinates, so [b̄_i(b_j)] = beta_bar^T beta.
double evaluate_linear_function(const VecX& h_in_beta_bar, const BasisMatrix& beta_bar,
                                const BasisMatrix& beta, const VecX& x_in_beta);

// Dual coordinates under a change of basis with x_beta' = A x_beta:
// h_beta* = A^T h_beta'* (eq. 2.70) and h_beta'* = A^-T h_beta* (eq. 2.72).
VecX dual_coordinates_to_unprimed(const MatX& A, const VecX& h_in_dual_prime);
VecX dual_coordinates_to_primed(const MatX& A, const VecX& h_in_dual);

// The question of § 12: do coordinates in the basis and in its dual transform
// the same way, A = A^-T (eq. 2.75), i.e. A^T A = I (eq. 2.76)?
bool transforms_like_its_dual(const MatX& A, double tolerance = 1e-9);

}  // namespace geofig::geometry
