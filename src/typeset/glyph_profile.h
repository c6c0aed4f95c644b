// Where a glyph's ink reaches at some heights: the profile of its outline,
// for kerning a script against a letter whose advance is set by a part at
// another height (a calligraphic F: its arm overhangs the foot, so its
// advance, which in Latin Modern Math holds the overhang, leaves a gap
// before a subscript at the foot). Latin Modern Math has no MathKernInfo
// (the GUST fonts carry no script kerns), so the outline is asked instead.
#pragma once

#include <cstdint>
#include <optional>

#include "typeset/font.h"

namespace geofig::typeset {

// The rightmost x of the glyph's outline between heights y_lo and y_hi
// (font units, y up, from the pen); nullopt when no ink is there.
std::optional<double> ink_right_in_band(const Font& font, uint32_t glyph, double y_lo, double y_hi);

}  // namespace geofig::typeset
