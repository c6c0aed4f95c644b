#include "render/panel_work.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "draw/tessellate.h"
#include "render/mesh_outline.h"

namespace geofig::render {

using draw::Vec3;

void PixelRect::add(const PixelRect& o) {
  if (o.empty()) return;
  if (empty()) {
    *this = o;
    return;
  }
  x0 = std::min(x0, o.x0); y0 = std::min(y0, o.y0); x1 = std::max(x1, o.x1); y1 = std::max(y1, o.y1);
}

PixelRect PixelRect::clipped(const draw::Viewport& v) const {
  return PixelRect{std::max(x0, v.x), std::max(y0, v.y), std::min(x1, v.x + v.width), std::min(y1, v.y + v.height)};
}

namespace {

// The pixels a mesh can cover: its projected vertices' bounds, grown by two
// pixels for anti-aliasing; the whole viewport when it reaches behind the eye.
PixelRect screen_rect(const draw::Mesh& m, const draw::ViewTransform& vt) {
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (const Vec3& p : m.positions) {
    const draw::Vec4 c = vt.world_to_clip * draw::Vec4(p.x(), p.y(), p.z(), 1.0);
    if (c.w() <= 1e-9) {
      const auto& v = vt.viewport;
      return PixelRect{v.x, v.y, v.x + v.width, v.y + v.height};
    }
    const Vec3 q = vt.clip_to_pixel(c);
    x0 = std::min(x0, q.x()); y0 = std::min(y0, q.y()); x1 = std::max(x1, q.x()); y1 = std::max(y1, q.y());
  }
  const auto clampi = [](double v) { return int(std::clamp(v, -1e8, 1e8)); };
  return PixelRect{clampi(std::floor(x0)) - 2, clampi(std::floor(y0)) - 2, clampi(std::ceil(x1)) + 2,
                   clampi(std::ceil(y1)) + 2}.clipped(vt.viewport);
}

void add_mesh(PanelWork& w, const draw::Mesh& m) {
  if (m.indices.empty()) return;
  MeshDraw d;
  d.object_id = m.object_id;
  d.index_count = GLsizei(m.indices.size());
  d.index_offset = w.mesh_indices.size();
  d.base_vertex = GLint(w.mesh_vertices.size());
  d.color = m.color;
  const bool has_normals = m.normals.size() == m.positions.size();
  d.shading = m.shading == draw::Shading::unlit ? MeshShading::unlit
              : (m.shading == draw::Shading::flat || !has_normals ? MeshShading::flat : MeshShading::lit);
  for (size_t i = 0; i < m.positions.size(); ++i) {
    const Vec3& p = m.positions[i];
    const Vec3 n = has_normals ? m.normals[i] : Vec3::UnitZ();
    w.mesh_vertices.push_back({{float(p.x()), float(p.y()), float(p.z())}, {float(n.x()), float(n.y()), float(n.z())}});
  }
  w.mesh_indices.insert(w.mesh_indices.end(), m.indices.begin(), m.indices.end());
  d.convex = m.convex;
  const PixelRect rect = screen_rect(m, w.view);
  if (m.color.a < 1.0f) {
    w.translucent.push_back(d);
    w.translucent_rects.push_back(rect);
  } else {
    w.opaque.push_back(d);
    w.opaque_rect.add(rect);
  }
}

// A cone arrow: cylinder shaft and cone head, tip exactly at `to`; sizes in
// points are measured at the 1x view, so supersampling does not change them.
void add_cone_arrow(PanelWork& w, const draw::Arrow& a, const draw::ViewTransform& vt_1x, const draw::Camera& cam,
                    double px_per_pt_1x) {
  const Vec3 d = a.to - a.from;
  const double len = d.norm();
  if (len < 1e-12) return;
  double shaft_r = 0.5 * a.shaft_width_pt, head_len = a.head_length_pt, head_r = 0.5 * a.head_width_pt;
  if (!a.world_units) {
    const double to_world = px_per_pt_1x / vt_1x.pixels_per_unit_at(cam, a.to);
    shaft_r *= to_world;
    head_len *= to_world;
    head_r *= to_world;
  }
  head_len = std::min(head_len, 0.6 * len);
  const Vec3 dir = d / len, base = a.to - dir * head_len;
  const int segs = draw::segments_for_radius(head_r * vt_1x.pixels_per_unit_at(cam, a.to));
  draw::Mesh m = draw::cylinder(a.from, base + dir * (0.1 * head_len), shaft_r, std::max(12, segs / 2), true);
  draw::append(m, draw::cone(base, a.to, head_r, segs, true));
  m.color = a.color;
  m.shading = draw::Shading::lit;
  m.object_id = a.object_id;
  add_mesh(w, m);
}

}  // namespace

PanelWork prepare_panel(const draw::Panel& panel, int factor, double px_per_pt) {
  const draw::Viewport& vp = panel.viewport;
  const draw::Viewport vp_hi{vp.x * factor, vp.y * factor, vp.width * factor, vp.height * factor};
  PanelWork work;
  const draw::DepthRange depth = draw::fit_depth_range(panel);
  work.near = depth.near;
  work.far = depth.far;
  work.view = draw::panel_view(panel, vp_hi);
  const draw::ViewTransform vt_1x = draw::panel_view(panel, vp);

  for (const auto& m : panel.meshes) add_mesh(work, m);
  for (const auto& a : panel.arrows) {
    if (a.head == draw::ArrowHead::cone) add_cone_arrow(work, a, vt_1x, panel.camera, px_per_pt);
  }
  InkBuilder ink(work.view, px_per_pt * factor);
  for (const auto& m : panel.meshes) {
    if (!m.outline) continue;
    for (auto& pts : mesh_outline(m, panel.camera)) {
      draw::Polyline l;
      l.points = std::move(pts);
      l.width_pt = m.outline_width_pt;
      l.color = m.outline_color;
      l.hidden = m.outline_hidden;
      l.object_id = m.object_id;
      ink.polyline(l);
    }
  }
  for (const auto& l : panel.polylines) ink.polyline(l);
  for (const auto& a : panel.arrows) {
    if (a.head == draw::ArrowHead::flat) ink.flat_arrow(a);
  }
  for (const auto& p : panel.points) ink.point(p);
  work.ink = ink.sorted_vertices();
  return work;
}

}  // namespace geofig::render
