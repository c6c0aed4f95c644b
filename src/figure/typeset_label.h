// Labels set by the built-in typesetter, as DrawList label bitmaps.
#pragma once

#include <string>
#include <variant>

#include "draw/primitives.h"
#include "typeset/typesetter.h"

namespace geofig::figure {

std::variant<draw::LabelBitmap, typeset::TypesetError> typeset_label(const typeset::Typesetter& t, const std::string& text,
                                                               double size_pt, double dpi,
                                                               const typeset::Macros* macros = nullptr,
                                                               const typeset::FontFaces* font = nullptr);

}  // namespace geofig::figure
