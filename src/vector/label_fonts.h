// The fonts of typeset labels as Cairo font faces, for PDF and SVG that write
// labels as text: each font file opened once with FreeType, unhinted (the
// outlines as designed, as the typesetter and the outline labels draw them),
// and kept for the process — Cairo's caches may hold a face after the
// surface that used it is finished.
#pragma once

#include <cairo.h>

#include <string>

namespace geofig::vector {

// The face of `font_file` (the face_index-th in it). Throws std::runtime_error
// naming the file when FreeType cannot open it.
cairo_font_face_t* label_font_face(const std::string& font_file, int face_index);

}  // namespace geofig::vector
