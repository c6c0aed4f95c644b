// The primitive sheet: one figure showing every DrawList primitive and style,
// built directly (no scene file), for the renderer's golden test and for
// judging the look of line art by eye.
#pragma once

#include "draw/draw_list.h"

namespace geofig::draw {

DrawList primitive_sheet();

}  // namespace geofig::draw
