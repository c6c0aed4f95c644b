# geofig::scene — the scene language: parse, evaluate, diagnose.
find_package(yaml-cpp REQUIRED)
add_library(geofig_scene STATIC
  diagnostic.cpp
  animation.cpp
  value.cpp
  expression.cpp
  yaml_access.cpp
  objects.cpp
  items.cpp
  loader.cpp
)
add_library(geofig::scene ALIAS geofig_scene)
target_include_directories(geofig_scene PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(geofig_scene PUBLIC geofig::geometry yaml-cpp PRIVATE geofig::typeset)
geofig_warnings(geofig_scene)
