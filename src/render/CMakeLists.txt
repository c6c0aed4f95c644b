# geofig::render — DrawList -> pixels: OSMesa / EGL on llvmpipe, passes, labels, PNG.
file(GLOB GEOFIG_SHADERS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/shaders/*)
set(GEOFIG_SHADER_CPP ${CMAKE_BINARY_DIR}/generated/render/shader_sources.cpp)
add_custom_command(
  OUTPUT ${GEOFIG_SHADER_CPP}
  COMMAND ${CMAKE_COMMAND} -DOUT=${GEOFIG_SHADER_CPP} -DSHADER_DIR=${PROJECT_SOURCE_DIR}/shaders
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_shaders.cmake
  DEPENDS ${GEOFIG_SHADERS} ${PROJECT_SOURCE_DIR}/cmake/embed_shaders.cmake
  COMMENT "Embedding shaders/")

add_library(geofig_render STATIC
  gl_api.cpp
  gl_object.cpp
  dynamic_library.cpp
  context.cpp
  osmesa_context.cpp
  egl_context.cpp
  program.cpp
  program_uniforms.cpp
  shader_contract.cpp
  ink_stages.cpp
  ink_builder.cpp
  label_compositor.cpp
  render_targets.cpp
  gpu_resources.cpp
  pixel_rect.cpp
  opaque_tiles.cpp
  panel_work.cpp
  mesh_lighting.cpp
  panel_passes.cpp
  renderer.cpp
  canvas.cpp
  png.cpp
  atomic_file.cpp
  frame_writer.cpp
  huge_pages.cpp
  ${GEOFIG_SHADER_CPP}
)
add_library(geofig::render ALIAS geofig_render)
geofig_module_headers(geofig_render render)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBDEFLATE REQUIRED IMPORTED_TARGET libdeflate)
find_package(Threads REQUIRED)
target_link_libraries(geofig_render PUBLIC geofig::draw geofig::base Threads::Threads PRIVATE PkgConfig::LIBDEFLATE ${CMAKE_DL_LIBS})
geofig_warnings(geofig_render)
