cmake_minimum_required(VERSION 3.25)
project(geofig VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()
# The executable lands at build/geofig, as the README promises.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

option(GEOFIG_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(GEOFIG_TESTS "Build the test suite" ON)
option(GEOFIG_FUZZ "Build the libFuzzer targets of tests/fuzz only (clang; scripts/fuzz.sh)" OFF)

include(cmake/warnings.cmake)
include(cmake/modules.cmake)
# GCC's `undefined` leaves out float-cast-overflow (a double too large for
# the integer it is converted to: a size of 1.44e19 px once), so it is named.
set(GEOFIG_SANITIZERS address,undefined,float-cast-overflow)
if(GEOFIG_SANITIZE)
  add_compile_options(-fsanitize=${GEOFIG_SANITIZERS} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${GEOFIG_SANITIZERS})
endif()
if(GEOFIG_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "GEOFIG_FUZZ needs clang (libFuzzer): CXX=clang++ cmake -DGEOFIG_FUZZ=ON ...")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,${GEOFIG_SANITIZERS} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${GEOFIG_SANITIZERS})
  set(GEOFIG_TESTS OFF)
endif()
# Pixels must not depend on whether the compiler fuses multiply-adds,
# and the build must not tune itself to the machine it was built on.
add_compile_options(-ffp-contract=off)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)

# Modules, one way (README, "How a figure is rendered"): geometry <- scene <- figure -> draw <- render <- cli;
# figure (scene -> DrawList) is the only target that sees both scene and draw.
add_subdirectory(src/base)
add_subdirectory(src/geometry)
add_subdirectory(src/typeset)
add_subdirectory(src/scene)
add_subdirectory(src/draw)
add_subdirectory(src/figure)
add_subdirectory(src/render)
add_subdirectory(src/vector)
add_subdirectory(src/golden)
if(GEOFIG_FUZZ)
  add_subdirectory(tests/fuzz)
else()
  add_subdirectory(src/cli)
endif()

if(NOT GEOFIG_FUZZ)
  include(cmake/install.cmake)
endif()

if(GEOFIG_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
