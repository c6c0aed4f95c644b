# geofig::figure — the adapter from the scene language to the DrawList: an
# evaluated scene::Figure into a draw::DrawList (marks to primitives, labels
# typeset, meshes loaded through assimp), and the label sheet. It is the one
# target that sees both scene and draw, so render, which links draw only,
# cannot reach the scene language even transitively (the modules' one way: cmake/modules.cmake).
find_package(assimp REQUIRED)
add_library(geofig_figure STATIC
  typeset_label.cpp
  glyph_text.cpp
  label_sheet.cpp
  primitive_sheet_labels.cpp
  mesh_file.cpp
  theme.cpp
  figure_drawlist.cpp
)
add_library(geofig::figure ALIAS geofig_figure)
geofig_module_headers(geofig_figure figure)
target_link_libraries(geofig_figure PUBLIC geofig::draw geofig::scene geofig::typeset geofig::base PRIVATE assimp::assimp)
geofig_warnings(geofig_figure)
