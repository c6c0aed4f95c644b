// Where line art lands on screen, for each back end that draws it itself (the
// GL renderer's ink, the vector paths): one projection of a segment, clipped
// at the near plane, and one shape of a flat arrow, so every format puts a
// stroke and a head on the same pixels.
#pragma once

#include <optional>

#include "draw/camera.h"
#include "draw/primitives.h"

namespace geofig::draw {

// A projected point: pixels (x right, y down) and NDC depth in [-1, 1].
struct ScreenPoint {
  Vec2 xy;
  double z;
};

// The part of the segment a-b in front of the near plane, projected; false when none of it is.
bool project_segment(const ViewTransform& view, const Vec3& a, const Vec3& b, ScreenPoint& pa, ScreenPoint& pb);

// The NDC depth at which a point is decided hidden or seen, as a whole: its
// dot taken as a ball of its radius, the ball's point nearest the eye. A dot
// lying on a surface, tilted or not, is then in front of it, and one at the
// start of arrows whose shafts are thinner than it (the origin of a basis)
// shows over them, as a reader sees a dot drawn there (draw/look.h).
double point_decision_depth(const Point& p, const Camera& camera, const ViewTransform& view, double px_per_pt);

// A flat arrow on screen: the shaft from `from` to a little past the head's
// base (so no gap shows under it), and the head, a triangle with its tip
// exactly at the arrow's end.
struct FlatArrowShape {
  ScreenPoint from, shaft_end, tip;
  Vec2 base_left, base_right;
  // Where the head is decided hidden or seen, as a whole: its centroid, on
  // the arrow's line, at the depth of the arrow there. A head lying on a
  // surface is then one colour, and one whose tip just touches a surface's
  // silhouette is decided where most of it is (draw/look.h).
  ScreenPoint head_centroid;
  bool has_shaft = true;  // false for a curve's head-only arrow
};

// nullopt when the arrow is behind the eye or seen end-on.
std::optional<FlatArrowShape> flat_arrow_shape(const Arrow& a, const ViewTransform& view, double px_per_pt);

}  // namespace geofig::draw
