#include "draw/opaque_depth.h"

#include <algorithm>
#include <cmath>

#include "draw/look.h"

namespace geofig::draw {

OpaqueDepth::OpaqueDepth(const Panel& panel, const ViewGeometry& seen)
    : view_(seen.view), near_(seen.depth.near), far_(seen.depth.far),
      orthographic_(panel.camera.projection == Projection::orthographic) {
  const auto opaque = [](const Mesh& m) { return m.color.a >= 1.0f && !m.indices.empty(); };
  const bool any = std::any_of(seen.surfaces.begin(), seen.surfaces.end(), opaque) ||
                   std::any_of(panel.meshes.begin(), panel.meshes.end(), opaque);
  if (!any || view_.viewport.width <= 0 || view_.viewport.height <= 0) return;
  depth_.assign(size_t(view_.viewport.width) * size_t(view_.viewport.height), 1.0f);
  for (const Mesh& m : seen.surfaces) {
    if (opaque(m)) add(m);
  }
  for (const Mesh& m : panel.meshes) {
    if (opaque(m)) add(m);
  }
}

// Each triangle filled at the pixel centres it covers, its NDC depth
// interpolated across the screen (linear there, for either projection), the
// nearest kept: the opaque pass's depth buffer.
void OpaqueDepth::add(const Mesh& mesh) {
  const Viewport& v = view_.viewport;
  struct Corner {
    double x, y, z;
  };
  const auto corner = [&](uint32_t i, Corner& c) {
    const Vec3& p = mesh.positions[i];
    const Vec4 clip = view_.world_to_clip * Vec4(p.x(), p.y(), p.z(), 1.0);
    if (!(clip.w() > 1e-9)) return false;  // behind the eye: the near plane clips it in the PNG
    const Vec3 px = view_.clip_to_pixel(clip);
    c = {px.x() - v.x, px.y() - v.y, px.z()};
    return true;
  };
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    Corner a, b, c;
    if (!corner(mesh.indices[t], a) || !corner(mesh.indices[t + 1], b) || !corner(mesh.indices[t + 2], c)) continue;
    const double area = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    if (std::abs(area) < 1e-12) continue;
    const int x0 = std::max(0, int(std::floor(std::min({a.x, b.x, c.x})))), x1 = std::min(v.width - 1, int(std::ceil(std::max({a.x, b.x, c.x}))));
    const int y0 = std::max(0, int(std::floor(std::min({a.y, b.y, c.y})))), y1 = std::min(v.height - 1, int(std::ceil(std::max({a.y, b.y, c.y}))));
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        const double px = x + 0.5, py = y + 0.5;
        const double wa = ((b.x - px) * (c.y - py) - (b.y - py) * (c.x - px)) / area;
        const double wb = ((c.x - px) * (a.y - py) - (c.y - py) * (a.x - px)) / area;
        const double wc = 1.0 - wa - wb;
        if (wa < 0 || wb < 0 || wc < 0) continue;
        const float z = float(wa * a.z + wb * b.z + wc * c.z);
        float& d = depth_[size_t(y) * size_t(v.width) + size_t(x)];
        d = std::min(d, z);
      }
    }
  }
}

double OpaqueDepth::eye_depth(double z) const {
  const double n = near_, f = far_;
  return orthographic_ ? 0.5 * ((f - n) * z + (f + n)) : 2.0 * n * f / (f + n - z * (f - n));
}

float OpaqueDepth::at(int x, int y) const {
  x = std::clamp(x, 0, view_.viewport.width - 1);
  y = std::clamp(y, 0, view_.viewport.height - 1);
  return depth_[size_t(y) * size_t(view_.viewport.width) + size_t(x)];
}

bool OpaqueDepth::hides(const Vec2& px, double z_ndc) const {
  if (empty()) return false;
  const int x = int(std::floor(px.x())) - view_.viewport.x, y = int(std::floor(px.y())) - view_.viewport.y;
  float farthest = 0;  // the surface at its farthest within one pixel
  for (int j = -1; j <= 1; ++j) {
    for (int i = -1; i <= 1; ++i) farthest = std::max(farthest, at(x + i, y + j));
  }
  if (farthest >= 1.0f) return false;  // paper somewhere within the pixel: a silhouette is seen
  return eye_depth(z_ndc) * (1.0 - look::kInkDepthBias) > eye_depth(farthest);
}

}  // namespace geofig::draw
