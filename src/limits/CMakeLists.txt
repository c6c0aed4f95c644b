# geofig::limits — every limit on user input, in one header (docs/limits.md lists them).
add_library(geofig_limits INTERFACE)
add_library(geofig::limits ALIAS geofig_limits)
target_include_directories(geofig_limits INTERFACE ${PROJECT_SOURCE_DIR}/src)
