// What `geofig lint` finds in a figure without rendering it: the flaws a
// lecturer would otherwise tune away by hand, found on the DrawList's screen
// geometry (the very views the renderers draw: draw/seen_figure.h):
// a label on a stroke or on another label, a label's halo cutting a piece out
// of another item's ink, a label or an object cut at the edge of its panel,
// two strokes of one look drawn on top of each other (not two faces' outlines
// along the edge they share), an arc of no length.
#pragma once

#include <set>
#include <string>
#include <vector>

#include "draw/seen_figure.h"

namespace geofig::cli {

struct LintFinding {
  int object_id;        // the object it is about (its item's place: DrawList::object_at)
  std::string message;  // what is wrong, in words
};

// In the order of the panels and their objects. A label the fit's framing
// note names (in `figure`, or in `framed`: the labels another step of its
// build named) is reported by that note alone, not as clipped besides.
std::vector<LintFinding> lint_figure(const draw::SeenFigure& figure, const std::set<int>& framed = {});

}  // namespace geofig::cli
