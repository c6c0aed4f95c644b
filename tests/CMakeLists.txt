# Tests that need no GL context. Tests that do carry the ctest label `gl`.
add_executable(geometry_tests
  geometry/worked_examples_test.cpp
  geometry/linear_algebra_test.cpp
  geometry/matrix_equations_test.cpp
  geometry/affine_space_test.cpp
  geometry/line_intersection_test.cpp
  geometry/rotation_test.cpp
  geometry/circle_arc_test.cpp
  geometry/motion_algebra_test.cpp
  geometry/euler_angles_test.cpp
  geometry/representation_battery_test.cpp
  geometry/axis_of_motion_test.cpp
  geometry/rotation_space_test.cpp
  geometry/eigen_cross_check_test.cpp
  geometry/refusals_test.cpp
  geometry/twist_exponential_test.cpp
  geometry/kinematic_chain_test.cpp
  geometry/pose_interpolation_test.cpp
  geometry/rotation_eigen_test.cpp
)
target_link_libraries(geometry_tests PRIVATE geofig::geometry GTest::gtest_main)
geofig_warnings(geometry_tests)
gtest_discover_tests(geometry_tests PROPERTIES LABELS "geometry")

add_executable(draw_tests draw/dump_test.cpp draw/dash_switch_test.cpp draw/tessellate_test.cpp draw/label_placement_test.cpp draw/camera_fit_test.cpp draw/camera_fit_loop_test.cpp compare/compare_test.cpp compare/manifest_test.cpp
  compare/objects_test.cpp)
target_link_libraries(draw_tests PRIVATE geofig::draw geofig::golden GTest::gtest_main)
target_compile_definitions(draw_tests PRIVATE GEOFIG_BINARY_DIR="${PROJECT_BINARY_DIR}")
geofig_warnings(draw_tests)
gtest_discover_tests(draw_tests PROPERTIES LABELS "draw")

add_executable(typeset_tests typeset/layout_test.cpp typeset/coverage_test.cpp typeset/macros_test.cpp typeset/otf_tables_test.cpp
  typeset/font_choice_test.cpp)
target_link_libraries(typeset_tests PRIVATE geofig::typeset GTest::gtest_main)
geofig_warnings(typeset_tests)
gtest_discover_tests(typeset_tests PROPERTIES LABELS "typeset")

# The typesetter against real TeX (pdflatex and pdftocairo; skipped without them).
add_executable(tex_comparison_tests typeset/tex_comparison_test.cpp)
target_link_libraries(tex_comparison_tests PRIVATE geofig::typeset geofig::golden GTest::gtest_main)
target_compile_definitions(tex_comparison_tests PRIVATE GEOFIG_BINARY_DIR="${PROJECT_BINARY_DIR}")
geofig_warnings(tex_comparison_tests)
gtest_discover_tests(tex_comparison_tests PROPERTIES LABELS "typeset")

# The renderer's halves that need no GL: PNG files and atomic writes, the
# InkBuilder and prepare_panel.
add_executable(render_cpu_tests render/png_file_test.cpp render/panel_work_test.cpp render/canvas_test.cpp render/opaque_tiles_test.cpp
               render/ink_stages_test.cpp)
target_link_libraries(render_cpu_tests PRIVATE geofig::render GTest::gtest_main)
target_compile_definitions(render_cpu_tests PRIVATE GEOFIG_BINARY_DIR="${PROJECT_BINARY_DIR}")
geofig_warnings(render_cpu_tests)
gtest_discover_tests(render_cpu_tests PROPERTIES LABELS "render-cpu")

# Tests that need a GL context (llvmpipe): label `gl`. Each test is its own
# process, so the OSMesa and EGL back ends never share one.
add_executable(render_tests render/renderer_test.cpp render/box_edges_test.cpp render/mesh_opacity_test.cpp)
target_link_libraries(render_tests PRIVATE geofig::render geofig::figure geofig::golden GTest::gtest_main)
target_compile_definitions(render_tests PRIVATE
  GEOFIG_SOURCE_DIR="${PROJECT_SOURCE_DIR}" GEOFIG_BINARY_DIR="${PROJECT_BINARY_DIR}" GEOFIG_EXE="$<TARGET_FILE:geofig>")
add_dependencies(render_tests geofig)
geofig_warnings(render_tests)
gtest_discover_tests(render_tests PROPERTIES LABELS "gl")

