// A panel's line art as vector pieces on screen, each stroke cut into runs by
// what hides it (stroke_visibility.h) and each run given the look the PNG
// gives it: as drawn in front; in its item's hidden style behind an opaque
// surface (dashed, faded, left out; `on_top` items are never hidden); as drawn,
// or in the hidden style when asked, behind a translucent surface, where it
// goes under the translucent layer and is dimmed by it as in the PNG.
#pragma once

#include <variant>
#include <vector>

#include "draw/draw_list.h"
#include "draw/view_tessellation.h"
#include "vector/stroke_visibility.h"

namespace geofig::vector {

// Drawing order: the hidden parts over the opaque surfaces, the parts behind
// glass under the translucent layer, then the parts in front.
enum class Layer { hidden = 0, behind_glass = 1, front = 2 };

struct StrokeRun {
  std::vector<draw::Vec2> points;  // image pixels
  double width_px;
  std::vector<double> dash_px;     // empty: solid
  double dash_offset_px;           // the path's arc length at the run's start: dashes go on along the path
  bool round_start, round_end;     // the path's own ends are round, a cut at a switch is square
};

struct Triangle {
  draw::Vec2 a, b, c;
};

struct Disc {
  draw::Vec2 center;
  double radius_px;
  double hole_px = 0;  // > 0: a ring, paper inside
};

// A row of whole pixels, [x0, x1) in row y: where a head or a point is seen
// one way when another part of it is seen another way (the PNG decides them
// pixel by pixel, at one depth for the whole shape).
struct PixelSpan {
  int y, x0, x1;
};

struct Piece {
  Layer layer;
  draw::Rgba color;
  std::variant<StrokeRun, Triangle, Disc> shape;
  std::vector<PixelSpan> clip;  // empty: the whole shape
};

// The pieces of one panel, each layer in painter's order (whole primitives far
// to near by their mean depth, stable, as the PNG's ink is sorted).
std::vector<Piece> ink_pieces(const draw::Panel& panel, const draw::ViewGeometry& seen, const DepthOracle& oracle,
                              double px_per_pt);

}  // namespace geofig::vector
