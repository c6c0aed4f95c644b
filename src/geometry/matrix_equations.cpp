#include "geometry/matrix_equations.h"

#include <Eigen/SVD>
#include <algorithm>
#include <cassert>
#include <limits>
#include <sstream>

namespace geofig::geometry {

MatX kronecker(const MatX& A, const MatX& B) {
  MatX C(A.rows() * B.rows(), A.cols() * B.cols());
  for (Eigen::Index i = 0; i < A.rows(); ++i) {
    for (Eigen::Index j = 0; j < A.cols(); ++j) {
      C.block(i * B.rows(), j * B.cols(), B.rows(), B.cols()) = A(i, j) * B;  // eq. 2.81
    }
  }
  return C;
}

VecX vectorize(const MatX& A) {
  // Eigen stores column-major, which is exactly the stacking of eq. 2.83,
  // but spell it out so the meaning does not hang on a storage order.
  VecX v(A.size());
  for (Eigen::Index j = 0; j < A.cols(); ++j) v.segment(j * A.rows(), A.rows()) = A.col(j);
  return v;
}

MatX unvectorize(const VecX& v, Eigen::Index m, Eigen::Index n) {
  assert(v.size() == m * n);
  MatX A(m, n);
  for (Eigen::Index j = 0; j < n; ++j) A.col(j) = v.segment(j * m, m);
  return A;
}

MatX transposition_permutation(Eigen::Index m, Eigen::Index n) {
  // Element a_ij sits at i + j m in v(A) and at j + i n in v(A^T).
  MatX T = MatX::Zero(m * n, m * n);
  for (Eigen::Index i = 0; i < m; ++i) {
    for (Eigen::Index j = 0; j < n; ++j) T(j + i * n, i + j * m) = 1.0;
  }
  return T;
}

namespace {

struct Svd {
  Eigen::JacobiSVD<MatX> svd;
  double threshold;
  Eigen::Index rank;
};

Svd decompose(const MatX& M) {
  Eigen::JacobiSVD<MatX> svd(M, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const auto& s = svd.singularValues();
  const double largest = s.size() > 0 ? s(0) : 0.0;
  const double threshold =
      double(std::max(M.rows(), M.cols())) * std::numeric_limits<double>::epsilon() * std::max(largest, 1.0) * 16;
  const Eigen::Index rank = (s.array() > threshold).count();
  return Svd{std::move(svd), threshold, rank};
}

}  // namespace

MatX null_space(const MatX& M) {
  Svd d = decompose(M);
  const MatX& V = d.svd.matrixV();
  return V.rightCols(M.cols() - d.rank);
}

Result<MatX> solve_axb_equals_c(const MatX& A, const MatX& B, const MatX& C) {
  if (A.rows() != C.rows() || B.cols() != C.cols()) {
    return make_error(ErrorKind::dimension_mismatch, "A X B = C needs A with C's rows and B with C's columns");
  }
  const MatX M = kronecker(B.transpose(), A);  // eq. 2.89, 2.92
  const VecX c = vectorize(C);
  Svd d = decompose(M);
  if (d.rank < M.cols()) {
    std::ostringstream m;
    m << "A X B = C has no unique solution: (B^T ⊗ A) has rank " << d.rank << " < " << M.cols()
      << " unknowns";
    return make_error(ErrorKind::not_unique, m.str());
  }
  const VecX x = d.svd.solve(c);
  if ((M * x - c).norm() > 1e-9 * std::max(1.0, c.norm())) {
    return make_error(ErrorKind::inconsistent_system, "A X B = C has no solution");
  }
  return unvectorize(x, A.cols(), B.rows());
}

namespace {
std::vector<MatX> as_matrices(const MatX& basis, Eigen::Index m, Eigen::Index n) {
  std::vector<MatX> out;
  for (Eigen::Index k = 0; k < basis.cols(); ++k) out.push_back(unvectorize(basis.col(k), m, n));
  return out;
}
}  // namespace

std::vector<MatX> solve_axb_equals_x(const MatX& A, const MatX& B) {
  // X is k × l with A k × k and B l × l, so that A X B has X's shape.
  assert(A.rows() == A.cols() && B.rows() == B.cols());
  const Eigen::Index n = A.rows() * B.rows();
  const MatX M = kronecker(B.transpose(), A) - MatX::Identity(n, n);  // eq. 2.94
  return as_matrices(null_space(M), A.rows(), B.rows());
}

std::vector<MatX> solve_axb_equals_x_symmetric(const MatX& A, const MatX& B) {
  assert(A.rows() == A.cols() && B.rows() == B.cols() && A.rows() == B.rows());
  const Eigen::Index m = A.rows();
  const MatX I = MatX::Identity(m * m, m * m);
  MatX stacked(2 * m * m, m * m);  // eq. 2.97
  stacked << transposition_permutation(m, m) - I, kronecker(B.transpose(), A) - I;
  return as_matrices(null_space(stacked), m, m);
}

}  // namespace geofig::geometry
