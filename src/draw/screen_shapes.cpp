#include "draw/screen_shapes.h"

#include <cmath>

#include <algorithm>

namespace geofig::draw {

bool project_segment(const ViewTransform& view, const Vec3& a, const Vec3& b, ScreenPoint& pa, ScreenPoint& pb) {
  Vec4 ca = view.world_to_clip * Vec4(a.x(), a.y(), a.z(), 1.0);
  Vec4 cb = view.world_to_clip * Vec4(b.x(), b.y(), b.z(), 1.0);
  // Near plane in clip space: z >= -w. Keep the part in front.
  const double da = ca.z() + ca.w(), db = cb.z() + cb.w();
  if (da < 0 && db < 0) return false;
  if (da < 0) ca = ca + (cb - ca) * (da / (da - db));
  if (db < 0) cb = cb + (ca - cb) * (db / (db - da));
  const Vec3 qa = view.clip_to_pixel(ca), qb = view.clip_to_pixel(cb);
  pa = {qa.head<2>(), std::clamp(qa.z(), -1.0, 1.0)};
  pb = {qb.head<2>(), std::clamp(qb.z(), -1.0, 1.0)};
  return true;
}

std::optional<FlatArrowShape> flat_arrow_shape(const Arrow& a, const ViewTransform& view, double px_per_pt) {
  FlatArrowShape s;
  if (!project_segment(view, a.from, a.to, s.from, s.tip)) return std::nullopt;
  Vec2 d = s.tip.xy - s.from.xy;
  const double len = d.norm();
  if (len < 1e-9) return std::nullopt;  // seen end-on: nothing to draw as line art
  d /= len;
  const Vec2 n(-d.y(), d.x());
  // The head is never longer than 60 % of the arrow, so short arrows keep a
  // shaft; a head-only arrow (a curve's) is its whole length at most.
  const double head_len = std::min(a.head_length_pt * px_per_pt, (a.head_only ? 1.0 : 0.6) * len);
  const double head_half = 0.5 * a.head_width_pt * px_per_pt * head_len / (a.head_length_pt * px_per_pt);
  const auto at = [&](double t) { return ScreenPoint{s.from.xy + (s.tip.xy - s.from.xy) * t, s.from.z + (s.tip.z - s.from.z) * t}; };
  const double t_base = 1.0 - head_len / len;
  const ScreenPoint base = at(t_base);
  s.shaft_end = at(std::min(1.0, t_base + 0.3 * head_len / len));
  s.base_left = base.xy + n * head_half;
  s.base_right = base.xy - n * head_half;
  s.head_centroid = at(1.0 - (2.0 / 3.0) * head_len / len);
  s.has_shaft = !a.head_only;
  return s;
}

double point_decision_depth(const Point& p, const Camera& camera, const ViewTransform& view, double px_per_pt) {
  const double radius = p.radius_pt * px_per_pt / view.pixels_per_unit_at(camera, p.position);
  const Vec3 towards_eye = camera.projection == Projection::orthographic ? Vec3(camera.eye - camera.target)
                                                                         : Vec3(camera.eye - p.position);
  const double n = towards_eye.norm();
  if (!(n > 0) || !std::isfinite(radius)) return view.world_to_pixel(p.position).z();
  return view.world_to_pixel(p.position + towards_eye * (radius / n)).z();
}

}  // namespace geofig::draw
