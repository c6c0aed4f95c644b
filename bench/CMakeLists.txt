# Benchmarks: whole-process runs of the workloads of ../shared/WORKLOADS.md.
# Not part of the test suite; bench/run.sh times them.
add_executable(geofig_bench bench_main.cpp workloads.cpp)
target_link_libraries(geofig_bench PRIVATE geofig::render)
target_compile_definitions(geofig_bench PRIVATE GEOFIG_BENCH_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
geofig_warnings(geofig_bench)
