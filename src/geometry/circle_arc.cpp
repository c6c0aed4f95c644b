#include "geometry/circle_arc.h"

#include <cmath>

#include "geometry/tolerance.h"

namespace geofig::geometry {

Result<CircleArc> circle_arc(const Vec3& center, const Vec3& axis, const Vec3& from, double radius, double angle) {
  if (!(axis.norm() >= kZeroLength)) return Error{ErrorKind::zero_vector, "the arc's axis is the zero vector"};
  CircleArc a;
  a.center = center;
  a.axis = axis.normalized();
  const Vec3 perp = from - from.dot(a.axis) * a.axis;  // x_⊥ = [v]_⊥ x (eq. 7.7)
  if (!(perp.norm() >= kZeroLength)) return Error{ErrorKind::zero_vector, "the arc's from direction is along its axis"};
  a.from = perp.normalized();
  a.radius = radius;
  a.angle = angle;
  return a;
}

Result<CircleArc> arc_of_point(const Vec3& x, const Vec3& through, const Vec3& axis, double angle) {
  if (!(axis.norm() >= kZeroLength)) return Error{ErrorKind::zero_vector, "the axis is the zero vector"};
  const Vec3 v = axis.normalized();
  const Vec3 r = x - through;
  const Vec3 perp = r - r.dot(v) * v;
  if (!(perp.norm() >= kZeroLength)) return Error{ErrorKind::zero_vector, "the point lies on the axis"};
  return circle_arc(through + r.dot(v) * v, v, perp, perp.norm(), angle);
}

Vec3 point_on(const CircleArc& a, double t) {
  // x_×/||x_×|| = v × x_⊥/||x_⊥|| (eq. 7.15: ||x_×|| = ||x_⊥||)
  return a.center + a.radius * (std::cos(t) * a.from + std::sin(t) * a.axis.cross(a.from));
}

Vec3 tangent_at(const CircleArc& a, double t) {
  const Vec3 d = -std::sin(t) * a.from + std::cos(t) * a.axis.cross(a.from);
  return a.angle < 0 ? Vec3(-d) : d;
}

}  // namespace geofig::geometry
