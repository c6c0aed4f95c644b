# geofig::cli — the geofig executable (build/geofig).
add_executable(geofig main.cpp)
target_link_libraries(geofig PRIVATE geofig::geometry geofig::render)
geofig_warnings(geofig)
