# Programs that produce the data behind README figures; each prints CSV and a
# summary. Built with the tree so they keep compiling, never installed.
add_executable(study_lcdp_scatter lcdp_scatter.cpp)
target_link_libraries(study_lcdp_scatter PRIVATE plume_scenarios plume_warnings Threads::Threads)
