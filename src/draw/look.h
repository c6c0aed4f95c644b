// The look every back end draws with, defined once: how hidden parts are
// drawn, how dashes are read, how a label's halo covers what lies under it.
// The GL renderer (render/panel_passes.cpp, shaders/ink.frag,
// render/label_compositor.cpp) and the vector back end (vector/ink_pieces.cpp,
// vector/vector_figure.cpp) both read these, and tests hold the PNG against
// the rasterised PDF where they meet (a dashed line behind an opaque sphere,
// one behind glass with hidden_behind: all).
#pragma once

#include <algorithm>
#include <vector>

#include "draw/primitives.h"

namespace geofig::draw::look {

// A hidden stroke in the `dashed` style: dashes of 2.4 pt with gaps of 1.8 pt.
inline constexpr double kHiddenDashOnPt = 2.4;
inline constexpr double kHiddenDashOffPt = 1.8;
// Parts hidden in the `faded` style, and the heads and points of a `dashed`
// item (which have no length to dash), keep this share of their opacity.
inline constexpr float kHiddenFade = 0.3f;

// Ink on a surface (docs/decisions.md, "Ink on glass"). Ink is decided
// hidden, behind glass or in front at one place per part, never fragment by
// fragment, so a surface tilted under it cannot cut it in two tones: a point
// as a whole at its centre (taken as a ball of its radius,
// draw::point_decision_depth), a head as a whole at its centroid
// (draw::FlatArrowShape::head_centroid), a stroke across its whole width at
// its centre line, a right-angle mark by how much of it is hidden
// (draw/whole_mark.h). Ink lies on a surface, and is drawn in front of it, when
// its eye depth there is at most kInkDepthBias of itself behind the
// surface's (and a surface, opaque or translucent, counts at its farthest
// within one pixel, so a silhouette drawn on its own body stays seen and a
// surface seen at a slant does not stripe the ink lying on it). Ink in front of every
// surface where it is decided is drawn after every translucent layer, so a
// layer whose silhouette crosses it does not dim the part of it inside.
inline constexpr double kInkDepthBias = 1e-3;

// The painter's order of ink within one pass among the translucent layers
// (any two inks of a pass are on the same side of every surface where they
// are decided): a surface's own outline first, then the rest of the ink,
// each group far to near, a point after the line art that touches it
// (draw/paint_order.h). Ink lying along a surface's edge is drawn over the
// edge, not pinstriped by it.
enum class PaintGroup { surface_outline = 0, line_art = 1 };
inline PaintGroup paint_group(const Polyline& l) { return l.surface_outline ? PaintGroup::surface_outline : PaintGroup::line_art; }
// Whether ink of group `a` at mean NDC depth `za` is painted before ink of
// group `b` at `zb`.
inline bool painted_before(PaintGroup a, double za, PaintGroup b, double zb) {
  if (a != b) return int(a) < int(b);
  return za > zb;
}

// A label's halo: as wide as the label's halo_pt all round its glyphs, it
// knocks out the ink under them at this opacity and leaves the surfaces as
// they are (over paper, the paper; over a tinted plane, the tint), in the
// PNG and the vector pages alike (docs/decisions.md, "Halos knock out ink,
// not surfaces"). Almost opaque: lines fade out under a label rather than
// stop at a hard edge.
inline constexpr float kHaloOpacity = 0.85f;

// The most dash lengths a pattern keeps (on, off, on, off): the GL ink reads
// four numbers per vertex, and every back end reads the same four.
inline constexpr size_t kMaxDashes = 4;

// A dash pattern in points as pixels: at most kMaxDashes numbers, and one
// number alone is equal on and off. Empty: solid.
inline std::vector<double> dash_px(const DashPattern& pattern, double px_per_pt) {
  std::vector<double> out;
  for (size_t i = 0; i < std::min(kMaxDashes, pattern.size()); ++i) out.push_back(double(pattern[i]) * px_per_pt);
  if (out.size() == 1) out.push_back(out[0]);
  return out;
}

// The hidden dash in pixels.
inline std::vector<double> hidden_dash_px(double px_per_pt) {
  return {kHiddenDashOnPt * px_per_pt, kHiddenDashOffPt * px_per_pt};
}

// Where a stroke is drawn in the `dashed` hidden style, the hidden dash
// REPLACES the stroke's own dash (docs/decisions.md, "Hidden dashes replace a
// stroke's own"): the part behind a surface reads as hidden whatever the
// stroke's own pattern, and two patterns multiplied would leave fragments
// shorter than either. The dash phase runs on along the whole path in both.
inline std::vector<double> dash_where_hidden(const std::vector<double>& /*own*/, double px_per_pt) {
  return hidden_dash_px(px_per_pt);
}

}  // namespace geofig::draw::look
