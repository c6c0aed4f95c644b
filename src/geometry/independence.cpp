#include "geometry/independence.h"

#include <Eigen/SVD>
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

}  // namespace geofig::geometry
