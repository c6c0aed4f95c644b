// A panel's line art as vector pieces on screen, each stroke cut into runs by
// what hides it (stroke_visibility.h) and each run given the look and the
// place the PNG gives it: in its item's hidden style behind an opaque surface
// (dashed, faded, left out; `on_top` items are never hidden), drawn over the
// opaque surfaces; among the translucent layers as the PNG's passes put it,
// so a layer in front dims it as in the PNG (in the hidden style when the
// item asks for it behind glass); in front of them all.
#pragma once

#include <variant>
#include <vector>

#include "draw/draw_list.h"
#include "draw/view_tessellation.h"
#include "vector/stroke_visibility.h"

namespace geofig::vector {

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

// Whole pixels, columns [x0, x1) of rows [y, y + rows): where a head or a
// point is seen one way when another part of it is seen another way (the PNG
// decides them pixel by pixel, at one depth for the whole shape).
struct PixelSpan {
  int y, x0, x1, rows = 1;
};

// Appends a span of one row to spans added row by row, top down: where the
// row above has a span of the same columns, that span grows a row instead.
void add_pixel_span(std::vector<PixelSpan>& spans, const PixelSpan& row);

struct Piece {
  int pass;  // as Sight::pass: -1 hidden; k, before translucent layer k; the number of layers, in front
  draw::Rgba color;
  std::variant<StrokeRun, Triangle, Disc> shape;
  std::vector<PixelSpan> clip;  // empty: the whole shape
  // The item the piece is ink of: its object id, or, for ink of no item
  // (object id 0), one number per primitive, below zero. The pieces of one
  // item seen alike at an opacity below 1 are composited as one object.
  int ink = 0;
};

// The pieces of one panel, by pass, each pass in painter's order (whole
// primitives far to near by their mean depth, stable, as the PNG's ink is sorted).
std::vector<Piece> ink_pieces(const draw::Panel& panel, const draw::ViewGeometry& seen, const DepthOracle& oracle,
                              double px_per_pt);

}  // namespace geofig::vector
