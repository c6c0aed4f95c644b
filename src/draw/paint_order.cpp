#include "draw/paint_order.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>
#include <queue>

namespace geofig::draw {

namespace {

double world_distance_to_segment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

double world_distance_to_path(const Vec3& p, const std::vector<Vec3>& pts, bool closed) {
  double d = 1e300;
  for (size_t i = 0; i + 1 < pts.size(); ++i) d = std::min(d, world_distance_to_segment(p, pts[i], pts[i + 1]));
  if (closed && pts.size() > 2) d = std::min(d, world_distance_to_segment(p, pts.back(), pts.front()));
  if (pts.size() == 1) d = (p - pts[0]).norm();
  return d;
}

// World units per pixel at `p`, across the line of sight.
double world_per_px(const Vec3& p, const Camera& camera, const ViewTransform& view) {
  Vec3 right = (camera.target - camera.eye).cross(camera.up);
  if (right.norm() < 1e-12) right = Vec3::UnitX();
  const double step = std::max(1e-6, 1e-3 * (p - camera.eye).norm());
  const Vec3 q0 = view.world_to_pixel(p), q1 = view.world_to_pixel(p + step * right.normalized());
  const double px = (q1.head<2>() - q0.head<2>()).norm();
  return px > 0 ? step / px : 0.0;
}

}  // namespace

PaintedOver painted_over(const LineArt& art, const Camera& camera, const ViewTransform& view, double px_per_pt) {
  const size_t strokes = art.strokes.size(), arrows = art.arrows.size();
  PaintedOver result;
  result.first_point = strokes + arrows;
  std::vector<std::vector<size_t>>& over = result.over;
  over.resize(strokes + arrows + art.points.size());
  for (size_t k = 0; k < art.points.size(); ++k) {
    const Point& dot = *art.points[k];
    const double unit = world_per_px(dot.position, camera, view);
    if (unit <= 0) continue;
    const double radius_px = dot.radius_pt * px_per_pt;
    std::vector<size_t>& mine = over[strokes + arrows + k];
    for (size_t i = 0; i < strokes; ++i) {
      const Polyline& l = *art.strokes[i];
      if (world_distance_to_path(dot.position, l.points, l.closed) <= (radius_px + 0.5 * l.width_pt * px_per_pt) * unit)
        mine.push_back(i);
    }
    for (size_t j = 0; j < arrows; ++j) {
      const Arrow& a = *art.arrows[j];
      if (world_distance_to_segment(dot.position, a.from, a.to) <= (radius_px + 0.5 * a.shaft_width_pt * px_per_pt) * unit)
        mine.push_back(strokes + j);
    }
    for (size_t j = 0; j < art.points.size(); ++j) {
      const Point& other = *art.points[j];
      if (j != k && (other.position - dot.position).norm() <= (radius_px + other.radius_pt * px_per_pt) * unit)
        mine.push_back(strokes + arrows + j);
    }
  }
  return result;
}

std::vector<size_t> paint_order(const std::vector<look::PaintGroup>& groups, const std::vector<double>& depths,
                                const std::vector<size_t>& items, const PaintedOver& painted) {
  const std::vector<std::vector<size_t>>& over = painted.over;
  const size_t n = groups.size();
  std::vector<size_t> sorted(n);
  std::iota(sorted.begin(), sorted.end(), size_t(0));
  std::stable_sort(sorted.begin(), sorted.end(), [&](size_t a, size_t b) {
    return look::painted_before(groups[a], depths[a], groups[b], depths[b]);
  });
  std::vector<size_t> rank(n);
  for (size_t i = 0; i < n; ++i) rank[sorted[i]] = i;
  std::vector<size_t> primitive_of(over.size(), n);  // each item draws one primitive, or none
  for (size_t p = 0; p < n; ++p) {
    if (items[p] < over.size()) primitive_of[items[p]] = p;
  }
  // p after q: a point after the line art that touches it, and after a point
  // that touches it and comes first by depth (so two points at one place keep
  // their order by depth wherever what meets them takes them).
  std::vector<std::vector<size_t>> after(n);
  std::vector<int> waiting(n, 0);
  for (size_t p = 0; p < n; ++p) {
    if (items[p] >= over.size()) continue;
    for (size_t item : over[items[p]]) {
      const size_t q = item < primitive_of.size() ? primitive_of[item] : n;
      // Between points only from the one first by depth: no cycle can form.
      if (q == n || q == p || (item >= painted.first_point && rank[q] > rank[p])) continue;
      after[q].push_back(p);
      ++waiting[p];
    }
  }
  // Kahn's order, the one first by depth taken whenever several are free:
  // with no constraint it is the order by depth, and a point goes right after
  // the last thing it waits for.
  std::priority_queue<size_t, std::vector<size_t>, std::greater<>> ready;
  for (size_t p = 0; p < n; ++p) {
    if (waiting[p] == 0) ready.push(rank[p]);
  }
  std::vector<size_t> order;
  order.reserve(n);
  while (!ready.empty()) {
    const size_t p = sorted[ready.top()];
    ready.pop();
    order.push_back(p);
    for (size_t q : after[p]) {
      if (--waiting[q] == 0) ready.push(rank[q]);
    }
  }
  return order;
}

}  // namespace geofig::draw
