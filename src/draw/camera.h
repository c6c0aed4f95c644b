// The camera of a panel and the named coordinate spaces on the way from the
// world to a pixel (after tinyrenderer):
//   world --view--> eye --projection--> clip --/w--> ndc --viewport--> pixel
// Pixels have their origin at the top-left of the image, y down, as PNG rows.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace geofig::draw {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Vec4 = Eigen::Vector4d;
using Mat4 = Eigen::Matrix4d;

enum class Projection { perspective, orthographic };

struct Camera {
  Projection projection = Projection::perspective;
  Vec3 eye{4, -6, 3};
  Vec3 target{0, 0, 0};
  Vec3 up{0, 0, 1};
  double fov_y_deg = 30;      // perspective: vertical field of view
  double ortho_height = 4;    // orthographic: world height of the view
  double near = 0, far = 0;   // 0 = fitted to the scene by the renderer
};

// The eye (camera) frame: x right, y up, looking down -z (OpenGL convention).
Mat4 view_matrix(const Camera& c);

// OpenGL clip space for the given aspect (width / height) and depth range.
Mat4 projection_matrix(const Camera& c, double aspect, double near, double far);

// A pixel rectangle of the image: x, y of its top-left corner, width, height.
struct Viewport {
  int x = 0, y = 0, width = 0, height = 0;
};

// The full transform world -> pixel for one panel, with its depth range.
struct ViewTransform {
  Mat4 world_to_clip;
  Viewport viewport;
  // clip -> pixel (x right, y down) and NDC depth in [-1, 1].
  Vec3 clip_to_pixel(const Vec4& clip) const;
  // world -> pixel (x, y) and NDC depth z.
  Vec3 world_to_pixel(const Vec3& p) const { return clip_to_pixel(world_to_clip * Vec4(p.x(), p.y(), p.z(), 1.0)); }
  // Pixels per world unit at a world point, for a length across the view direction.
  double pixels_per_unit_at(const Camera& c, const Vec3& p) const;
};

ViewTransform make_view_transform(const Camera& c, const Viewport& vp, double near, double far);

// Pixels per world unit at a world point, for a length across the view
// direction, in a viewport: what a tessellation needs to size itself on
// screen. It does not depend on the depth range.
double pixels_per_unit(const Camera& c, const Viewport& vp, const Vec3& p);

// Where a world point lands in a viewport (pixels, x right, y down), before
// any depth range is known: x and y of clip space do not depend on near and
// far (only z does), so this agrees with every ViewTransform of the camera.
Vec2 pixel_of(const Camera& c, const Viewport& vp, const Vec3& p);

// The eye-space depth (distance along the view direction) of a world point.
double view_depth(const Camera& c, const Vec3& p);

}  // namespace geofig::draw
