# geofig::draw — the DrawList: plain data in world coordinates, its tessellation and dumps;
# no GL, and nothing of the scene language (the scene -> DrawList adapter is geofig::figure).
add_library(geofig_draw STATIC
  color.cpp
  camera.cpp
  camera_fit.cpp
  camera_fit_loop.cpp
  panel_view.cpp
  draw_list.cpp
  tessellate.cpp
  mesh_outline.cpp
  opaque_depth.cpp
  dash_switch.cpp
  view_tessellation.cpp
  seen_figure.cpp
  screen_shapes.cpp
  screen_ink.cpp
  whole_head.cpp
  whole_mark.cpp
  paint_order.cpp
  label_halo.cpp
  label_placement.cpp
  dump.cpp
  test_bitmap.cpp
  primitive_sheet.cpp
)
add_library(geofig::draw ALIAS geofig_draw)
geofig_module_headers(geofig_draw draw)
target_link_libraries(geofig_draw PUBLIC Eigen3::Eigen geofig::base PRIVATE geofig::geometry)
geofig_warnings(geofig_draw)
