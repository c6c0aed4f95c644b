#include "geometry/independence.h"

#include <Eigen/LU>
#include <Eigen/SVD>
#include <cmath>
#include <limits>
#include <iomanip>
#include <sstream>

#include "geometry/tolerance.h"

namespace geofig::geometry {

Result<bool> check_basis(const BasisMatrix& basis, const char* what) {
  if (basis.rows() != basis.cols() || basis.rows() == 0) {
    std::ostringstream m;
    m << what << " must have as many vectors as coordinates; it has " << basis.cols()
      << " vectors of dimension " << basis.rows();
    return make_error(ErrorKind::dimension_mismatch, m.str());
  }
  if (!basis.allFinite()) {
    return make_error(ErrorKind::singular_basis, std::string(what) + " has a NaN or infinite coordinate");
  }
  // The ratio of extreme singular values measures independence without
  // depending on the scale of the vectors (the determinant would).
  Eigen::JacobiSVD<MatX> svd(basis);
  const auto& s = svd.singularValues();
  const double largest = s(0);
  const double smallest = s(s.size() - 1);
  if (largest <= 0.0 || smallest <= kIndependenceTolerance * largest) {
    std::ostringstream m;
    m << "the vectors of " << what << " are not independent (rank "
      << (largest <= 0.0 ? 0 : (s.array() > kIndependenceTolerance * largest).count()) << " < " << basis.cols();
    // Nearly dependent vectors: say how far from a basis they are, so a figure
    // of numbers typed with too few digits is understood.
    if (smallest > 0.0) m << " to working precision: condition number " << std::setprecision(3) << largest / smallest;
    m << "), so it is not a basis";
    return make_error(ErrorKind::singular_basis, m.str());
  }
  return true;
}

double condition_number(const MatX& M) {
  const Eigen::JacobiSVD<MatX> svd(M);
  const auto& s = svd.singularValues();
  return s(s.size() - 1) > 0.0 ? s(0) / s(s.size() - 1) : std::numeric_limits<double>::infinity();
}

Result<MatX> checked_inverse(const MatX& M, const char* what) {
  if (M.rows() != M.cols() || M.rows() == 0) {
    return make_error(ErrorKind::dimension_mismatch, std::string(what) + " is not square: it has no inverse");
  }
  if (!M.allFinite()) return make_error(ErrorKind::singular_basis, std::string(what) + " has a NaN or infinite entry");
  // Scaled to largest entry 1 first: the cofactors of 1e200 I (1e400) would
  // overflow though its inverse, 1e-200 I, does not.
  const double scale = M.cwiseAbs().maxCoeff();
  if (scale == 0.0) return make_error(ErrorKind::singular_basis, std::string(what) + " is zero: it has no inverse");
  const MatX unit = M / scale;
  const double kappa = condition_number(unit);
  if (!(kappa * kIndependenceTolerance <= 1.0)) {
    std::ostringstream m;
    m << what << " is singular";
    if (std::isfinite(kappa)) {
      m << " to working precision: its condition number is " << std::setprecision(3) << kappa << ", above "
        << 1.0 / kIndependenceTolerance;
    }
    m << "; it has no inverse";
    return make_error(ErrorKind::singular_basis, m.str());
  }
  return MatX(unit.fullPivLu().inverse() / scale);
}

}  // namespace geofig::geometry
