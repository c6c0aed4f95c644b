# geofig::cli — the geofig executable (build/geofig).
add_executable(geofig main.cpp quick_exit.cpp render_command.cpp inspect_command.cpp watch_command.cpp animate_command.cpp check_command.cpp accept_command.cpp report_command.cpp sheet_command.cpp lint_command.cpp figure_lint.cpp lint_faces.cpp framing_warnings.cpp
  output_files.cpp scene_render.cpp build_steps.cpp vector_raster.cpp install_hint.cpp whole_numbers.cpp subprocess.cpp options.cpp
  save_watch.cpp stop_signal.cpp serve_command.cpp serve_page.cpp serve_routes.cpp serve_session.cpp
  video_encoding.cpp animation_pages.cpp depfile.cpp)
# serve's camera edit and request guard, which its tests link too.
add_library(geofig_serve_checks STATIC camera_edit.cpp serve_guard.cpp)
target_include_directories(geofig_serve_checks PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(geofig_serve_checks PUBLIC geofig::scene)
geofig_warnings(geofig_serve_checks)
# cpp-httplib: Debian builds it as a library; its pkg-config flags (OpenSSL, zlib and
# Brotli on) must match the library's, as they change its classes.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CPP_HTTPLIB REQUIRED IMPORTED_TARGET GLOBAL cpp-httplib)  # GLOBAL: tests/ links it too
target_link_libraries(geofig PRIVATE PkgConfig::CPP_HTTPLIB geofig_serve_checks)
target_link_libraries(geofig PRIVATE geofig::base geofig::scene geofig::figure geofig::draw geofig::render geofig::vector geofig::golden)
target_compile_definitions(geofig PRIVATE GEOFIG_VERSION="${PROJECT_VERSION}")
# Where it was built, so that a message can tell a source tree's geofig from an
# installed one (install_hint.cpp).
set_source_files_properties(install_hint.cpp PROPERTIES COMPILE_DEFINITIONS
  "GEOFIG_BUILD_DIR=\"${CMAKE_RUNTIME_OUTPUT_DIRECTORY}\";GEOFIG_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")
geofig_module_headers(geofig cli)
geofig_warnings(geofig)
