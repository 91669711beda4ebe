# Study programs: not part of `plume`; each writes data for a script under
# scripts/ (scenarios/studies/README.md).
add_executable(lcdp_stream lcdp_stream.cpp)
target_link_libraries(lcdp_stream PRIVATE plume_scenarios CLI11::CLI11 plume_warnings)
add_executable(study_lcdp_scatter lcdp_scatter.cpp)
target_link_libraries(study_lcdp_scatter PRIVATE plume_scenarios plume_warnings Threads::Threads)
