// A stand-in label bitmap until the typesetter (issue 4) exists: a framed box
// whose width follows the text length, so placement and halos can be tested.
#pragma once

#include <string_view>

#include "draw/primitives.h"

namespace geofig::draw {

LabelBitmap test_label_bitmap(std::string_view text, int height_px);

}  // namespace geofig::draw
