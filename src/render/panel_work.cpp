#include "render/panel_work.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <array>

#include "draw/paint_order.h"
#include "draw/view_tessellation.h"
#include "draw/whole_head.h"
#include "render/opaque_tiles.h"

namespace geofig::render {

using draw::Vec3;

namespace {

// A mesh's vertices in target pixels; none when one reaches behind the eye
// (then it can cover the whole viewport).
std::optional<std::vector<Vec3>> project(const draw::Mesh& m, const draw::ViewTransform& vt) {
  std::vector<Vec3> px;
  px.reserve(m.positions.size());
  for (const Vec3& p : m.positions) {
    const draw::Vec4 c = vt.world_to_clip * draw::Vec4(p.x(), p.y(), p.z(), 1.0);
    if (c.w() <= 1e-9) return std::nullopt;
    px.push_back(vt.clip_to_pixel(c));
  }
  return px;
}

// The pixels points can cover: their bounds, grown by two pixels for
// anti-aliasing.
template <class Points>
PixelRect bounds(const Points& points, const draw::Viewport& viewport) {
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (const Vec3& q : points) {
    x0 = std::min(x0, q.x()); y0 = std::min(y0, q.y()); x1 = std::max(x1, q.x()); y1 = std::max(y1, q.y());
  }
  const auto clampi = [](double v) { return int(std::clamp(v, -1e8, 1e8)); };
  return PixelRect{clampi(std::floor(x0)) - 2, clampi(std::floor(y0)) - 2, clampi(std::ceil(x1)) + 2,
                   clampi(std::ceil(y1)) + 2}.clipped(viewport);
}

// `cone_arrow`: a translucent one is composited once (MeshDraw::once).
void add_mesh(PanelWork& w, OpaqueTiles& tiles, const draw::Mesh& m, bool depth_only = false, bool cone_arrow = false) {
  if (m.indices.empty()) return;
  MeshDraw d;
  d.object_id = m.object_id;
  d.index_count = GLsizei(m.indices.size());
  d.index_offset = w.mesh_indices.size();
  d.base_vertex = GLint(w.mesh_vertices.size());
  d.color = m.color;
  const bool has_normals = m.normals.size() == m.positions.size();
  // A lit mesh without normals is shaded flat.
  d.shading = m.shading == draw::Shading::lit && !has_normals ? draw::Shading::flat : m.shading;
  for (size_t i = 0; i < m.positions.size(); ++i) {
    const Vec3& p = m.positions[i];
    const Vec3 n = has_normals ? m.normals[i] : Vec3::UnitZ();
    w.mesh_vertices.push_back({{float(p.x()), float(p.y()), float(p.z())}, {float(n.x()), float(n.y()), float(n.z())}});
  }
  w.mesh_indices.insert(w.mesh_indices.end(), m.indices.begin(), m.indices.end());
  d.convex = m.convex;
  const auto& vp = w.view.viewport;
  const auto px = project(m, w.view);
  const PixelRect rect = px ? bounds(*px, vp) : PixelRect{vp.x, vp.y, vp.x + vp.width, vp.y + vp.height};
  if (m.color.a < 1.0f) {
    d.once = cone_arrow;
    w.translucent.push_back(d);
    w.translucent_rects.push_back(rect);
    return;
  }
  d.depth_only = depth_only;
  w.opaque.push_back(d);
  w.opaque_rect.add(rect);
  if (!px) {
    tiles.add(rect);
    return;
  }
  for (size_t i = 0; i + 2 < m.indices.size(); i += 3) {
    const std::array<Vec3, 3> corners{(*px)[m.indices[i]], (*px)[m.indices[i + 1]], (*px)[m.indices[i + 2]]};
    tiles.add(bounds(corners, vp));
  }
}

// How a panel's cone arrows go into its mesh draws: drawn, into the depth
// alone (vector output paints them as shapes), or left out (what a label's
// halo shows through: they are ink too).
enum class ConeArrows { drawn, depth_only, left_out };

// The window depth of a world point.
float window_depth(const draw::ViewTransform& view, const Vec3& p) {
  const draw::Vec4 c = view.world_to_clip * draw::Vec4(p.x(), p.y(), p.z(), 1.0);
  return float(std::clamp(0.5 * c.z() / c.w() + 0.5, 0.0, 1.0));
}

// The opaque cone arrow just added as the last opaque draw: its head, when a
// translucent surface passes through it, decided whole.
void decide_head(PanelWork& w, const draw::ConeHead& head, const draw::Camera& camera,
                 const std::vector<const draw::Mesh*>& translucent) {
  const draw::HeadDecision d = draw::cone_head_across_glass(head, camera, translucent);
  if (d.across == draw::HeadAcrossGlass::uncut) return;
  const MeshDraw& arrow = w.opaque.back();
  // Halfway between the head's ball and the nearest glass beyond it on that
  // side (the glass that does not cut the head stays in front of it or
  // behind it, however steeply the cutting surface is seen); with none, in
  // front of or behind everything.
  float depth = 0;
  if (d.across == draw::HeadAcrossGlass::in_front) {
    if (std::isfinite(d.clear_in_front)) depth = window_depth(w.view, head.anchor + d.sight * (0.5 * (d.clear_in_front - head.radius)));
  } else {
    depth = std::isfinite(d.clear_behind) ? window_depth(w.view, head.anchor + d.sight * (0.5 * (d.clear_behind + head.radius)))
                                          : std::nextafter(1.0f, 0.0f);
  }
  w.decided_heads.push_back({GLsizei(arrow.index_count - GLsizei(head.first_index)), arrow.index_offset + head.first_index,
                             arrow.base_vertex, depth});
}

// Its shaft, when it lies in glass, decided whole: moved along the line of
// sight halfway to the nearest glass that does not cut it on the side
// decided, or in front of or behind everything where there is none.
void decide_shaft(PanelWork& w, const draw::ConeHead& arrow, const draw::Camera& camera,
                  const std::vector<const draw::Mesh*>& translucent) {
  const draw::ShaftDecision d = draw::cone_shaft_across_glass(arrow, camera, translucent);
  if (d.across == draw::HeadAcrossGlass::uncut || arrow.first_index == 0) return;
  const MeshDraw& mesh = w.opaque.back();
  DecidedHead shaft{GLsizei(arrow.first_index), mesh.index_offset, mesh.base_vertex, 0};
  const bool in_front = d.across == draw::HeadAcrossGlass::in_front;
  if (std::isfinite(d.clear)) {
    const double per_unit = std::max(d.sight.dot(draw::view_direction(camera)), 1e-6);
    shaft.shifted = true;
    shaft.shift = d.sight * ((in_front ? -0.5 : 0.5) * d.clear / per_unit);
  } else {
    shaft.depth = in_front ? 0.0f : std::nextafter(1.0f, 0.0f);
  }
  w.decided_heads.push_back(shaft);
}

// The panel's view and its surfaces as mesh draws, its cone arrows as asked;
// no ink yet.
PanelWork prepare_meshes(const draw::Panel& panel, const draw::ViewGeometry& seen, int factor, ConeArrows arrows) {
  const draw::Viewport& vp = panel.viewport;
  const draw::Viewport vp_hi{vp.x * factor, vp.y * factor, vp.width * factor, vp.height * factor};
  PanelWork work;
  work.near = seen.depth.near;
  work.far = seen.depth.far;
  work.view = draw::panel_view(panel.camera, seen.depth, vp_hi);
  work.view_1x = seen.view;
  OpaqueTiles tiles(work.view.viewport);
  for (const auto& m : seen.surfaces) add_mesh(work, tiles, m);
  for (const auto& m : panel.meshes) add_mesh(work, tiles, m);
  if (arrows != ConeArrows::left_out) {
    std::vector<const draw::Mesh*> translucent;
    for (const auto* meshes : {&seen.surfaces, &panel.meshes}) {
      for (const draw::Mesh& m : *meshes) {
        if (m.color.a < 1.0f) translucent.push_back(&m);
      }
    }
    for (size_t i = 0; i < seen.arrow_meshes.size(); ++i) {
      const draw::Mesh& m = seen.arrow_meshes[i];
      add_mesh(work, tiles, m, arrows == ConeArrows::depth_only, /*cone_arrow=*/true);
      if (!translucent.empty() && !m.indices.empty() && m.color.a >= 1.0f && i < seen.cone_heads.size()) {
        decide_head(work, seen.cone_heads[i], panel.camera, translucent);
        decide_shaft(work, seen.cone_heads[i], panel.camera, translucent);
      }
    }
  }
  // Whole tiles may reach past the rectangle, which is all the multisampled
  // target holds.
  for (const PixelRect& tile : tiles.rectangles()) work.opaque_tiles.push_back(tile.clipped(work.opaque_rect));
  return work;
}

}  // namespace

PanelWork prepare_panel(const draw::Panel& panel, const draw::ViewGeometry& seen, int factor, double px_per_pt,
                        bool cone_arrows_depth_only) {
  PanelWork work =
      prepare_meshes(panel, seen, factor, cone_arrows_depth_only ? ConeArrows::depth_only : ConeArrows::drawn);
  InkBuilder ink(work.view, panel.camera, px_per_pt * factor);
  const draw::LineArt art = draw::line_art(panel, seen);
  ink.set_painted_over(draw::painted_over(art, panel.camera, seen.view, px_per_pt));
  draw::for_each_item(
      art, [&](size_t item, const draw::Polyline& l) { ink.set_item(item), ink.polyline(l); },
      [&](size_t item, const draw::Arrow& a) { ink.set_item(item), ink.flat_arrow(a); },
      [&](size_t item, const draw::Point& p) { ink.set_item(item), ink.point(p); });
  InkSchedule schedule = ink.schedule();
  work.ink = std::move(schedule.vertices);
  work.ink_stages = std::move(schedule.stages);
  return work;
}

PanelWork prepare_surfaces(const draw::Panel& panel, const draw::ViewGeometry& seen, int factor) {
  return prepare_meshes(panel, seen, factor, ConeArrows::left_out);
}

}  // namespace geofig::render
