#include "geometry/rotation_space.h"

#include <cassert>
#include <cmath>

#include "geometry/euler_vector.h"

namespace geofig::geometry {

const char* to_string(RotationDiagram d) {
  switch (d) {
    case RotationDiagram::cylinder: return "cylinder";
    case RotationDiagram::cone: return "cone";
    case RotationDiagram::disc: return "disc";
    case RotationDiagram::sphere: return "sphere";
  }
  return "?";
}

Vec3 diagram_point(RotationDiagram d, const AngleAxis& aa) {
  assert(std::abs(aa.axis(2)) < 1e-9 && std::abs(aa.axis.norm() - 1.0) < 1e-9);
  const double t = aa.angle;
  const Vec3& v = aa.axis;
  switch (d) {
    case RotationDiagram::cylinder: return Vec3(v(0), v(1), t);          // [theta, v]
    case RotationDiagram::cone: return Vec3(t * v(0), t * v(1), t);      // [theta, theta v]
    case RotationDiagram::disc: return Vec3(t * v(0), t * v(1), 0.0);    // e = theta v (eq. 7.39)
    case RotationDiagram::sphere: {
      const Quaternion q = quaternion_from_angle_axis(aa);               // eq. 7.52
      return Vec3(q(1), q(2), q(0));
    }
  }
  return Vec3::Zero();
}

Vec3 antipode(const Vec3& sphere_point) { return -sphere_point; }

Quaternion diagram_point_rotation(RotationDiagram d, const Vec3& p) {
  switch (d) {
    case RotationDiagram::cylinder: {
      const Vec3 v(p(0), p(1), 0.0);
      return quaternion_from_angle_axis(AngleAxis{p(2), v.normalized()});
    }
    case RotationDiagram::cone: {
      const double t = p(2);
      if (std::abs(t) < 1e-15) return Quaternion(1, 0, 0, 0);  // the apex: only [0, 0] is the identity
      return quaternion_from_angle_axis(AngleAxis{t, Vec3(p(0) / t, p(1) / t, 0.0)});
    }
    case RotationDiagram::disc:
      return quaternion_from_rotation(exp_euler_vector(Vec3(p(0), p(1), 0.0)));
    case RotationDiagram::sphere:
      return Quaternion(p(2), p(0), p(1), 0.0).normalized();
  }
  return Quaternion(1, 0, 0, 0);
}

bool same_rotation(RotationDiagram d, const Vec3& a, const Vec3& b, double tolerance) {
  const Quaternion qa = diagram_point_rotation(d, a), qb = diagram_point_rotation(d, b);
  return 1.0 - std::abs(qa.dot(qb)) <= tolerance;
}

Quaternion canonical_quaternion(const Quaternion& q) {
  for (Eigen::Index i = 0; i < 4; ++i) {
    if (std::abs(q(i)) > 1e-12) return q(i) > 0 ? q : Quaternion(-q);
  }
  return q;
}

}  // namespace geofig::geometry
