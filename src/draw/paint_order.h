// The painter's order of a panel's ink within one pass among the translucent
// layers, shared by both back ends (docs/decisions.md, "Outlines under ink,
// points over what meets them"): a surface's own outline first, then the
// rest far to near, and a point moved after the line art that touches it in
// space — a line or arrow that ends at it, starts at it or runs through it —
// however much nearer that line is on average. A line that only crosses the
// point on screen, nearer to the eye or farther, keeps its place by depth.
#pragma once

#include <cstddef>
#include <vector>

#include "draw/camera.h"
#include "draw/look.h"
#include "draw/view_tessellation.h"

namespace geofig::draw {

// A panel's line art as the back ends draw it, in this order: art.strokes,
// then art.arrows, then art.points; an item is its index in that order.
struct PaintedOver {
  // For each item, the items it is painted after whatever their depths: for
  // a point, the strokes and arrows that pass within its radius of it in
  // space (its radius and their half width, at its distance from the eye),
  // and the points that touch it; none for the others.
  std::vector<std::vector<size_t>> over;
  size_t first_point = 0;  // the items from here on are points
};
PaintedOver painted_over(const LineArt& art, const Camera& camera, const ViewTransform& view, double px_per_pt);

// Calls on_stroke, on_arrow or on_point with each item of `art` and its
// index, in painted_over's order: how both back ends draw a panel's line art.
template <class OnStroke, class OnArrow, class OnPoint>
void for_each_item(const LineArt& art, OnStroke on_stroke, OnArrow on_arrow, OnPoint on_point) {
  size_t item = 0;
  for (const Polyline* l : art.strokes) on_stroke(item++, *l);
  for (const Arrow* a : art.arrows) on_arrow(item++, *a);
  for (const Point* p : art.points) on_point(item++, *p);
}

// The order to paint primitives in: each has its group, its mean NDC depth
// (larger is farther) and the item it draws (`items`, indices of
// painted_over; one primitive per item at most). Sorted by group and then
// far to near, then each point taken to just after the last of what it is
// painted over (of two points that touch, the one later by depth after the
// other).
std::vector<size_t> paint_order(const std::vector<look::PaintGroup>& groups, const std::vector<double>& depths,
                                const std::vector<size_t>& items, const PaintedOver& over);

}  // namespace geofig::draw
