// A hidden dash pattern where a stroke switches between seen and hidden (a
// silhouette, a surface's edge): the pattern's phase runs on along the whole
// path, as everywhere, and a dash or a gap of it that a switch cuts is
// decided as a whole by how much of it lies hidden — a dash less than half
// hidden is left out (drawn as gap), a gap less than half hidden is inked
// (drawn as dash) — so the hidden part starts and ends with at least half a
// dash or half a gap, never a sliver of either. A hidden run that lies inside
// one dash or gap (a line passing behind a thin edge) is gap: ink there would
// read as the line passing in front (docs/decisions.md, "Clean dash
// switches"). The PNG's ink shader
// (shaders/ink.frag, hidden_dash_coverage) decides each fragment so; the
// vector pages cut their runs so.
#pragma once

#include <cmath>
#include <vector>

namespace geofig::draw {

// The stretch [from, to] of arc length along a path.
struct ArcSpan {
  double from, to;
  bool empty() const { return to <= from; }
};

// A hidden run [from, to] of a path (arc length from the path's start, px)
// drawn in the dash pattern `dash` (on, off, ...; its phase 0 at the path's
// start), with a switch at its start and/or its end: the part still drawn
// in the pattern, and the slivers of gap at a switch drawn solid.
struct CleanDashedRun {
  ArcSpan dashed;
  std::vector<ArcSpan> solid;
};

CleanDashedRun clean_dash_switches(const ArcSpan& run, const std::vector<double>& dash, bool switch_at_start,
                                   bool switch_at_end);

}  // namespace geofig::draw
