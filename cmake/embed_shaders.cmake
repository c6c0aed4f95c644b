# Embeds the GLSL sources of shaders/ into one C++ file at build time, so the
# executable needs no files beside it. Run as: cmake -DOUT=... -DSHADER_DIR=... -P embed_shaders.cmake
set(text "// Generated from shaders/ by cmake/embed_shaders.cmake. Do not edit.\n#include \"render/shader_sources.h\"\n\nnamespace geofig::render::shader_sources {\n")
file(GLOB SOURCES "${SHADER_DIR}/*")
list(SORT SOURCES)
foreach(src IN LISTS SOURCES)
  get_filename_component(name "${src}" NAME)
  string(REPLACE "." "_" ident "${name}")
  file(READ "${src}" body)
  string(APPEND text "const char* const ${ident} = R\"GLSL(${body})GLSL\";\n")
endforeach()
string(APPEND text "}  // namespace geofig::render::shader_sources\n")
file(WRITE "${OUT}.tmp" "${text}")
execute_process(COMMAND ${CMAKE_COMMAND} -E copy_if_different "${OUT}.tmp" "${OUT}")
