# geofig_add_golden_tests(DIR <scenes> GOLDEN <goldens> [REPORT <dir>] [GEOFIG <exe>] [LABEL <label>]
#                         [FORMATS png pdf svg] [OTHER_GOLDENS <name>...])
#
# Registers one ctest per scene file (*.yaml or *.yml) in DIR: `geofig check SCENE --golden
# GOLDEN`, which passes when the scene renders to an approved golden (see `geofig check --help`).
# A build (figure: {steps: N}) has a golden per step, GOLDEN/<name>-<k>.png.
# A golden GOLDEN/<name>.png whose scene is gone (deleted, renamed) is reported by a warning at
# configure time, which names its files: nothing tests it any more. OTHER_GOLDENS names the
# goldens in GOLDEN that other tests own (not orphans).
# FORMATS pdf svg checks the vector figures too, rasterized, against the same PNG golden
# (`--format`; they need poppler-utils and librsvg2-bin).
# A failing test leaves its report (images, differences, per-object findings, index.html)
# under REPORT/<scene> (default: <build>/golden-report) and prints the command that accepts
# it; `geofig accept --all --report REPORT --golden GOLDEN --reason WHY` accepts every failed
# scene of the run at once. After the tests, a test golden-summary (a ctest fixture's cleanup, so
# it runs however they end, also under -R) writes REPORT/index.html, one page linking each
# failed figure's report (`geofig report REPORT`). In your own project, after installing geofig:
#
#   find_package(geofig CONFIG REQUIRED)
#   enable_testing()
#   geofig_add_golden_tests(DIR ${CMAKE_SOURCE_DIR}/figures GOLDEN ${CMAKE_SOURCE_DIR}/golden)
#
# The geofig that runs is GEOFIG if given, else geofig's own build (inside geofig's
# tree), else the installed geofig::geofig of find_package, else geofig on PATH.
include(${CMAKE_CURRENT_LIST_DIR}/GeofigExecutable.cmake)

function(geofig_add_golden_tests)
  cmake_parse_arguments(G "" "DIR;GOLDEN;REPORT;GEOFIG;LABEL" "FORMATS;OTHER_GOLDENS" ${ARGN})
  if(NOT G_DIR OR NOT G_GOLDEN)
    message(FATAL_ERROR "geofig_add_golden_tests needs DIR and GOLDEN")
  endif()
  if(NOT G_REPORT)
    set(G_REPORT ${CMAKE_BINARY_DIR}/golden-report)
  endif()
  geofig_executable(G_GEOFIG "${G_GEOFIG}")
  if(NOT G_LABEL)
    set(G_LABEL golden)
  endif()
  set(format_args "")
  if(G_FORMATS)
    string(REPLACE ";" "," formats "${G_FORMATS}")
    set(format_args --format ${formats})
  endif()
  # geofig renders both extensions; a scene's name is its file name less the
  # last extension (NAME_WLE), as geofig names its golden (`a.b.yaml`: a.b.png).
  # One summary test per report folder, however many calls share it: the
  # cleanup of a fixture every golden test of the folder requires.
  get_property(report_dirs GLOBAL PROPERTY GEOFIG_GOLDEN_REPORT_DIRS)
  list(FIND report_dirs "${G_REPORT}" report_index)
  if(report_index EQUAL -1)
    list(LENGTH report_dirs report_index)
    set_property(GLOBAL APPEND PROPERTY GEOFIG_GOLDEN_REPORT_DIRS "${G_REPORT}")
    set(summary golden-summary)
    if(report_index GREATER 0)
      set(summary golden-summary-${report_index})
    endif()
    add_test(NAME ${summary} COMMAND ${G_GEOFIG} report ${G_REPORT})
    set_tests_properties(${summary} PROPERTIES LABELS "${G_LABEL}" FIXTURES_CLEANUP geofig_golden_report_${report_index})
  endif()
  set(fixture geofig_golden_report_${report_index})
  file(GLOB scenes CONFIGURE_DEPENDS ${G_DIR}/*.yaml ${G_DIR}/*.yml)
  set(stems "")
  foreach(scene IN LISTS scenes)
    get_filename_component(stem ${scene} NAME_WLE)
    if(stem IN_LIST stems)
      message(FATAL_ERROR "geofig_add_golden_tests: two scenes in ${G_DIR} are named ${stem} (.yaml and .yml); "
                          "they would share the golden ${G_GOLDEN}/${stem}.png")
    endif()
    list(APPEND stems ${stem})
    add_test(NAME golden.${stem}
             COMMAND ${G_GEOFIG} check ${scene} --golden ${G_GOLDEN} --report ${G_REPORT}/${stem} ${format_args})
    set_tests_properties(golden.${stem} PROPERTIES LABELS "${G_LABEL}" FIXTURES_REQUIRED ${fixture})
  endforeach()
  # A golden with no scene: its figure was deleted or renamed, and no test
  # looks at it. Reported here, where every scene and every golden of the set
  # is known (a `geofig check` sees only the scenes it is given). The glob is
  # a configure dependency, so a golden added or removed re-runs this.
  file(GLOB goldens CONFIGURE_DEPENDS ${G_GOLDEN}/*.png)
  foreach(golden IN LISTS goldens)
    get_filename_component(name ${golden} NAME_WLE)
    if(name MATCHES "\\.ids$")
      continue()  # the object map of ${name}'s golden
    endif()
    if(name MATCHES "^(.+)-[0-9]+$" AND CMAKE_MATCH_1 IN_LIST stems)
      continue()  # step K of the build (figure: {steps: N}) of ${CMAKE_MATCH_1}: its check compares each step
    endif()
    if(NOT name IN_LIST stems AND NOT name IN_LIST G_OTHER_GOLDENS)
      message(WARNING "geofig_add_golden_tests: the golden ${golden} has no scene ${G_DIR}/${name}.yaml (or .yml): "
                      "nothing tests it. Remove ${name}.png, ${name}.ids.png, ${name}.names.txt and ${name}.digests "
                      "from ${G_GOLDEN} if the figure is gone, or restore its scene.")
    endif()
  endforeach()
endfunction()
