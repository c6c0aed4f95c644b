// The label sheet: every construct the typesetter supports and every label
// of the notes' figures, set at 300 dpi, for the labels'
// golden test and for judging them beside TeX's output.
#pragma once

#include <string>
#include <vector>

#include "draw/draw_list.h"
#include "typeset/typesetter.h"

namespace geofig::figure {

const std::vector<std::string>& label_sheet_strings();

// Throws std::runtime_error if a sheet label fails to typeset (a bug, or a
// chosen font that lacks a glyph the sheet needs). `font`: the faces to set
// it in; none: the default (Latin Modern).
draw::DrawList label_sheet(const typeset::Typesetter& t, const typeset::FontFaces* font = nullptr);

}  // namespace geofig::figure
