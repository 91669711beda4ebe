add_executable(report_tests
  svg_writer_test.cpp
  plot_axes_test.cpp
  histogram_test.cpp
  bar_chart_test.cpp
  figure_declarations_test.cpp
  figure_histograms_test.cpp
  figure_lcdp_statistics_test.cpp
  figure_outcomes_test.cpp
  figure_mission_test.cpp
  plume_slice_test.cpp
  markdown_html_test.cpp
  parameters_section_test.cpp
  results_folder_test.cpp
  trace_reader_test.cpp
  report_command_test.cpp
  report_end_to_end_test.cpp
)
target_link_libraries(report_tests PRIVATE plume_report CLI11::CLI11 GTest::gtest_main plume_warnings)
target_compile_definitions(report_tests PRIVATE
  PLUME_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  # The end-to-end test keeps its results folder, report and screenshot here.
  REPORT_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output"
  PLUME_HOST="$<TARGET_FILE:plume>")
# The browser test reports a folder written by the real `plume run`.
add_dependencies(report_tests plume)
gtest_discover_tests(report_tests)
