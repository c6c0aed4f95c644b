// A text dump of a DrawList, so tests can check what a scene draws without a
// GPU or a context. Numbers are printed with 6 significant digits; label
// bitmaps by size and a hash of their coverage.
#pragma once

#include <string>

#include "draw/draw_list.h"

namespace geofig::draw {

std::string dump(const DrawList& list);

}  // namespace geofig::draw
