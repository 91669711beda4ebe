# The round-trip benchmark drives the test suite's lock-step peer, so it is
# built only with PLUME_BUILD_TESTS.
if(TARGET lockstep_peer)
  add_executable(bench_components lockstep_round_bench.cpp round_trip_floor_bench.cpp)
  target_link_libraries(bench_components PRIVATE plume_components_testing plume_security benchmark::benchmark plume_warnings)
  target_compile_definitions(bench_components PRIVATE PLUME_LOCKSTEP_PEER="$<TARGET_FILE:lockstep_peer>")
  add_dependencies(bench_components lockstep_peer)
endif()
