// A panel's ink as it lands on screen, for what reasons about where things
// are drawn without drawing them (label placement, geofig lint): each stroke,
// head and point as capsules of its width, each label's glyph ink as pixels
// at the place it is set. Ink as the reader sees it: what an opaque surface
// hides (draw/opaque_depth.h) is left out where its item draws it `hide`,
// only its dashes where dashed, a faint stroke where faded.
#pragma once

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "draw/draw_list.h"
#include "draw/view_tessellation.h"

namespace geofig::draw {

// A stroke on screen: its segments with their half width (a point is a
// segment of no length as wide as the point; a head, the segments of its outline).
struct InkStroke {
  std::vector<std::pair<Vec2, Vec2>> segments;
  double half_width = 0;
  Rgba color;
  int object_id = 0;
  bool point = false;
  // A wide faint stroke (a ruler's bar): a label over it stays legible, so
  // placement only prefers a place beside it and lint does not report it. A
  // thin faint line (a translucent frame's, a glass plane's outline) is ink.
  bool band = false;
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;  // bounds, with the half width
  void add(const Vec2& a, const Vec2& b);
  double distance(const Vec2& p) const;  // from the centre line
};

// The distance from (x, y) to the segment a-b, in plain arithmetic: label
// placement calls it for every pixel near a stroke, and the fuzz build
// instruments Eigen's expression templates heavily.
inline double distance_to_segment(double x, double y, const Vec2& a, const Vec2& b) {
  const double abx = b.x() - a.x(), aby = b.y() - a.y(), len2 = abx * abx + aby * aby;
  const double px = x - a.x(), py = y - a.y();
  const double t = len2 > 0 ? std::clamp((px * abx + py * aby) / len2, 0.0, 1.0) : 0.0;
  const double ex = px - t * abx, ey = py - t * aby;
  return std::sqrt(ex * ex + ey * ey);
}

struct PanelInk {
  std::vector<InkStroke> strokes;  // the line art, points last
  std::vector<int> cut;            // objects with a part outside the panel's viewport
};

PanelInk panel_ink(const Panel& panel, const ViewGeometry& seen, double px_per_pt);

// The top-left pixel of the label's bitmap for its anchor at `anchor_px`
// (before it is rounded to whole pixels, as it is set).
Vec2 label_origin(const Label& label, const Vec2& anchor_px, double px_per_pt);

// The pixels a label's glyphs cover by half or more, set at `origin`.
struct LabelInk {
  std::vector<std::pair<int, int>> pixels;
  int x0 = 1 << 30, y0 = 1 << 30, x1 = -(1 << 30), y1 = -(1 << 30);  // their bounds
};
LabelInk label_ink(const Label& label, const Vec2& origin);
// The region a reader sees as the label: its glyphs joined, every gap between
// two of its inked pixels on one row or one column closed, so a stroke passing
// between two glyphs of one label (between the y' and the = of y' = y'') runs
// through the label, as it reads. Row by row, left to right, as label_ink.
LabelInk label_region(const Label& label, const Vec2& origin);

// Where the label's anchor lands in its panel.
Vec2 label_anchor_px(const Label& label, const ViewTransform& view);

}  // namespace geofig::draw
