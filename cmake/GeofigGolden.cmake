# geofig_add_golden_tests(DIR <scenes> GOLDEN <goldens> [REPORT <dir>] [GEOFIG <exe>] [LABEL <label>])
#
# Registers one ctest per scene file (*.yaml) in DIR: `geofig check SCENE --golden GOLDEN`,
# which passes when the scene renders to an approved golden (see `geofig check --help`).
# A failing test leaves the report (images, differences, per-object findings, index.html)
# under REPORT (default: <build>/golden-report). Use it in your own project:
#
#   include(/path/to/geofig/cmake/GeofigGolden.cmake)
#   geofig_add_golden_tests(DIR ${CMAKE_SOURCE_DIR}/figures GOLDEN ${CMAKE_SOURCE_DIR}/tests/golden
#                           GEOFIG /usr/local/bin/geofig)
function(geofig_add_golden_tests)
  cmake_parse_arguments(G "" "DIR;GOLDEN;REPORT;GEOFIG;LABEL" "" ${ARGN})
  if(NOT G_DIR OR NOT G_GOLDEN)
    message(FATAL_ERROR "geofig_add_golden_tests needs DIR and GOLDEN")
  endif()
  if(NOT G_REPORT)
    set(G_REPORT ${CMAKE_BINARY_DIR}/golden-report)
  endif()
  if(NOT G_GEOFIG)
    if(TARGET geofig)
      set(G_GEOFIG $<TARGET_FILE:geofig>)
    else()
      find_program(G_GEOFIG geofig REQUIRED)
    endif()
  endif()
  if(NOT G_LABEL)
    set(G_LABEL golden)
  endif()
  file(GLOB scenes CONFIGURE_DEPENDS ${G_DIR}/*.yaml)
  foreach(scene IN LISTS scenes)
    get_filename_component(stem ${scene} NAME_WE)
    add_test(NAME golden.${stem}
             COMMAND ${G_GEOFIG} check ${scene} --golden ${G_GOLDEN} --report ${G_REPORT}/${stem})
    set_tests_properties(golden.${stem} PROPERTIES LABELS "${G_LABEL}")
  endforeach()
endfunction()
