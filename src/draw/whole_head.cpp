#include "draw/whole_head.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "draw/look.h"

namespace geofig::draw {

Vec3 view_direction(const Camera& camera) { return (camera.target - camera.eye).normalized(); }

namespace {

// Where the line o + s d meets the triangle a b c, by its parameter s
// (Moller and Trumbore, "Fast, Minimum Storage Ray/Triangle Intersection", 1997).
std::optional<double> line_meets_triangle(const Vec3& o, const Vec3& d, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 e1 = b - a, e2 = c - a, p = d.cross(e2);
  const double det = e1.dot(p);
  if (std::abs(det) < 1e-15) return std::nullopt;  // the line runs in the triangle's plane
  const Vec3 t = o - a;
  const double u = t.dot(p) / det;
  if (u < 0 || u > 1) return std::nullopt;
  const Vec3 q = t.cross(e1);
  const double v = d.dot(q) / det;
  if (v < 0 || u + v > 1) return std::nullopt;
  return e2.dot(q) / det;
}

}  // namespace

HeadDecision cone_head_across_glass(const ConeHead& head, const Camera& camera,
                                    const std::vector<const Mesh*>& translucent) {
  const Vec3 forward = view_direction(camera);
  const Vec3 sight = camera.projection == Projection::orthographic ? forward : (head.anchor - camera.eye).normalized();
  const double anchor_depth = (head.anchor - camera.eye).dot(forward);
  std::optional<double> nearest;  // the cutting surface's parameter along the sight, from the anchor
  HeadDecision out;
  out.sight = sight;
  out.clear_behind = std::numeric_limits<double>::infinity();
  out.clear_in_front = -out.clear_behind;
  for (const Mesh* m : translucent) {
    for (size_t i = 0; i + 2 < m->indices.size(); i += 3) {
      const auto s = line_meets_triangle(head.anchor, sight, m->positions[m->indices[i]], m->positions[m->indices[i + 1]],
                                         m->positions[m->indices[i + 2]]);
      if (!s) continue;
      if (*s > head.radius) out.clear_behind = std::min(out.clear_behind, *s);
      else if (*s < -head.radius) out.clear_in_front = std::max(out.clear_in_front, *s);
      else if (!nearest || std::abs(*s) < std::abs(*nearest)) nearest = s;
    }
  }
  if (!nearest) return out;
  // Eye depth grows along the sight at sight . forward per unit.
  const bool glass_in_front = *nearest * sight.dot(forward) < -look::kInkDepthBias * anchor_depth;
  out.across = glass_in_front ? HeadAcrossGlass::behind : HeadAcrossGlass::in_front;
  return out;
}

}  // namespace geofig::draw
