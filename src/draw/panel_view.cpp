#include "draw/panel_view.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace geofig::draw {

DepthRange fit_depth_range(const Panel& p, const std::vector<Mesh>& surfaces, const std::vector<Polyline>& arcs) {
  const Camera& c = p.camera;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  auto see = [&](const Vec3& q) {
    const double d = view_depth(c, q);
    lo = std::min(lo, d);
    hi = std::max(hi, d);
  };
  for (const auto& m : surfaces) for (const auto& q : m.positions) see(q);
  for (const auto& m : p.meshes) for (const auto& q : m.positions) see(q);
  for (const auto& l : p.polylines) for (const auto& q : l.points) see(q);
  for (const auto& l : arcs) for (const auto& q : l.points) see(q);
  for (const auto& a : p.arrows) { see(a.from); see(a.to); }
  for (const auto& q : p.points) see(q.position);
  if (!(hi >= lo)) { lo = 1; hi = 10; }
  const double span = std::max(hi - lo, 1e-6 * std::max(1.0, std::abs(hi)));
  if (c.near > 0 && c.far > c.near) return DepthRange{c.near, c.far};
  if (c.projection == Projection::perspective) {
    // Room in front for the ink's depth bias (up to a few percent of its depth).
    const double far = hi + 0.05 * span + 1e-6;
    return DepthRange{std::max(std::min(lo - 0.05 * span, 0.9 * lo), far * 1e-4), far};
  }
  return DepthRange{std::min(lo - 0.05 * span, 0.9 * lo) - 1e-3, hi + 0.05 * span + 1e-3};
}

ViewTransform panel_view(const Camera& camera, const DepthRange& depth, const Viewport& viewport) {
  return make_view_transform(camera, viewport, depth.near, depth.far);
}

}  // namespace geofig::draw
