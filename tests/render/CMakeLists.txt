# Tests of render/ (off-screen, no display needed) and a windowed smoke test of the workbench.
ssfsrvm_add_gtest(ssfsrvm_render_tests
  SOURCES image_test.cpp geometry_test.cpp offscreen_render_test.cpp section_flow_picture_test.cpp
  LIBS ssfsrvm_render_offscreen
  LABELS render)

# Plot and contour widgets against committed reference images (tests/render/reference).
ssfsrvm_add_gtest(ssfsrvm_widget_image_tests
  SOURCES widget_image_test.cpp
  LIBS ssfsrvm_render_offscreen
  LABELS render)
target_compile_definitions(ssfsrvm_widget_image_tests PRIVATE
  SSFSRVM_RENDER_REFERENCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/reference")
# The only way a reference changes: build this target (reviewed with git diff afterwards).
add_custom_target(ssfsrvm_update_render_references
  COMMAND ${CMAKE_COMMAND} -E env UPDATE_REFERENCES=1 $<TARGET_FILE:ssfsrvm_widget_image_tests>
  DEPENDS ssfsrvm_widget_image_tests
  COMMENT "Rewriting tests/render/reference/*.png"
  VERBATIM)

# The results panel: numbers against the analysers, and its picture from fixed data.
if(TARGET ssfsrvm_workbench_ui)
  ssfsrvm_add_gtest(ssfsrvm_results_tests
    SOURCES results_test.cpp
    LIBS ssfsrvm_workbench_ui ssfsrvm_render_offscreen
    LABELS render)
  target_compile_definitions(ssfsrvm_results_tests PRIVATE
    SSFSRVM_RENDER_REFERENCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/reference"
    SSFSRVM_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../app/data"
    SSFSRVM_SHARED_DATA_DIR="${SSFSRVM_SHARED_DATA}")
  add_custom_command(TARGET ssfsrvm_update_render_references POST_BUILD
    COMMAND ${CMAKE_COMMAND} -E env UPDATE_REFERENCES=1 $<TARGET_FILE:ssfsrvm_results_tests> --gtest_filter=ResultsImage.*
    VERBATIM)
  add_dependencies(ssfsrvm_update_render_references ssfsrvm_results_tests)
endif()

# Checks that a PNG exists, has the expected size and is not blank.
add_executable(ssfsrvm_png_check png_check.cpp)
target_link_libraries(ssfsrvm_png_check PRIVATE ssfsrvm_render ssfsrvm_warnings)
add_executable(ssfsrvm_png_compare png_compare.cpp)
target_link_libraries(ssfsrvm_png_compare PRIVATE ssfsrvm_render ssfsrvm_warnings)

# The workbench's run side (runner with the test double, panel data, CSV reader).
if(TARGET ssfsrvm_workbench)
  ssfsrvm_add_gtest(ssfsrvm_workbench_tests
    SOURCES workbench_run_test.cpp
    LIBS ssfsrvm_workbench
    LABELS render)
endif()

# Nothing that renders links a GL library directly (pitfall 2).
set(ssfsrvm_render_exes $<TARGET_FILE:ssfsrvm_render_tests>)
if(TARGET ssfsrvm)  # the command line renders off screen too (render, pmm, run's vorticity pictures)
  list(APPEND ssfsrvm_render_exes $<TARGET_FILE:ssfsrvm>)
endif()
if(TARGET ssfsrvm-workbench)
  list(APPEND ssfsrvm_render_exes $<TARGET_FILE:ssfsrvm-workbench>)
endif()
add_test(NAME render_links_no_libgl
  COMMAND ${CMAKE_COMMAND} "-DEXES=${ssfsrvm_render_exes}" -P ${CMAKE_CURRENT_SOURCE_DIR}/check_no_libgl.cmake)
set_tests_properties(render_links_no_libgl PROPERTIES LABELS render)

# The workbench in a virtual X server: 5 frames, screenshot, check.
find_program(SSFSRVM_XVFB_RUN xvfb-run)
if(TARGET ssfsrvm-workbench AND SSFSRVM_XVFB_RUN)
  add_test(NAME workbench_screenshot_xvfb
    COMMAND ${CMAKE_COMMAND}
      -DXVFB_RUN=${SSFSRVM_XVFB_RUN}
      -DWORKBENCH=$<TARGET_FILE:ssfsrvm-workbench>
      -DCHECKER=$<TARGET_FILE:ssfsrvm_png_check>
      -DOUT=${CMAKE_CURRENT_BINARY_DIR}/workbench_screenshot.png
      -P ${CMAKE_CURRENT_SOURCE_DIR}/run_workbench_screenshot.cmake)
  set_tests_properties(workbench_screenshot_xvfb PROPERTIES LABELS gui TIMEOUT 90)
  add_test(NAME workbench_run_xvfb
    COMMAND ${CMAKE_COMMAND}
      -DXVFB_RUN=${SSFSRVM_XVFB_RUN}
      -DWORKBENCH=$<TARGET_FILE:ssfsrvm-workbench>
      -DCHECKER=$<TARGET_FILE:ssfsrvm_png_check>
      -DCOMPARE=$<TARGET_FILE:ssfsrvm_png_compare>
      -DOUTDIR=${CMAKE_CURRENT_BINARY_DIR}/workbench_run
      -P ${CMAKE_CURRENT_SOURCE_DIR}/run_workbench_run.cmake)
  set_tests_properties(workbench_run_xvfb PROPERTIES LABELS gui TIMEOUT 200)
elseif(TARGET ssfsrvm-workbench)
  message(STATUS "xvfb-run not found: the workbench screenshot test is not registered")
endif()
