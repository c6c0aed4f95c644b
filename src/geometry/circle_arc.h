// The circular arc a point sweeps when it turns about an axis (notes § 7.1):
// by eq. 7.12, x turned by t about the unit axis v is
//   y(t) = x_∥ + ||x_⊥|| (cos t  x_⊥/||x_⊥|| + sin t  x_×/||x_×||),
// a circle in the plane through x_∥ perpendicular to v. Arcs of figures (the
// angle of a rotation, a point's path about an axis, the circles of the
// rotation-space diagrams) are this one curve, kept analytic so that each back
// end samples it as finely as its view needs.
#pragma once

#include "geometry/result.h"
#include "geometry/types.h"

namespace geofig::geometry {

struct CircleArc {
  Vec3 center = Vec3::Zero();   // x_∥ in eq. 7.12: where the axis meets the arc's plane
  Vec3 axis = Vec3::UnitZ();    // unit
  Vec3 from = Vec3::UnitX();    // unit, perpendicular to axis: the direction of y(0) - center
  double radius = 1;            // ||x_⊥||
  double angle = 0;             // the turn, right-handed about axis (negative: the other way)
};

// The arc about the axis through `center` with direction `axis`, starting in
// direction `from` (its part along the axis is dropped) at distance `radius`.
// Fails when the axis is zero or `from` lies along it.
Result<CircleArc> circle_arc(const Vec3& center, const Vec3& axis, const Vec3& from, double radius, double angle);

// The arc the point x sweeps when it turns by `angle` about the line through
// `through` with direction `axis` (eq. 7.12 applied to x - through). Fails
// when the axis is zero or x lies on it.
Result<CircleArc> arc_of_point(const Vec3& x, const Vec3& through, const Vec3& axis, double angle);

// y(t) of eq. 7.12, t in [0, angle].
Vec3 point_on(const CircleArc& arc, double t);

// The unit tangent at y(t), pointing the way the arc runs (towards growing |t|).
Vec3 tangent_at(const CircleArc& arc, double t);

}  // namespace geofig::geometry
