// The primitive sheet: one figure showing every DrawList primitive and style,
// built directly (no scene file), for the renderer's golden test and for
// judging the look of line art by eye.
#pragma once

#include "draw/draw_list.h"

namespace geofig::draw {

// Its labels are stand-in bitmaps of this size, for tests that need no
// typesetter; figure::typeset_primitive_sheet sets them as a figure's are.
constexpr double kPrimitiveSheetLabelPt = 9;
DrawList primitive_sheet();

}  // namespace geofig::draw
