// The primitive sheet (draw/primitive_sheet.h) with its labels set by the
// typesetter, as a figure's are: draw builds the sheet without typesetting
// (it cannot reach typeset), with stand-in bitmaps of the right size; here
// each is replaced by its text typeset at the sheet's dpi.
#pragma once

#include "draw/draw_list.h"
#include "typeset/typesetter.h"

namespace geofig::figure {

// Throws std::runtime_error if a sheet label fails to typeset (a bug).
// `font`: the faces to set them in; none: the default (Latin Modern).
draw::DrawList typeset_primitive_sheet(const typeset::Typesetter& t, const typeset::FontFaces* font = nullptr);

}  // namespace geofig::figure
