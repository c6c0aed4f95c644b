#include "draw/view_tessellation.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <numbers>

#include "geometry/circle_arc.h"

#include "draw/mesh_outline.h"
#include "draw/panel_view.h"
#include "draw/tessellate.h"

namespace geofig::draw {

std::optional<ConeArrowParts> cone_arrow_parts(const Arrow& a, const Camera& cam, const ViewTransform& vt,
                                               double px_per_pt) {
  const Vec3 d = a.to - a.from;
  const double len = d.norm();
  if (len < 1e-12) return std::nullopt;
  double shaft_r = 0.5 * a.shaft_width_pt, head_len = a.head_length_pt, head_r = 0.5 * a.head_width_pt;
  if (!a.world_units) {
    const double to_world = px_per_pt / vt.pixels_per_unit_at(cam, a.to);
    shaft_r *= to_world;
    head_len *= to_world;
    head_r *= to_world;
  }
  head_len = std::min(head_len, 0.6 * len);
  const Vec3 dir = d / len, base = a.to - dir * head_len;
  ConeArrowParts p;
  p.from = a.from;
  p.shaft_end = base + dir * (0.1 * head_len);
  p.base = base;
  p.tip = a.to;
  p.shaft_radius = shaft_r;
  p.head_radius = head_r;
  p.segments = segments_for_radius(head_r * vt.pixels_per_unit_at(cam, a.to));
  return p;
}

Mesh cone_arrow_mesh(const Arrow& a, const Camera& cam, const ViewTransform& vt, double px_per_pt, ConeHead* head) {
  const auto p = cone_arrow_parts(a, cam, vt, px_per_pt);
  if (!p) return {};
  Mesh m = cylinder(p->from, p->shaft_end, p->shaft_radius, std::max(12, p->segments / 2), true);
  if (head) {
    const double head_len = (p->tip - p->base).norm();
    head->first_index = m.indices.size();
    head->anchor = p->base + (p->tip - p->base) / 3;
    // The farthest of the head from its anchor: its tip or its base's rim.
    head->radius = std::max(2 * head_len / 3, std::hypot(head_len / 3, p->head_radius));
    head->shaft_from = p->from;
    head->shaft_to = p->shaft_end;
    head->shaft_radius = p->shaft_radius;
  }
  append(m, cone(p->base, p->tip, p->head_radius, p->segments, true));
  m.color = a.color;
  m.shading = Shading::lit;
  m.object_id = a.object_id;
  return m;
}

Mesh surface_mesh(const Surface& s, const Camera& camera, const Viewport& viewport) {
  const int segments = segments_for_radius(s.radius * pixels_per_unit(camera, viewport, s.center));
  Mesh m;
  switch (s.shape) {
    case SurfaceShape::parallelogram: m = parallelogram(s.origin, s.u, s.v); break;
    case SurfaceShape::sphere: m = sphere(s.center, s.radius, segments); break;
    case SurfaceShape::hemisphere: m = hemisphere(s.center, s.radius, s.axis, segments); break;
    case SurfaceShape::disc: m = disc(s.center, s.axis, s.radius, segments); break;
    case SurfaceShape::cylinder_band: m = cylinder_band(s.center, s.axis, s.radius, s.z0, s.z1, segments); break;
    case SurfaceShape::cone:
      m = cone(s.center + s.z1 * s.axis.normalized(), s.center, s.radius, segments, false);
      break;
  }
  static_cast<SurfaceStyle&>(m) = s;
  return m;
}

Polyline arc_polyline(const Arc& a, const Camera& camera, const Viewport& viewport) {
  int n = a.segments;
  if (n <= 0) {
    const double turn = std::abs(a.angle) / (2 * std::numbers::pi);
    n = std::max(2, int(std::ceil(segments_for_radius(a.radius * pixels_per_unit(camera, viewport, a.center)) * turn)));
  }
  const geometry::CircleArc path{a.center, a.axis, a.from, a.radius, a.angle};
  Polyline l;
  static_cast<StrokeStyle&>(l) = a;
  l.head = a.head;
  l.points.reserve(size_t(n) + 1);
  for (int i = 0; i <= n; ++i) l.points.push_back(geometry::point_on(path, a.angle * i / n));
  return l;
}

namespace {
// The point `back` pixels from the end of `pts` along their screen path, as a
// world point, and the index of the segment it lies in.
std::pair<Vec3, size_t> back_along(const std::vector<Vec3>& pts, const ViewTransform& view, double back) {
  double walked = 0;
  for (size_t i = pts.size() - 1; i > 0; --i) {
    const Vec3 a = view.world_to_pixel(pts[i]), b = view.world_to_pixel(pts[i - 1]);
    const double len = (b.head<2>() - a.head<2>()).norm();
    if (walked + len >= back && len > 0) {
      const double t = (back - walked) / len;
      return {Vec3(pts[i] + t * (pts[i - 1] - pts[i])), i - 1};
    }
    walked += len;
  }
  return {pts.front(), 0};
}
}  // namespace

namespace {
// The curve's path from its start to the point a fraction `f` of its length
// (in the world) along it, the closing side of a closed one included.
std::vector<Vec3> path_to_fraction(const Polyline& curve, double f) {
  std::vector<Vec3> path = curve.points;
  if (curve.closed) path.push_back(curve.points.front());
  double total = 0;
  for (size_t i = 1; i < path.size(); ++i) total += (path[i] - path[i - 1]).norm();
  const double goal = f * total;
  double walked = 0;
  for (size_t i = 1; i < path.size(); ++i) {
    const double len = (path[i] - path[i - 1]).norm();
    if (walked + len >= goal && len > 0) {
      const Vec3 p = path[i - 1] + (goal - walked) / len * (path[i] - path[i - 1]);
      path.resize(i);
      path.push_back(p);
      return path;
    }
    walked += len;
  }
  return path;
}

// A head-only arrow whose tip is the end of `path`, its base one head length
// back along the path on screen.
Arrow head_at_end_of(const std::vector<Vec3>& path, const Polyline& curve, const ViewTransform& view, double px_per_pt) {
  Arrow a;
  a.from = back_along(path, view, curve.head.length_pt * px_per_pt).first;
  a.to = path.back();
  a.head_only = true;
  a.head_length_pt = curve.head.length_pt;
  a.head_width_pt = curve.head.width_pt;
  a.shaft_width_pt = curve.width_pt;
  a.color = curve.color;
  a.hidden = curve.hidden;
  a.hidden_behind_translucent = curve.hidden_behind_translucent;
  a.object_id = curve.object_id;
  return a;
}
}  // namespace

void put_head_on(Polyline& curve, const ViewTransform& view, double px_per_pt, std::vector<Arrow>& heads) {
  if (curve.points.size() < 2) return;
  for (const double f : curve.head.at_fractions) heads.push_back(head_at_end_of(path_to_fraction(curve, f), curve, view, px_per_pt));
  if (!curve.head.at_end) return;
  const double head_px = curve.head.length_pt * px_per_pt;
  const auto [base, base_segment] = back_along(curve.points, view, head_px);
  const Arrow a = head_at_end_of(curve.points, curve, view, px_per_pt);
  heads.push_back(a);
  // The stroke runs on under the head to the head's middle, where the head is
  // wider than it, or -- where the curve bends so tightly that it would leave
  // the head's sides before -- to its last point still well inside.
  const Vec2 b = view.world_to_pixel(base).head<2>(), tip = view.world_to_pixel(a.to).head<2>();
  const double len = (tip - b).norm();
  std::vector<Vec3> kept(curve.points.begin(), curve.points.begin() + long(base_segment) + 1);
  kept.push_back(base);
  if (len > 0) {
    const Vec2 d = (tip - b) / len, n(-d.y(), d.x());
    const double half_base = 0.5 * curve.head.width_pt * px_per_pt * std::min(1.0, len / head_px);
    const double half_stroke = 0.5 * curve.width_pt * px_per_pt;
    auto inside = [&](const Vec3& p) {
      const Vec2 q = view.world_to_pixel(p).head<2>() - b;
      const double along = q.dot(d);
      return std::abs(q.dot(n)) + half_stroke <= half_base * (1 - along / len);
    };
    const auto [middle, middle_segment] = back_along(curve.points, view, 0.5 * head_px);
    bool left = false;
    for (size_t i = base_segment + 1; i <= middle_segment && !left; ++i) {
      if (inside(curve.points[i])) kept.push_back(curve.points[i]);
      else left = true;
    }
    if (!left && inside(middle)) kept.push_back(middle);
  }
  curve.points = std::move(kept);
}

namespace {
std::atomic<long> views_made{0}, fits_made{0};

ViewGeometry tessellate(const Panel& panel, double px_per_pt) {
  ViewGeometry g;
  for (const auto& s : panel.surfaces) g.surfaces.push_back(surface_mesh(s, panel.camera, panel.viewport));
  for (const auto& a : panel.arcs) g.arcs.push_back(arc_polyline(a, panel.camera, panel.viewport));
  g.depth = fit_depth_range(panel, g.surfaces, g.arcs);
  g.view = panel_view(panel.camera, g.depth, panel.viewport);
  for (const auto& a : panel.arrows) {
    if (a.head != ArrowHead::cone) continue;
    ConeHead head;
    g.arrow_meshes.push_back(cone_arrow_mesh(a, panel.camera, g.view, px_per_pt, &head));
    g.cone_heads.push_back(head);
  }
  for (auto& l : g.arcs) put_head_on(l, g.view, px_per_pt, g.heads);
  for (const auto& l : panel.polylines) {
    if (!l.head.any()) continue;
    g.headed.push_back(l);
    put_head_on(g.headed.back(), g.view, px_per_pt, g.heads);
  }
  auto outline = [&](const Mesh& m) {
    if (!m.outline) return;
    for (auto& pts : mesh_outline(m, panel.camera)) {
      Polyline l;
      l.points = std::move(pts);
      l.width_pt = m.outline_width_pt;
      l.color = m.outline_color;
      l.hidden = m.outline_hidden;
      l.object_id = m.object_id;
      l.surface_outline = true;
      g.outlines.push_back(std::move(l));
    }
  };
  for (const auto& m : g.surfaces) outline(m);
  for (const auto& m : panel.meshes) outline(m);
  return g;
}
}  // namespace

ViewGeometry tessellate_for_view(const Panel& panel, double px_per_pt) {
  ++views_made;
  return tessellate(panel, px_per_pt);
}

ViewGeometry tessellate_for_fit(const Panel& panel, double px_per_pt) {
  ++fits_made;
  return tessellate(panel, px_per_pt);
}

ViewCounts view_counts() { return {views_made.load(), fits_made.load()}; }

LineArt line_art(const Panel& panel, const ViewGeometry& seen) {
  LineArt art;
  for (const auto& l : seen.outlines) art.strokes.push_back(&l);
  for (const auto& l : panel.polylines) {
    if (!l.head.any()) art.strokes.push_back(&l);  // a headed one is drawn as tessellated, below
  }
  for (const auto& l : seen.headed) art.strokes.push_back(&l);
  for (const auto& l : seen.arcs) art.strokes.push_back(&l);
  for (const auto& a : panel.arrows) {
    if (a.head == ArrowHead::flat) art.arrows.push_back(&a);
  }
  for (const auto& a : seen.heads) art.arrows.push_back(&a);
  for (const auto& p : panel.points) art.points.push_back(&p);
  return art;
}

}  // namespace geofig::draw
