// The eigenvectors of a rotation matrix (notes § 5.1.3), for its eigenvalues
// lambda1 = 1 and the conjugate pair lambda2,3 = e^(+-i theta) of § 5.1.2
// (rotation_eigenvalues, rotation.h).
#pragma once

#include "geometry/result.h"
#include "geometry/types.h"

namespace geofig::geometry {

// Real vectors v, a, b, orthonormal and right-handed as (a, b, v) is not:
// b = a x v, with R v = v and R (a + i b) = e^(i theta) (a + i b), so the
// eigenvector of lambda2 is a + i b and that of lambda3 its conjugate a - i b.
// For theta = pi (§ 26) a and b span the real eigenspace of -1. Fails for
// the identity, whose eigenvectors are every vector (§ 25). Precondition:
// R in SO(3).
struct RotationEigenvectors {
  Vec3 v, a, b;
};
Result<RotationEigenvectors> rotation_eigenvectors(const Mat3& R);

}  // namespace geofig::geometry
