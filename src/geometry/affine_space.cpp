#include "geometry/affine_space.h"

#include <Eigen/LU>
#include <cassert>
#include <cmath>
#include <vector>

#include "geometry/independence.h"

namespace geofig::geometry {

VecX free_vector(const VecX& x, const VecX& y) {
  assert(x.size() == y.size());
  return y - x;
}

VecX attach(const VecX& a, const VecX& v) {
  assert(a.size() == v.size());
  return a + v;
}

Result<AffineFrame> make_affine_frame(VecX origin, BasisMatrix basis) {
  if (auto ok = check_basis(basis, "the frame's basis"); !ok) return ok.error();
  if (origin.size() != basis.rows()) {
    return make_error(ErrorKind::dimension_mismatch, "the frame's origin and basis have different dimensions");
  }
  return AffineFrame{std::move(origin), std::move(basis)};
}

VecX coordinates_in(const AffineFrame& frame, const VecX& x_in_world) {
  return frame.basis.partialPivLu().solve(free_vector(frame.origin, x_in_world));
}

VecX point_from(const AffineFrame& frame, const VecX& x_in_frame) {
  return attach(frame.origin, frame.basis * x_in_frame);
}

AffineChange affine_change(const AffineFrame& from_primed, const AffineFrame& to_unprimed) {
  const auto lu = to_unprimed.basis.partialPivLu();
  return AffineChange{lu.solve(from_primed.basis),
                      lu.solve(free_vector(to_unprimed.origin, from_primed.origin))};
}

Result<SolutionSpace> solve_linear_system(const MatX& M, const VecX& b) {
  assert(M.rows() == b.size());
  // Gauss-Jordan elimination on [M | b] to reduced row echelon form, with
  // partial pivoting inside each column so the arithmetic stays stable.
  MatX R(M.rows(), M.cols() + 1);
  R << M, b;
  const double scale = std::max(1.0, R.cwiseAbs().maxCoeff());
  const double eps = 1e-12 * scale;
  std::vector<Eigen::Index> pivot_cols;
  Eigen::Index row = 0;
  for (Eigen::Index col = 0; col < M.cols() && row < M.rows(); ++col) {
    Eigen::Index best = row;
    R.col(col).segment(row, M.rows() - row).cwiseAbs().maxCoeff(&best);
    best += row;
    if (std::abs(R(best, col)) <= eps) continue;  // a free unknown
    R.row(row).swap(R.row(best));
    R.row(row) /= R(row, col);
    for (Eigen::Index r = 0; r < M.rows(); ++r) {
      if (r != row) R.row(r) -= R(r, col) * R.row(row);
    }
    pivot_cols.push_back(col);
    ++row;
  }
  for (Eigen::Index r = row; r < M.rows(); ++r) {
    if (std::abs(R(r, M.cols())) > eps) {
      return make_error(ErrorKind::inconsistent_system, "the linear system has no solution");
    }
  }
  std::vector<bool> is_pivot(M.cols(), false);
  for (auto c : pivot_cols) is_pivot[c] = true;

  SolutionSpace s{VecX::Zero(M.cols()), MatX::Zero(M.cols(), M.cols() - Eigen::Index(pivot_cols.size()))};
  for (size_t k = 0; k < pivot_cols.size(); ++k) s.particular(pivot_cols[k]) = R(Eigen::Index(k), M.cols());
  Eigen::Index h = 0;
  for (Eigen::Index free = 0; free < M.cols(); ++free) {
    if (is_pivot[free]) continue;
    s.homogeneous(free, h) = 1.0;
    for (size_t k = 0; k < pivot_cols.size(); ++k) s.homogeneous(pivot_cols[k], h) = -R(Eigen::Index(k), free);
    ++h;
  }
  return s;
}

}  // namespace geofig::geometry
