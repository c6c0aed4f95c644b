// What of a panel only the view can turn into geometry, done in one place for
// every back end: the analytic surfaces become meshes and the arcs polylines,
// each as fine as its size on screen needs; the depth range is fitted to all
// of it; cone arrows, whose shaft and head are sized in points on screen,
// become meshes; meshes that ask for an outline get their silhouettes, creases
// and rims as the camera sees them, as polylines.
#pragma once

#include <optional>
#include <vector>

#include "draw/draw_list.h"
#include "draw/panel_view.h"

namespace geofig::draw {

// Where a cone arrow's head lies in its mesh, for deciding it as a whole
// (draw/whole_head.h): its triangles are the mesh's indices from
// `first_index` on; `anchor` is the point on the arrow's line a third of the
// head's length from its base (where a flat head of its sizes has its
// centroid), and a ball of `radius` about it holds the whole head.
struct ConeHead {
  size_t first_index = 0;
  Vec3 anchor = Vec3::Zero();
  double radius = 0;
  // The shaft, the mesh's indices before `first_index`: a cylinder of
  // `shaft_radius` about the segment from `shaft_from` to `shaft_to`.
  Vec3 shaft_from = Vec3::Zero(), shaft_to = Vec3::Zero();
  double shaft_radius = 0;
};

struct ViewGeometry {
  std::vector<Mesh> surfaces;      // one per panel surface, in the panel's order
  std::vector<Polyline> arcs;      // one per panel arc, in the panel's order
  DepthRange depth{1, 10};         // holds everything the panel draws
  ViewTransform view;              // the panel's own (1x) viewport
  std::vector<Mesh> arrow_meshes;  // one per cone arrow, in the panel's order
  std::vector<ConeHead> cone_heads;  // the head of each, as arrow_meshes
  std::vector<Polyline> outlines;  // of the surfaces, then the meshes, with `outline`
  // The panel's polylines with a head, their strokes ending under it (drawn
  // instead of those polylines), and the heads of these and of the arcs.
  std::vector<Polyline> headed;
  std::vector<Arrow> heads;
};

// The line art of a panel as every back end draws it, in this order: the
// outlines, the polylines (those with a head as `headed` has them), the arcs,
// the flat arrows, the curves' heads, the points. Pointers into `panel` and `seen`.
struct LineArt {
  std::vector<const Polyline*> strokes;
  std::vector<const Arrow*> arrows;
  std::vector<const Point*> points;
};
LineArt line_art(const Panel& panel, const ViewGeometry& seen);

// For a curve with a head at its end: the head, a flat head-only arrow from
// the curve's point one head length back (on screen) to its tip, and the curve
// cut at half that length, under the head. A curve shorter than its head gets
// the head along its whole length. Heads at fractions of its length are such
// arrows too, tips at those points, the stroke left whole under them.
void put_head_on(Polyline& curve, const ViewTransform& view, double px_per_pt, std::vector<Arrow>& heads);

// px_per_pt: pixels per point in the panel's own (1x) viewport. Done once per
// panel of a figure, by see_figure (draw/seen_figure.h).
ViewGeometry tessellate_for_view(const Panel& panel, double px_per_pt);

// The same, for framing a camera before its view is known (draw/camera_fit):
// counted apart.
ViewGeometry tessellate_for_fit(const Panel& panel, double px_per_pt);

// How often this process has turned a panel into view geometry, for
// GEOFIG_PROFILE and for the test that pins one view per panel: `views` for
// drawing (tessellate_for_view), `fits` for framing (tessellate_for_fit).
// Counted on every thread.
struct ViewCounts {
  long views = 0;
  long fits = 0;
};
ViewCounts view_counts();

// An analytic surface as a mesh with as many segments as its size on screen needs.
Mesh surface_mesh(const Surface& s, const Camera& camera, const Viewport& viewport);

// An arc as a polyline: `segments` samples along it, or as many as its size on screen needs.
Polyline arc_polyline(const Arc& a, const Camera& camera, const Viewport& viewport);

// A cone arrow's parts in the world: a cylinder shaft from `from` to
// `shaft_end` (a little inside the head, so no gap shows at its base) and a
// cone head from the disc at `base` to its tip exactly at the arrow's `to`;
// sizes in points are measured in `view` (the 1x view). `segments`: around
// the head, as fine as its size on screen needs. Nullopt for an arrow of no length.
struct ConeArrowParts {
  Vec3 from, shaft_end, base, tip;
  double shaft_radius = 0, head_radius = 0;
  int segments = 12;
};
std::optional<ConeArrowParts> cone_arrow_parts(const Arrow& a, const Camera& camera, const ViewTransform& view,
                                               double px_per_pt);

// A cone arrow as a mesh of those parts, both capped. `head`, when given, is
// told where the head is in it.
Mesh cone_arrow_mesh(const Arrow& a, const Camera& camera, const ViewTransform& view, double px_per_pt,
                     ConeHead* head = nullptr);

}  // namespace geofig::draw
