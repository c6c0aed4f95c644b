# geofig::draw — scene -> DrawList: plain data in world coordinates, no GL.
add_library(geofig_draw STATIC
  color.cpp
  camera.cpp
  draw_list.cpp
  tessellate.cpp
  dump.cpp
  test_bitmap.cpp
  primitive_sheet.cpp
  typeset_label.cpp
  label_sheet.cpp
  mesh_file.cpp
  figure_drawlist.cpp
)
add_library(geofig::draw ALIAS geofig_draw)
target_include_directories(geofig_draw PUBLIC ${PROJECT_SOURCE_DIR}/src)
find_package(assimp REQUIRED)
target_link_libraries(geofig_draw PUBLIC Eigen3::Eigen geofig::base geofig::typeset geofig::scene PRIVATE assimp::assimp)
geofig_warnings(geofig_draw)
