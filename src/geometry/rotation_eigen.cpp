#include "geometry/rotation_eigen.h"

#include <cmath>

#include "geometry/rotation.h"

namespace geofig::geometry {

Result<RotationEigenvectors> rotation_eigenvectors(const Mat3& R) {
  const auto axis = rotation_axis(R);  // § 5.1.4
  if (!axis) return make_error(ErrorKind::not_unique, "every vector is an eigenvector of the identity (§ 25): it has no axis to single out");
  const Vec3 v = axis->normalized();
  // a: perpendicular to v, from the coordinate axis least along v, so the
  // cross product is far from zero.
  Eigen::Index k = 0;
  v.cwiseAbs().minCoeff(&k);
  const Vec3 a = v.cross(Vec3::Unit(k)).normalized();
  // R a = cos(theta) a + sin(theta) v x a (eq. 7.17) = cos a - sin b with b = a x v,
  // and R b = sin a + cos b: R (a + i b) = e^(i theta) (a + i b).
  return RotationEigenvectors{v, a, a.cross(v)};
}

}  // namespace geofig::geometry