# Vector output: visibility from a depth buffer without GL; the PDF and SVG
# against the PNG on llvmpipe.
add_executable(vector_cpu_tests vector/stroke_visibility_test.cpp)
target_link_libraries(vector_cpu_tests PRIVATE geofig::vector GTest::gtest_main)
geofig_warnings(vector_cpu_tests)
gtest_discover_tests(vector_cpu_tests PROPERTIES LABELS "vector")
add_executable(vector_tests vector/vector_figure_test.cpp vector/dash_switch_test.cpp vector/pdf_raster.cpp vector/cone_arrows_test.cpp
               vector/one_coverage_test.cpp vector/scene_raster.cpp vector/whole_mark_test.cpp
               vector/paint_order_test.cpp vector/faint_cone_arrow_test.cpp)
target_link_libraries(vector_tests PRIVATE geofig::vector geofig::figure geofig::golden GTest::gtest_main)
geofig_warnings(vector_tests)
gtest_discover_tests(vector_tests PROPERTIES LABELS "gl;vector")
# The dual basis figures' PDFs: no raster image, under 150 kB; images again with `surfaces: image`.
add_test(NAME vector.cone_arrows_pdf COMMAND bash ${PROJECT_SOURCE_DIR}/tests/vector/cone_arrows_pdf.sh
         $<TARGET_FILE:geofig> ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/test-output/cone-arrows-pdf)
set_tests_properties(vector.cone_arrows_pdf PROPERTIES LABELS "gl;vector" SKIP_RETURN_CODE 77)

add_executable(scene_tests scene/expression_test.cpp scene/refusals_test.cpp scene/page_size_test.cpp scene/hostile_input_test.cpp scene/repetition_test.cpp
  scene/robot_items_test.cpp scene/style_macros_test.cpp scene/measure_items_test.cpp scene/values_test.cpp scene/plane_values_test.cpp
  scene/label_anchors_test.cpp scene/panel_tags_test.cpp scene/style_file_test.cpp scene/theme_test.cpp)
target_link_libraries(scene_tests PRIVATE geofig::scene geofig::figure GTest::gtest_main)
target_compile_definitions(scene_tests PRIVATE GEOFIG_SOURCE_DIR="${PROJECT_SOURCE_DIR}" GEOFIG_BINARY_DIR="${PROJECT_BINARY_DIR}")
geofig_warnings(scene_tests)
gtest_discover_tests(scene_tests PROPERTIES LABELS "scene")

# The notes' figures through the whole pipeline (needs GL).
add_executable(figure_tests scene/figures_test.cpp scene/steps_test.cpp scene/plane_view_test.cpp)
target_link_libraries(figure_tests PRIVATE geofig::scene geofig::figure geofig::render geofig::golden GTest::gtest_main)
target_compile_definitions(figure_tests PRIVATE GEOFIG_SOURCE_DIR="${PROJECT_SOURCE_DIR}" GEOFIG_BINARY_DIR="${PROJECT_BINARY_DIR}")
geofig_warnings(figure_tests)
gtest_discover_tests(figure_tests PROPERTIES LABELS "gl")

add_executable(cli_tests cli/cli_test.cpp cli/reliability_test.cpp cli/views_test.cpp cli/page_test.cpp cli/alt_text_test.cpp cli/animation_formats_test.cpp cli/depfile_test.cpp cli/build_steps_test.cpp cli/fit_test.cpp)
target_link_libraries(cli_tests PRIVATE GTest::gtest_main)
target_compile_definitions(cli_tests PRIVATE
  GEOFIG_SOURCE_DIR="${PROJECT_SOURCE_DIR}" GEOFIG_BINARY_DIR="${PROJECT_BINARY_DIR}" GEOFIG_EXE="$<TARGET_FILE:geofig>")
add_dependencies(cli_tests geofig)
gtest_discover_tests(cli_tests PROPERTIES LABELS "gl")

# Labels set by LaTeX (pdf_tex) and labels as text: pdflatex, poppler and librsvg where installed.
add_executable(labels_by_latex_tests cli/labels_by_latex_test.cpp)
target_link_libraries(labels_by_latex_tests PRIVATE geofig::golden GTest::gtest_main)
target_compile_definitions(labels_by_latex_tests PRIVATE
  GEOFIG_SOURCE_DIR="${PROJECT_SOURCE_DIR}" GEOFIG_BINARY_DIR="${PROJECT_BINARY_DIR}" GEOFIG_EXE="$<TARGET_FILE:geofig>")
