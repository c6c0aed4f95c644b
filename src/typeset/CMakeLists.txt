# geofig::typeset — the built-in TeX-look typesetter for labels (FreeType, Latin Modern).
find_package(Freetype REQUIRED)
add_library(geofig_typeset STATIC
  math_table.cpp
  script_variants.cpp
  font.cpp
  symbols.cpp
  parse.cpp
  layout.cpp
  typesetter.cpp
)
add_library(geofig::typeset ALIAS geofig_typeset)
target_include_directories(geofig_typeset PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(geofig_typeset PUBLIC geofig::base PRIVATE Freetype::Freetype)
geofig_warnings(geofig_typeset)
