add_executable(scenarios_tests
  scoring_test.cpp
  confidence_test.cpp
  expectations_test.cpp
  shard_from_environment_test.cpp
  sweep_test.cpp
  lcdp_statistics_test.cpp
  swarm_scoring_test.cpp
  results_runs_test.cpp
  results_summary_test.cpp
  scenario_loader_test.cpp
  named_parts_test.cpp
  unset_settings_test.cpp
  results_revision_test.cpp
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

# Automated scenario tests: shipped scenario files whose `expect` blocks CI
# checks, as a user would set them up (scenarios/README.md, "Expectations").
# Each starts from an empty folder (a stale one would be resumed) and leaves
# its JUnit verdicts in build/junit/. NAME:FILE:RUNS (RUNS 0 = the file's own).
set(plume_scenario_checks "smoke:smoke.json:0")
foreach(check ${plume_scenario_checks})
  string(REPLACE ":" ";" parts "${check}")
  list(GET parts 0 check_name)
  list(GET parts 1 check_file)
  list(GET parts 2 check_runs)
  set(runs_option "")
  if(NOT check_runs STREQUAL "0")
    set(runs_option "--runs ${check_runs}")
  endif()
  add_test(NAME ScenarioExpectations.${check_name}
           COMMAND sh -c "rm -rf \"$1\" && mkdir -p \"$(dirname \"$3\")\" && exec \"$0\" run \"$2\" $4 --jobs 2 -q --out \"$1\" --junit \"$3\""
                   $<TARGET_FILE:plume> ${CMAKE_BINARY_DIR}/scenario_checks/${check_name}
                   ${PROJECT_SOURCE_DIR}/scenarios/${check_file} ${CMAKE_BINARY_DIR}/junit/${check_name}.xml
                   "${runs_option}")
  set_tests_properties(ScenarioExpectations.${check_name} PROPERTIES TIMEOUT 900)
endforeach()

# The study script's replay of the cooperative declarators equals the
# declarators on their own runs (README "Swarm").
add_test(NAME CooperativeRulesReplay.EqualsTheDeclaratorsOnTheirRuns
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cooperative_rules_replay.sh $<TARGET_FILE:lcdp_stream> ${PROJECT_SOURCE_DIR})
set_tests_properties(CooperativeRulesReplay.EqualsTheDeclaratorsOnTheirRuns PROPERTIES TIMEOUT 300)
