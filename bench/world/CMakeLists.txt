add_executable(bench_world world_bench.cpp)
target_link_libraries(bench_world PRIVATE plume_world_core benchmark::benchmark plume_warnings)

# Not a benchmark: the plume statistics tool behind world/README.md's tables.
add_executable(plume_stats plume_stats.cpp)
target_link_libraries(plume_stats PRIVATE plume_world_core nlohmann_json::nlohmann_json CLI11::CLI11 plume_warnings)
