// A stand-in label bitmap for draw's own tests and sheets, which cannot reach
// the typesetter (it sits above draw): a framed box whose width follows the
// text length, so placement and halos can be tested without fonts.
#pragma once

#include <string_view>

#include "draw/primitives.h"

namespace geofig::draw {

LabelBitmap test_label_bitmap(std::string_view text, int height_px);

}  // namespace geofig::draw
