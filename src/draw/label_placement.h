// Labels placed where they touch no ink, without hand-tuning: a
// movable label (any but a centred one or a panel's tag) keeps its preferred
// side when its glyphs there, joined into one region (draw/screen_ink.h,
// label_region), touch no stroke, head, point or other label and its halo
// hides no more of another item's ink than lint allows (draw/label_halo.h),
// and otherwise goes to the nearest side around its anchor where that holds
// (the eight sides at the label's offset, then at twice and three times it;
// a label with no place there off the ink and its halo clear of other items'
// ink goes out to six times it, to such a place only), or, when none is free,
// where its glyphs touch the least, and then where its halo hides the fewest
// other items' strokes. Labels of one anchor so end up side by
// side. Deterministic: labels are placed in their panel's order, each against
// the ink and the labels placed before it.
#pragma once

#include "draw/seen_figure.h"

namespace geofig::draw {

// Labels do not change what a panel's view geometry is, so the figure's
// views, seen before placement, stay its views after it.
void place_labels(SeenFigure& figure);

// The labels of one panel only, from the sides they prefer (the fit's loop
// places a panel again after its camera moved).
void place_panel_labels(SeenFigure& figure, size_t panel);

}  // namespace geofig::draw
