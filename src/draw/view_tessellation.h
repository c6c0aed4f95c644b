// What of a panel can only be tessellated once the view is known, done in one
// place for every back end: cone arrows, whose shaft and head are sized in
// points on screen, become meshes; meshes that ask for an outline get their
// silhouettes, creases and rims as the camera sees them, as polylines. (The
// panel's surfaces are tessellated for their size on screen when the DrawList
// is made, with draw/tessellate.h.)
#pragma once

#include <vector>

#include "draw/draw_list.h"

namespace geofig::draw {

struct ViewGeometry {
  std::vector<Mesh> arrow_meshes;  // one per cone arrow, in the panel's order
  std::vector<Polyline> outlines;  // of the meshes with `outline`, in the panel's order
};

// px_per_pt: pixels per point in the panel's own (1x) viewport.
ViewGeometry tessellate_for_view(const Panel& panel, double px_per_pt);

// A cone arrow as a mesh: a cylinder shaft and a cone head with its tip exactly
// at `to`; sizes in points are measured in `view` (the 1x view).
Mesh cone_arrow_mesh(const Arrow& a, const Camera& camera, const ViewTransform& view, double px_per_pt);

}  // namespace geofig::draw
