// A figure as its panels are seen: the DrawList, once its cameras are fitted
// and its labels placed, with each panel's view geometry (tessellation for the
// view, depth range, heads on curves, outlines) computed once and handed to
// every consumer — the raster renderer, the vector back end, label placement
// and lint — so they agree by construction and none of them computes it again.
#pragma once

#include <string>
#include <vector>

#include "draw/draw_list.h"
#include "draw/view_tessellation.h"

namespace geofig::draw {

// What fitting a camera could not do for one object (a label that no
// framing shows whole), and what would: `render` warns it, `lint` finds it.
struct FramingNote {
  int object_id;        // the label's object (its item's place: DrawList::object_at)
  std::string message;  // in words, naming the label
};

struct SeenFigure {
  DrawList list;
  std::vector<ViewGeometry> views;  // one per panel of the list, in its order
  std::vector<FramingNote> framing;  // in the order of the panels and their labels

  // Pixels per point at the list's dpi (the panels' own, 1x, viewports).
  double px_per_pt() const { return points_to_pixels(1.0, list.dpi); }
};

// Each panel of `list` tessellated for its camera, once. A panel of no size
// gets an empty view.
SeenFigure see_figure(DrawList list);

}  // namespace geofig::draw
