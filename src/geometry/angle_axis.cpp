#include "geometry/angle_axis.h"

#include <cmath>
#include <numbers>

#include "geometry/rotation.h"
#include "geometry/tolerance.h"
#include "geometry/vector_product.h"

namespace geofig::geometry {

Result<Vec3> unit_axis(const Vec3& direction) {
  if (!direction.allFinite()) return make_error(ErrorKind::zero_vector, "the axis has a NaN or infinite coordinate");
  const double n = direction.stableNorm();  // [1e200, 0, 0] is an axis too: no overflowed square
  if (n < kZeroLength) return make_error(ErrorKind::zero_vector, "the axis is the zero vector and has no direction");
  return Vec3(direction / n);
}

Mat3 parallel_projector(const Vec3& v) { return v * v.transpose(); }                     // eq. 7.7
Mat3 perpendicular_projector(const Vec3& v) { return Mat3::Identity() - v * v.transpose(); }  // eq. 7.7

Mat3 rotation_from_angle_axis(const AngleAxis& aa) {
  const Vec3& v = aa.axis;
  return parallel_projector(v) + std::cos(aa.angle) * perpendicular_projector(v) +
         std::sin(aa.angle) * skew(v);  // eq. 7.17
}

RodriguesConstruction rodrigues_construction(const AngleAxis& aa, const Vec3& x) {
  const Vec3& v = aa.axis;
  RodriguesConstruction c;
  c.x_parallel = parallel_projector(v) * x;     // eq. 7.4
  c.x_perp = perpendicular_projector(v) * x;    // eq. 7.5
  c.x_cross = cross(v, x);                      // eq. 7.6
  c.y = c.x_parallel + std::cos(aa.angle) * c.x_perp + std::sin(aa.angle) * c.x_cross;  // eq. 7.13
  return c;
}

AngleAxisPairs angle_axis_from_rotation(const Mat3& R) {
  const double theta = rotation_angle(R);  // eq. 7.37, in [0, pi]
  auto axis = rotation_axis(R);
  if (!axis) {
    const AngleAxis id{0.0, Vec3::UnitZ()};
    return AngleAxisPairs{true, {id, id}};
  }
  const Vec3 v = *axis;
  if (theta >= std::numbers::pi) {
    return AngleAxisPairs{false, {AngleAxis{std::numbers::pi, v}, AngleAxis{std::numbers::pi, -v}}};  // eq. 7.29
  }
  return AngleAxisPairs{false, {AngleAxis{theta, v}, AngleAxis{-theta, -v}}};  // eq. 7.38
}

}  // namespace geofig::geometry
