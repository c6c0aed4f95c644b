# geofig::golden — image comparison for golden tests; needs no GL.
add_library(geofig_golden STATIC image.cpp compare.cpp manifest.cpp objects.cpp report.cpp)
add_library(geofig::golden ALIAS geofig_golden)
geofig_module_headers(geofig_golden golden)
target_link_libraries(geofig_golden PUBLIC geofig::base)
geofig_warnings(geofig_golden)
