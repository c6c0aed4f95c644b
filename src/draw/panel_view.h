// The one camera -> clip mapping of a panel: its depth range fitted to what the
// panel draws, so depth precision is spent where the figure is. The renderer
// (every pass, the labels) and anything else that projects a panel's points
// take the view from here, so all agree on where a point lands and how deep.
#pragma once

#include <vector>

#include "draw/camera.h"
#include "draw/draw_list.h"

namespace geofig::draw {

struct DepthRange {
  double near, far;
};

// The depth range that holds the whole panel: its meshes, polylines, arrows
// and points, and its analytic surfaces and arcs as tessellated for the view
// (`surfaces`, `arcs`); or the camera's own near/far when it sets them.
DepthRange fit_depth_range(const Panel& p, const std::vector<Mesh>& surfaces, const std::vector<Polyline>& arcs);

// world -> pixel for the panel's camera drawn into `viewport` (its own
// viewport, or a supersampled copy of it), with the fitted depth range.
ViewTransform panel_view(const Camera& camera, const DepthRange& depth, const Viewport& viewport);

}  // namespace geofig::draw
