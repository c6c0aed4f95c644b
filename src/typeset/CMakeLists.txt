# geofig::typeset — the built-in TeX-look typesetter for labels (FreeType, OpenType math fonts).
find_package(Freetype REQUIRED)
add_library(geofig_typeset STATIC
  math_table.cpp
  glyph_assembly.cpp
  script_variants.cpp
  font_choice.cpp
  font.cpp
  glyph_profile.cpp
  symbols.cpp
  parse.cpp
  macros.cpp
  layout.cpp
  typesetter.cpp
)
add_library(geofig::typeset ALIAS geofig_typeset)
geofig_module_headers(geofig_typeset typeset)
target_link_libraries(geofig_typeset PUBLIC geofig::base PRIVATE Freetype::Freetype)
geofig_warnings(geofig_typeset)
