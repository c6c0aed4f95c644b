#include "geometry/axis_of_motion.h"


#include "geometry/rotation.h"
#include "geometry/tolerance.h"

namespace geofig::geometry {

const char* to_string(AxisOfMotionCase c) {
  switch (c) {
    case AxisOfMotionCase::identity: return "identity";
    case AxisOfMotionCase::pure_translation: return "pure_translation";
    case AxisOfMotionCase::rotation_about_origin: return "rotation_about_origin";
    case AxisOfMotionCase::pure_rotation: return "pure_rotation";
    case AxisOfMotionCase::screw: return "screw";
  }
  return "?";
}

AxisOfMotion axis_of_motion(const Motion& m) {
  AxisOfMotion a{};
  const Vec3& o = m.o_prime;
  const double angle = rotation_angle(m.R);
  const bool moves = o.norm() > kZeroLength;
  a.angle = angle;
  auto r = rotation_axis(m.R);
  if (!r) {  // R = I, rank(R - I) = 0: eq. 6.3 holds for every x (case i)
    a.kind = moves ? AxisOfMotionCase::pure_translation : AxisOfMotionCase::identity;
    a.direction = moves ? Vec3(o.normalized()) : Vec3::UnitZ();
    a.point = Vec3::Zero();
    a.P_rotated = a.point;
    a.P_moved = o;
    a.o_prime_r = o;
    a.o_prime_sigma = Vec3::Zero();
    a.translation = o.norm();
    return a;
  }
  a.direction = *r;
  a.o_prime_r = a.direction.dot(o) * a.direction;  // § 30: o' = o'_r + o'_sigma
  a.o_prime_sigma = o - a.o_prime_r;
  a.translation = a.direction.dot(o);
  // Points of the axis satisfy (R - I) x + o' in null(R - I) = span(r) (§ 29,
  // case iv), and the range of R - I is sigma, so (R - I) x = -o'_sigma. Its
  // solutions are the line a; the one in sigma is P (Fig. 6.2). On sigma,
  // R - I is invertible for R != I, so solve there, in an orthonormal basis
  // E = [e1 e2] of sigma: (E^T (R - I) E) c = -E^T o'_sigma, P = E c.
  Eigen::Matrix<double, 3, 2> E;
  E.col(0) = a.direction.unitOrthogonal();
  E.col(1) = a.direction.cross(E.col(0));
  const Mat2 M = E.transpose() * (m.R - Mat3::Identity()) * E;
  const Vec2 c = M.partialPivLu().solve(Vec2(-E.transpose() * a.o_prime_sigma));
  a.point = E * c;
  a.P_rotated = m.R * a.point;
  a.P_moved = a.P_rotated + o;
  const double scale = std::max(1.0, o.norm());
  if (!moves) {
    a.kind = AxisOfMotionCase::rotation_about_origin;  // case ii
  } else if (a.o_prime_r.norm() <= 1e-12 * scale) {
    a.kind = AxisOfMotionCase::pure_rotation;  // case iii
  } else {
    a.kind = AxisOfMotionCase::screw;  // case iv
  }
  return a;
}

}  // namespace geofig::geometry
