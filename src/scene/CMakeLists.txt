# geofig::scene — the scene language: parse, evaluate, diagnose.
find_package(yaml-cpp REQUIRED)
# URDF files (robot: {urdf: FILE}): Debian's liburdfdom-dev, with console_bridge.
find_package(urdfdom REQUIRED)
set(GEOFIG_STYLE_CPP ${CMAKE_BINARY_DIR}/generated/scene/lecture_style.cpp)
add_custom_command(
  OUTPUT ${GEOFIG_STYLE_CPP}
  COMMAND ${CMAKE_COMMAND} -DIN=${PROJECT_SOURCE_DIR}/styles/lecture.yaml -DOUT=${GEOFIG_STYLE_CPP}
          -DNAMESPACE=geofig::scene -DSYMBOL=kLectureStyleYaml -DHEADER=scene/style.h
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
  DEPENDS ${PROJECT_SOURCE_DIR}/styles/lecture.yaml ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
  COMMENT "Embedding styles/lecture.yaml")

add_library(geofig_scene STATIC
  diagnostic.cpp
  animation.cpp
  value.cpp
  expression.cpp
  yaml_access.cpp
  color_expression.cpp
  objects.cpp
  object_kinds_spaces.cpp
  object_kinds_motions.cpp
  robot_object.cpp
  urdf_chain.cpp
  item_marks.cpp
  items.cpp
  step_range.cpp
  loops.cpp
  label_numbers.cpp
  item_kinds_marks.cpp
  item_kinds_surfaces.cpp
  item_kinds_bases.cpp
  item_kinds_data.cpp
  item_kinds_rotations.cpp
  rotation_space_item.cpp
  axis_of_motion_item.cpp
  item_kinds_robots.cpp
  item_kinds_measures.cpp
  page_length.cpp
  plane_view.cpp
  alt_text.cpp
  loader.cpp
  style.cpp
  ${GEOFIG_STYLE_CPP}
)
add_library(geofig::scene ALIAS geofig_scene)
geofig_module_headers(geofig_scene scene)
target_link_libraries(geofig_scene PUBLIC geofig::geometry geofig::base geofig::typeset yaml-cpp PRIVATE urdfdom::urdfdom_model)
geofig_warnings(geofig_scene)