geofig_warnings(labels_by_latex_tests)
add_dependencies(labels_by_latex_tests geofig)
gtest_discover_tests(labels_by_latex_tests PROPERTIES LABELS "gl;vector")

# The notes' figures in an 11 pt A4 article and on beamer 16:9 frames, by
# pdflatex (label `latex`; skipped without it): no overfull box.
add_executable(notes_on_the_page_tests cli/notes_on_the_page_test.cpp)
target_compile_definitions(notes_on_the_page_tests PRIVATE
  GEOFIG_SOURCE_DIR="${PROJECT_SOURCE_DIR}" GEOFIG_BINARY_DIR="${PROJECT_BINARY_DIR}" GEOFIG_EXE="$<TARGET_FILE:geofig>")
target_link_libraries(notes_on_the_page_tests PRIVATE GTest::gtest_main)
geofig_warnings(notes_on_the_page_tests)
add_dependencies(notes_on_the_page_tests geofig)
gtest_discover_tests(notes_on_the_page_tests PROPERTIES LABELS gl LABELS latex)

# geofig serve: its camera edit byte for byte, and its refusals over loopback.
add_executable(serve_tests cli/serve_test.cpp)
target_link_libraries(serve_tests PRIVATE geofig_serve_checks PkgConfig::CPP_HTTPLIB GTest::gtest_main)
target_compile_definitions(serve_tests PRIVATE GEOFIG_BINARY_DIR="${PROJECT_BINARY_DIR}" GEOFIG_EXE="$<TARGET_FILE:geofig>")
add_dependencies(serve_tests geofig)
geofig_warnings(serve_tests)
gtest_discover_tests(serve_tests PROPERTIES LABELS "gl;serve")
# geofig serve in headless Chromium driven by puppeteer-core (tests/browser);
# skipped, with the reason, where node, Chromium or puppeteer-core is missing.
add_test(NAME serve.browser COMMAND bash ${PROJECT_SOURCE_DIR}/tests/browser/serve_test.sh $<TARGET_FILE:geofig>
                                    ${PROJECT_BINARY_DIR}/test-output/serve-browser)
set_tests_properties(serve.browser PROPERTIES LABELS "gl;serve;browser" SKIP_RETURN_CODE 77 TIMEOUT 300)

# geofig's own figures through its own harness: one `geofig check` per scene.
include(${PROJECT_SOURCE_DIR}/cmake/GeofigGolden.cmake)
# Each also as PDF and SVG, rasterized, against the same golden (the vector tier).
# The sheets' goldens and two animation frames' are other tests' (render/, scene/).
geofig_add_golden_tests(DIR ${PROJECT_SOURCE_DIR}/scenes GOLDEN ${PROJECT_SOURCE_DIR}/tests/golden LABEL "gl;golden"
                        FORMATS png pdf svg
                        OTHER_GOLDENS primitive-sheet label-sheet label-sheet-pagella label-sheet-termes label-sheet-bonum
                                      label-sheet-schola label-sheet-dejavu label-sheet-sans primitive-sheet-dark
                                      primitive-sheet-print primitive-sheet-colorblind anim-euler-disc-0000
                                      anim-euler-disc-0036)
# The examples beyond the notes, each showing one construct of the language.
geofig_add_golden_tests(DIR ${PROJECT_SOURCE_DIR}/scenes/examples GOLDEN ${PROJECT_SOURCE_DIR}/tests/golden/examples
                        LABEL "gl;golden" FORMATS png pdf svg)

# The fuzz targets replayed over their corpora and regressions (tests/fuzz).
add_subdirectory(fuzz)

# A batch split by real distributed engines (tests/distributed/split_batch.sh):
# a single-node Slurm started by the test (root), and GNU parallel. Skipped,
# with the reason, where the engine cannot run.
foreach(engine slurm parallel)
  add_test(NAME distributed.${engine}
           COMMAND bash ${PROJECT_SOURCE_DIR}/tests/distributed/split_batch.sh ${engine} $<TARGET_FILE:geofig>
                   ${PROJECT_SOURCE_DIR}/scenes/anim-euler-disc.yaml ${PROJECT_BINARY_DIR}/test-output/distributed-${engine})
  set_tests_properties(distributed.${engine} PROPERTIES LABELS "gl;distributed" SKIP_RETURN_CODE 77 TIMEOUT 600)
  if(GEOFIG_SANITIZE)
    # LeakSanitizer's own tracer crashes at the exit of some shard runs of this
    # batch ("Tracer caught signal 11 ... LeakSanitizer has encountered a fatal
    # error": a sanitizer failure, not a leak report), deterministically on
    # these machines (e.g. shard 2/4 into a folder holding frames 24-47). These
    # two tests keep AddressSanitizer and UBSan; leaks of animate, resume and
    # sharding stay checked by the CLI's animate and reliability tests.
    set_tests_properties(distributed.${engine} PROPERTIES ENVIRONMENT
      "ASAN_OPTIONS=detect_leaks=0:abort_on_error=0:strict_string_checks=1:detect_stack_use_after_return=1")
  endif()
