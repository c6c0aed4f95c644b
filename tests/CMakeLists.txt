# Tests that need no GL context. Tests that do carry the ctest label `gl`.
add_executable(geometry_tests
  geometry/worked_examples_test.cpp
  geometry/linear_algebra_test.cpp
  geometry/matrix_equations_test.cpp
  geometry/affine_space_test.cpp
  geometry/rotation_test.cpp
  geometry/representation_battery_test.cpp
  geometry/axis_of_motion_test.cpp
  geometry/rotation_space_test.cpp
  geometry/eigen_cross_check_test.cpp
  geometry/refusals_test.cpp
)
target_link_libraries(geometry_tests PRIVATE geofig::geometry GTest::gtest_main)
geofig_warnings(geometry_tests)
gtest_discover_tests(geometry_tests PROPERTIES LABELS "geometry")

add_test(NAME module_order COMMAND bash ${PROJECT_SOURCE_DIR}/tests/module_order.sh ${PROJECT_SOURCE_DIR}/src)
set_tests_properties(module_order PROPERTIES LABELS "lint")
