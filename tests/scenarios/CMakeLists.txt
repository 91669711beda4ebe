add_executable(scenarios_tests
  scoring_test.cpp
  confidence_test.cpp
  expectations_test.cpp
  shard_from_environment_test.cpp
  sweep_test.cpp
  lcdp_statistics_test.cpp
  swarm_scoring_test.cpp
  results_runs_test.cpp
  scenario_loader_test.cpp
  schema_bounds_test.cpp
  batch_runner_test.cpp
  paper_table1_test.cpp
  end_to_end_test.cpp
  cli_test.cpp
  durable_write_test.cpp
  scenario_limits_test.cpp
)
target_link_libraries(scenarios_tests PRIVATE plume_scenarios GTest::gtest_main plume_warnings)
target_compile_definitions(scenarios_tests PRIVATE
  PLUME_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  PLUME_HOST="$<TARGET_FILE:plume>")
# cli_test runs the real `plume` command.
add_dependencies(scenarios_tests plume)
gtest_discover_tests(scenarios_tests)

# Results folders treated as careless users and hostile folders treat them,
# through the real `plume` command (scenarios/README.md, "Results folder").
add_executable(integrity_tests results_integrity_test.cpp chaos_test.cpp)
target_link_libraries(integrity_tests PRIVATE plume_scenarios GTest::gtest_main plume_warnings)
target_compile_definitions(integrity_tests PRIVATE
  PLUME_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  PLUME_HOST="$<TARGET_FILE:plume>")
add_dependencies(integrity_tests plume)
gtest_discover_tests(integrity_tests PROPERTIES TIMEOUT 300)
