# The HTML report of a results folder (report.html) and `plume report`.
# Reads the folder's files and re-simulates mission figures through the
# scenario runner, so it builds on plume_scenarios only.

add_library(plume_report STATIC
  svg_writer.cpp
  plot_axes.cpp
  palette.cpp
  markers.cpp
  histogram.cpp
  bar_chart.cpp
  results_folder.cpp
  trace_reader.cpp
  mission_replay.cpp
  figure_mission.cpp
  figure_declarations.cpp
  figure_error_histogram.cpp
  figure_time_histogram.cpp
  figure_lcdp_statistics.cpp
  figure_outcomes.cpp
  figure_vehicles.cpp
  markdown_html.cpp
  table_section.cpp
  parameters_section.cpp
  mission_section.cpp
  page_parts.cpp
  report_page.cpp
  figure_sweep.cpp
  sweep_page.cpp
  report_command.cpp
)
target_link_libraries(plume_report
  PUBLIC plume_scenarios
  PRIVATE CLI11::CLI11 plume_warnings)
