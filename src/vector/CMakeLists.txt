# geofig::vector — a DrawList as vector PDF or SVG through Cairo: line art as
# paths split into visible and hidden runs by the GL renderer's own depth,
# surfaces as its images (cone arrows as shaded shapes), labels as glyph outlines.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo cairo-ft freetype2)
add_library(geofig_vector STATIC
  stroke_visibility.cpp
  ink_pieces.cpp
  svg_ids.cpp
  svg_alt.cpp
  svg_text.cpp
  flat_fills.cpp
  cone_arrows.cpp
  label_fonts.cpp
  latex_overlay.cpp
  vector_figure.cpp
)
add_library(geofig::vector ALIAS geofig_vector)
geofig_module_headers(geofig_vector vector)
target_link_libraries(geofig_vector PUBLIC geofig::render geofig::draw geofig::base PRIVATE PkgConfig::CAIRO)
geofig_warnings(geofig_vector)
