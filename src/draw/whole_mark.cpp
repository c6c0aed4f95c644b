#include "draw/whole_mark.h"

#include <algorithm>

namespace geofig::draw {

namespace {
ScreenPoint point_along(const ScreenPoint& a, const ScreenPoint& b, double t) {
  return {a.xy + t * (b.xy - a.xy), a.z + t * (b.z - a.z)};
}
}  // namespace

std::array<ScreenPoint, kWholeMarkSamples> WholeMarkPath::samples() const {
  double total = 0;
  for (size_t i = 1; i < points.size(); ++i) total += (points[i].xy - points[i - 1].xy).norm();
  std::array<ScreenPoint, kWholeMarkSamples> out{};
  size_t seg = 1;
  double seg_start = 0;
  for (int k = 0; k < kWholeMarkSamples; ++k) {
    const double s = (k + 0.5) * total / kWholeMarkSamples;
    // The segment the arc length s falls in (the last one takes what rounding leaves).
    while (seg + 1 < points.size() && s > seg_start + (points[seg].xy - points[seg - 1].xy).norm()) {
      seg_start += (points[seg].xy - points[seg - 1].xy).norm();
      ++seg;
    }
    const double len = (points[seg].xy - points[seg - 1].xy).norm();
    out[size_t(k)] = point_along(points[seg - 1], points[seg], len > 0 ? (s - seg_start) / len : 0.0);
  }
  return out;
}

std::optional<WholeMarkPath> whole_mark_path(const Polyline& line, const ViewTransform& view) {
  if (!line.whole || line.closed || line.points.size() < 2 || line.points.size() > 3) return std::nullopt;
  WholeMarkPath path;
  for (const Vec3& p : line.points) {
    const Vec4 c = view.world_to_clip * Vec4(p.x(), p.y(), p.z(), 1.0);
    if (c.w() <= 0 || c.z() + c.w() < 0) return std::nullopt;  // behind the eye or the near plane
    const Vec3 q = view.clip_to_pixel(c);
    path.points.push_back({q.head<2>(), std::clamp(q.z(), -1.0, 1.0)});  // as project_segment
  }
  return path;
}

}  // namespace geofig::draw
