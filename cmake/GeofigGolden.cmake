# geofig_add_golden_tests(DIR <scenes> GOLDEN <goldens> [REPORT <dir>] [GEOFIG <exe>] [LABEL <label>]
#                         [FORMATS png pdf svg])
#
# Registers one ctest per scene file (*.yaml) in DIR: `geofig check SCENE --golden GOLDEN`,
# which passes when the scene renders to an approved golden (see `geofig check --help`).
# FORMATS pdf svg checks the vector figures too, rasterized, against the same PNG golden
# (`--format`; they need poppler-utils and librsvg2-bin).
# A failing test leaves its report (images, differences, per-object findings, index.html)
# under REPORT/<scene> (default: <build>/golden-report) and prints the command that accepts
# it; `geofig accept --all --report REPORT --golden GOLDEN --reason WHY` accepts every failed
# scene of the run at once. In your own project, after installing geofig:
#
#   find_package(geofig CONFIG REQUIRED)
#   enable_testing()
#   geofig_add_golden_tests(DIR ${CMAKE_SOURCE_DIR}/figures GOLDEN ${CMAKE_SOURCE_DIR}/golden)
#
# The geofig that runs is GEOFIG if given, else geofig's own build (inside geofig's
# tree), else the installed geofig::geofig of find_package, else geofig on PATH.
function(geofig_add_golden_tests)
  cmake_parse_arguments(G "" "DIR;GOLDEN;REPORT;GEOFIG;LABEL" "FORMATS" ${ARGN})
  if(NOT G_DIR OR NOT G_GOLDEN)
    message(FATAL_ERROR "geofig_add_golden_tests needs DIR and GOLDEN")
  endif()
  if(NOT G_REPORT)
    set(G_REPORT ${CMAKE_BINARY_DIR}/golden-report)
  endif()
  if(NOT G_GEOFIG)
    if(TARGET geofig)
      set(G_GEOFIG $<TARGET_FILE:geofig>)
    elseif(TARGET geofig::geofig)
      set(G_GEOFIG $<TARGET_FILE:geofig::geofig>)
    else()
      find_program(G_GEOFIG geofig REQUIRED)
    endif()
  endif()
  if(NOT G_LABEL)
    set(G_LABEL golden)
  endif()
  set(format_args "")
  if(G_FORMATS)
    string(REPLACE ";" "," formats "${G_FORMATS}")
    set(format_args --format ${formats})
  endif()
  file(GLOB scenes CONFIGURE_DEPENDS ${G_DIR}/*.yaml)
  foreach(scene IN LISTS scenes)
    get_filename_component(stem ${scene} NAME_WE)
    add_test(NAME golden.${stem}
             COMMAND ${G_GEOFIG} check ${scene} --golden ${G_GOLDEN} --report ${G_REPORT}/${stem} ${format_args})
    set_tests_properties(golden.${stem} PROPERTIES LABELS "${G_LABEL}")
  endforeach()
endfunction()
