#include "draw/view_tessellation.h"

#include <algorithm>

#include "draw/mesh_outline.h"
#include "draw/panel_view.h"
#include "draw/tessellate.h"

namespace geofig::draw {

Mesh cone_arrow_mesh(const Arrow& a, const Camera& cam, const ViewTransform& vt, double px_per_pt) {
  const Vec3 d = a.to - a.from;
  const double len = d.norm();
  if (len < 1e-12) return {};
  double shaft_r = 0.5 * a.shaft_width_pt, head_len = a.head_length_pt, head_r = 0.5 * a.head_width_pt;
  if (!a.world_units) {
    const double to_world = px_per_pt / vt.pixels_per_unit_at(cam, a.to);
    shaft_r *= to_world;
    head_len *= to_world;
    head_r *= to_world;
  }
  head_len = std::min(head_len, 0.6 * len);
  const Vec3 dir = d / len, base = a.to - dir * head_len;
  const int segs = segments_for_radius(head_r * vt.pixels_per_unit_at(cam, a.to));
  Mesh m = cylinder(a.from, base + dir * (0.1 * head_len), shaft_r, std::max(12, segs / 2), true);
  append(m, cone(base, a.to, head_r, segs, true));
  m.color = a.color;
  m.shading = Shading::lit;
  m.object_id = a.object_id;
  return m;
}

ViewGeometry tessellate_for_view(const Panel& panel, double px_per_pt) {
  ViewGeometry g;
  const ViewTransform view = panel_view(panel, panel.viewport);
  for (const auto& a : panel.arrows) {
    if (a.head == ArrowHead::cone) g.arrow_meshes.push_back(cone_arrow_mesh(a, panel.camera, view, px_per_pt));
  }
  for (const auto& m : panel.meshes) {
    if (!m.outline) continue;
    for (auto& pts : mesh_outline(m, panel.camera)) {
      Polyline l;
      l.points = std::move(pts);
      l.width_pt = m.outline_width_pt;
      l.color = m.outline_color;
      l.hidden = m.outline_hidden;
      l.object_id = m.object_id;
      g.outlines.push_back(std::move(l));
    }
  }
  return g;
}

}  // namespace geofig::draw
