// The one camera -> clip mapping of a panel: its depth range fitted to what the
// panel draws, so depth precision is spent where the figure is. The renderer
// (every pass, the labels) and anything else that projects a panel's points
// take the view from here, so all agree on where a point lands and how deep.
#pragma once

#include "draw/camera.h"
#include "draw/draw_list.h"

namespace geofig::draw {

struct DepthRange {
  double near, far;
};

// The depth range that holds the whole panel (or the camera's own near/far
// when it sets them).
DepthRange fit_depth_range(const Panel& p);

// world -> pixel for the panel drawn into `viewport` (its own viewport, or a
// supersampled copy of it), with the fitted depth range.
ViewTransform panel_view(const Panel& p, const Viewport& viewport);

}  // namespace geofig::draw