endforeach()

add_test(NAME module_order COMMAND bash ${PROJECT_SOURCE_DIR}/tests/module_order.sh ${PROJECT_SOURCE_DIR}/src)
set_tests_properties(module_order PROPERTIES LABELS "lint")
get_target_property(GEOFIG_EIGEN_INCLUDE Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
add_test(NAME module_headers
         COMMAND bash ${PROJECT_SOURCE_DIR}/tests/module_headers.sh ${CMAKE_CXX_COMPILER} ${PROJECT_BINARY_DIR} ${GEOFIG_EIGEN_INCLUDE})
set_tests_properties(module_headers PROPERTIES LABELS "lint")
add_test(NAME limits_doc COMMAND bash ${PROJECT_SOURCE_DIR}/tests/limits_doc.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(limits_doc PROPERTIES LABELS "lint")
add_test(NAME docs_standalone COMMAND bash ${PROJECT_SOURCE_DIR}/tests/docs_standalone.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(docs_standalone PROPERTIES LABELS "lint")

# Install, package and use from another project (tests/install): label `install`.
add_test(NAME install.consumer COMMAND ${PROJECT_SOURCE_DIR}/tests/install/consumer.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
add_test(NAME install.deb COMMAND ${PROJECT_SOURCE_DIR}/tests/install/deb.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
add_test(NAME install.completion COMMAND ${PROJECT_SOURCE_DIR}/tests/install/completion.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(install.consumer install.deb install.completion PROPERTIES LABELS install SKIP_RETURN_CODE 77)

# geofig_add_golden_tests itself: .yaml and .yml registered, an orphan golden reported.
add_test(NAME golden_function COMMAND bash ${PROJECT_SOURCE_DIR}/tests/golden_function.sh ${PROJECT_SOURCE_DIR}
         ${PROJECT_BINARY_DIR}/test-output/golden-function)
set_tests_properties(golden_function PROPERTIES LABELS "lint")

# geofig_add_figures: figures as build outputs, re-rendered when what they read changes.
add_test(NAME figures_build COMMAND bash ${PROJECT_SOURCE_DIR}/tests/figures_build.sh ${PROJECT_SOURCE_DIR}
         $<TARGET_FILE:geofig> ${PROJECT_BINARY_DIR}/test-output/figures-build)
set_tests_properties(figures_build PROPERTIES LABELS "gl")

# The scene reference's examples render (tests/docs_examples.sh).
add_test(NAME docs.examples COMMAND ${PROJECT_SOURCE_DIR}/tests/docs_examples.sh $<TARGET_FILE:geofig>
         ${PROJECT_SOURCE_DIR}/docs/scene-language.md ${PROJECT_BINARY_DIR}/test-output/docs)
set_tests_properties(docs.examples PROPERTIES LABELS "gl;lint")
add_test(NAME docs.first_figure COMMAND ${PROJECT_SOURCE_DIR}/tests/docs_examples.sh $<TARGET_FILE:geofig>
         ${PROJECT_SOURCE_DIR}/docs/first-figure.md ${PROJECT_BINARY_DIR}/test-output/docs-first-figure)
set_tests_properties(docs.first_figure PROPERTIES LABELS "gl;lint")

# Every figure of the repository lints clean (geofig lint: no label on the ink,
# nothing cut at a panel's edge, no stroke on its twin), so a change to the
# placement or the framing that leaves a flaw in a figure fails here.
file(GLOB GEOFIG_LINTED_SCENES ${PROJECT_SOURCE_DIR}/scenes/*.yaml ${PROJECT_SOURCE_DIR}/scenes/examples/*.yaml)
add_test(NAME lint.scenes COMMAND $<TARGET_FILE:geofig> lint ${GEOFIG_LINTED_SCENES})
set_tests_properties(lint.scenes PROPERTIES LABELS "lint")
