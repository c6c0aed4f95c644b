# Fuzz targets, each a source file with LLVMFuzzerTestOneInput, built two ways:
#  - GEOFIG_FUZZ=ON (clang, scripts/fuzz.sh): libFuzzer executables fuzz_<name>,
#    with AddressSanitizer and UndefinedBehaviorSanitizer;
#  - otherwise: fuzz_replay_<name>, an ordinary ctest that runs the target over
#    its seed corpus and every input a fuzzer ever crashed on (regressions/),
#    so each crash found stays a test, in the normal and the asan builds.
set(GEOFIG_FUZZ_TARGETS scene expression tex otf png_text mesh)
set(geofig_fuzz_libs_scene geofig::figure)
set(geofig_fuzz_libs_expression geofig::scene)
set(geofig_fuzz_libs_tex geofig::typeset)
set(geofig_fuzz_libs_otf geofig::typeset)
set(geofig_fuzz_libs_png_text geofig::render)
set(geofig_fuzz_libs_mesh geofig::figure)
# The scene fuzzer's seeds are also every scene of the repository.
set(geofig_fuzz_seeds_scene ${PROJECT_SOURCE_DIR}/scenes ${PROJECT_SOURCE_DIR}/bench)

foreach(t ${GEOFIG_FUZZ_TARGETS})
  if(GEOFIG_FUZZ)
    set(exe fuzz_${t})
    add_executable(${exe} fuzz_${t}.cpp)
    target_link_options(${exe} PRIVATE -fsanitize=fuzzer)
  else()
    set(exe fuzz_replay_${t})
    add_executable(${exe} fuzz_${t}.cpp replay_main.cpp)
    add_test(NAME fuzz_replay.${t}
             COMMAND ${exe} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${t} ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${t}
                     ${geofig_fuzz_seeds_${t}})
    set_tests_properties(fuzz_replay.${t} PROPERTIES LABELS "fuzz")
  endif()
  target_include_directories(${exe} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${exe} PRIVATE ${geofig_fuzz_libs_${t}})
  geofig_warnings(${exe})
endforeach()
