// Kronecker product, vectorization and matrix equations as linear systems
// (notes § 15-17, eq. 2.80-2.97).
#pragma once

#include <vector>

#include "geometry/result.h"
#include "geometry/types.h"

namespace geofig::geometry {

// A ⊗ B, the km × ln block matrix [a_ij B] (eq. 2.81).
MatX kronecker(const MatX& A, const MatX& B);

// v(A): the columns of A stacked one above another (eq. 2.83).
VecX vectorize(const MatX& A);

// The inverse of v(·) for an m × n matrix.
MatX unvectorize(const VecX& v, Eigen::Index m, Eigen::Index n);

// The permutation matrix T_{m×n} with v(A^T) = T_{m×n} v(A) for every m × n
// matrix A (§ 16); T_{n×m} = T_{m×n}^-1 = T_{m×n}^T (eq. 2.85-2.87).
MatX transposition_permutation(Eigen::Index m, Eigen::Index n);

// Solves A X B = C (eq. 2.88) through (B^T ⊗ A) v(X) = v(C) (eq. 2.92).
// Fails when the system has no solution or more than one.
Result<MatX> solve_axb_equals_c(const MatX& A, const MatX& B, const MatX& C);

// A basis of the solutions of A X B = X (eq. 2.93), the null space of
// B^T ⊗ A - I (eq. 2.94). Each element is one X; the list may be empty.
std::vector<MatX> solve_axb_equals_x(const MatX& A, const MatX& B);

// A basis of the solutions of A X B = X with X^T = X (eq. 2.95), the null
// space of the stacked system eq. 2.97. X must be square, so A and B are too.
std::vector<MatX> solve_axb_equals_x_symmetric(const MatX& A, const MatX& B);

// An orthonormal basis of the null space of M (columns), by SVD with a
// rank threshold relative to the largest singular value.
MatX null_space(const MatX& M);

}  // namespace geofig::geometry
