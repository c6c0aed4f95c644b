#include "draw/camera.h"

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

namespace geofig::draw {

Mat4 view_matrix(const Camera& c) {
  const Vec3 f = (c.target - c.eye).normalized();
  const Vec3 s = f.cross(c.up).normalized();
  const Vec3 u = s.cross(f);
  Mat4 m = Mat4::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(c.eye);
  m(1, 3) = -u.dot(c.eye);
  m(2, 3) = f.dot(c.eye);
  return m;
}

Mat4 projection_matrix(const Camera& c, double aspect, double n, double f) {
  Mat4 p = Mat4::Zero();
  if (c.projection == Projection::perspective) {
    const double t = 1.0 / std::tan(c.fov_y_deg * std::numbers::pi / 360.0);
    p(0, 0) = t / aspect;
    p(1, 1) = t;
    p(2, 2) = -(f + n) / (f - n);
    p(2, 3) = -2.0 * f * n / (f - n);
    p(3, 2) = -1.0;
  } else {
    const double h = 0.5 * c.ortho_height, w = h * aspect;
    p(0, 0) = 1.0 / w;
    p(1, 1) = 1.0 / h;
    p(2, 2) = -2.0 / (f - n);
    p(2, 3) = -(f + n) / (f - n);
    p(3, 3) = 1.0;
  }
  return p;
}

Vec3 ViewTransform::clip_to_pixel(const Vec4& clip) const {
  const Vec3 ndc = clip.head<3>() / clip.w();
  return Vec3(viewport.x + (ndc.x() + 1.0) * 0.5 * viewport.width,
              viewport.y + (1.0 - ndc.y()) * 0.5 * viewport.height, ndc.z());
}

double ViewTransform::pixels_per_unit_at(const Camera& c, const Vec3& p) const { return pixels_per_unit(c, viewport, p); }

double pixels_per_unit(const Camera& c, const Viewport& vp, const Vec3& p) {
  const double half_h = 0.5 * vp.height;
  if (c.projection == Projection::orthographic) return half_h / (0.5 * c.ortho_height);
  const double d = std::max(1e-9, view_depth(c, p));
  return half_h / (d * std::tan(c.fov_y_deg * std::numbers::pi / 360.0));
}

ViewTransform make_view_transform(const Camera& c, const Viewport& vp, double n, double f) {
  const double aspect = double(vp.width) / double(vp.height);
  return ViewTransform{projection_matrix(c, aspect, n, f) * view_matrix(c), vp};
}

Vec2 pixel_of(const Camera& c, const Viewport& vp, const Vec3& p) {
  // Any depth range gives the same x and y: rows 0, 1 and 3 of the projection hold no near or far.
  return make_view_transform(c, vp, 1.0, 2.0).world_to_pixel(p).head<2>();
}

double view_depth(const Camera& c, const Vec3& p) { return (p - c.eye).dot((c.target - c.eye).normalized()); }

}  // namespace geofig::draw
