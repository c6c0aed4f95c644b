# A lecturer's own repository, as tests/install/consumer.sh builds it against an
# installed geofig: one call registers a golden test per figure.
cmake_minimum_required(VERSION 3.25)
project(lecture_figures LANGUAGES NONE)

find_package(geofig 0.1 CONFIG REQUIRED)
enable_testing()
geofig_add_golden_tests(DIR ${CMAKE_SOURCE_DIR}/figures GOLDEN ${CMAKE_SOURCE_DIR}/golden)
