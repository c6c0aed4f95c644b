#include "geometry/line_intersection.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "geometry/tolerance.h"

namespace geofig::geometry {

Result<LineIntersection> intersect(const Line& first, const Line& second, double tolerance) {
  const Vec3 &u = first.direction, &v = second.direction;
  if (u.norm() < kZeroLength || v.norm() < kZeroLength) {
    return make_error(ErrorKind::zero_vector, "a line needs a direction that is not zero");
  }
  // p + s u = q + t v, three equations in (s, t); parallel lines make the
  // columns dependent (|u x v| relative to |u| |v| vanishes).
  if (u.cross(v).norm() < kIndependenceTolerance * u.norm() * v.norm()) {
    return make_error(ErrorKind::singular_basis, "the two lines are parallel: they do not meet in one point");
  }
  Eigen::Matrix<double, 3, 2> M;
  M.col(0) = u;
  M.col(1) = -v;
  const Vec3 rhs = second.through - first.through;
  const Eigen::Vector2d st = M.colPivHouseholderQr().solve(rhs);
  LineIntersection r;
  r.s = st(0);
  r.t = st(1);
  const Vec3 on_first = first.through + r.s * u, on_second = second.through + r.t * v;
  const double scale = std::max({1.0, first.through.norm(), second.through.norm(), on_first.norm()});
  if ((on_first - on_second).norm() > tolerance * scale) {
    return make_error(ErrorKind::inconsistent_system, "the two lines are skew: they pass each other without meeting");
  }
  r.point = 0.5 * (on_first + on_second);
  return r;
}

}  // namespace geofig::geometry
