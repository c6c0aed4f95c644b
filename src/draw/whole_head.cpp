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

// Each triangle of `m` that the line o + s d meets: f(s, the triangle's unit normal).
template <class F>
void for_each_crossing(const Mesh& m, const Vec3& o, const Vec3& d, F f) {
  for (size_t i = 0; i + 2 < m.indices.size(); i += 3) {
    const Vec3& a = m.positions[m.indices[i]];
    const Vec3& b = m.positions[m.indices[i + 1]];
    const Vec3& c = m.positions[m.indices[i + 2]];
    if (const auto s = line_meets_triangle(o, d, a, b, c)) f(*s, (b - a).cross(c - a).normalized());
  }
}

Vec3 sight_through(const Vec3& p, const Camera& camera, const Vec3& forward) {
  return camera.projection == Projection::orthographic ? forward : (p - camera.eye).normalized();
}

}  // namespace

HeadDecision cone_head_across_glass(const ConeHead& head, const Camera& camera,
                                    const std::vector<const Mesh*>& translucent) {
  const Vec3 forward = view_direction(camera);
  const Vec3 sight = sight_through(head.anchor, camera, forward);
  const double anchor_depth = (head.anchor - camera.eye).dot(forward);
  std::optional<double> nearest;  // the cutting surface's parameter along the sight, from the anchor
  HeadDecision out;
  out.sight = sight;
  out.clear_behind = std::numeric_limits<double>::infinity();
  out.clear_in_front = -out.clear_behind;
  for (const Mesh* m : translucent) {
    for_each_crossing(*m, head.anchor, sight, [&](double s, const Vec3&) {
      if (s > head.radius) out.clear_behind = std::min(out.clear_behind, s);
      else if (s < -head.radius) out.clear_in_front = std::max(out.clear_in_front, s);
      else if (!nearest || std::abs(s) < std::abs(*nearest)) nearest = s;
    });
  }
  if (!nearest) return out;
  // Eye depth grows along the sight at sight . forward per unit.
  const bool glass_in_front = *nearest * sight.dot(forward) < -look::kInkDepthBias * anchor_depth;
  out.across = glass_in_front ? HeadAcrossGlass::behind : HeadAcrossGlass::in_front;
  return out;
}

ShaftDecision cone_shaft_across_glass(const ConeHead& arrow, const Camera& camera,
                                      const std::vector<const Mesh*>& translucent) {
  const Vec3 forward = view_direction(camera);
  const double r = arrow.shaft_radius;
  // Points along the axis, ends included: a plane's edge across the shaft or
  // a curved surface it lies on is met at several.
  constexpr int kSamples = 9;
  struct Met {
    int cutting = 0, clear_only = 0;  // the points where it cuts the shaft, and where it is met and does not
  };
  std::vector<Met> met(translucent.size());
  int on_or_in_front = 0, behind = 0;
  double clear_in_front = std::numeric_limits<double>::infinity(), clear_behind = clear_in_front;
  for (int k = 0; k < kSamples; ++k) {
    const Vec3 at = arrow.shaft_from + (arrow.shaft_to - arrow.shaft_from) * (double(k) / (kSamples - 1));
    const Vec3 sight = sight_through(at, camera, forward);
    const double depth = (at - camera.eye).dot(forward), per_unit = sight.dot(forward);
    std::optional<double> nearest;  // the cutting surface nearest the axis, by its parameter along the sight
    for (size_t i = 0; i < translucent.size(); ++i) {
      bool cuts = false, clear = false;
      for_each_crossing(*translucent[i], at, sight, [&](double s, const Vec3& normal) {
        // The surface's distance from the axis point, across it: within the
        // shaft's radius it cuts the cylinder there.
        if (std::abs(s * sight.dot(normal)) <= r) {
          cuts = true;
          if (!nearest || std::abs(s) < std::abs(*nearest)) nearest = s;
          return;
        }
        clear = true;
        double& gap = s > 0 ? clear_behind : clear_in_front;
        gap = std::min(gap, std::max(0.0, std::abs(s) * per_unit - r));
      });
      met[i].cutting += cuts ? 1 : 0;
      met[i].clear_only += clear && !cuts ? 1 : 0;
    }
    if (nearest) ++(*nearest * per_unit < -look::kInkDepthBias * depth ? behind : on_or_in_front);
  }
  ShaftDecision out;
  out.sight = sight_through(0.5 * (arrow.shaft_from + arrow.shaft_to), camera, forward);
  for (const Met& m : met) {
    if (m.cutting > 0 && m.clear_only > 0) return out;  // the axis crosses it: pixel by pixel
  }
  if ((on_or_in_front > 0) == (behind > 0)) return out;  // uncut, or in front at some points and behind at others
  out.across = behind > 0 ? HeadAcrossGlass::behind : HeadAcrossGlass::in_front;
  out.clear = behind > 0 ? clear_behind : clear_in_front;
  return out;
}

}  // namespace geofig::draw
