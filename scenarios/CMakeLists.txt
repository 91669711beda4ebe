# Scenarios: schema, loader, single run, batch runner, scorer, results files
# and the run/validate/merge subcommands. One static library; the `plume`
# host (app/) calls plume::scenarios::register_subcommands().

# The schema is embedded so `plume` validates scenarios wherever it runs.
set(schema_json ${CMAKE_CURRENT_SOURCE_DIR}/scenario.schema.json)
set(schema_header ${CMAKE_BINARY_DIR}/generated/scenarios/embedded_schema.h)
add_custom_command(
  OUTPUT ${schema_header}
  COMMAND ${CMAKE_COMMAND} -DIN=${schema_json} -DOUT=${schema_header}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_schema.cmake
  DEPENDS ${schema_json} ${CMAKE_CURRENT_SOURCE_DIR}/embed_schema.cmake
  COMMENT "Embedding the scenario schema")

add_library(plume_scenarios STATIC
  score.cpp
  scoring.cpp
  confidence.cpp
  expectations.cpp
  sweep_grid.cpp
  sweep_results.cpp
  shard_from_environment.cpp
  lcdp_statistics.cpp
  swarm_scoring.cpp
  closest_approach.cpp
  scenario.cpp
  schema_check.cpp
  scenario_loader.cpp
  unset_settings.cpp
  named_registry.cpp
  declarator_registry.cpp
  behavior_registry.cpp
  agent_assembly.cpp
  external_vehicles.cpp
  single_run.cpp
  results_runs.cpp
  runs_check.cpp
  scenario_digest.cpp
  durable_write.cpp
  folder_lock.cpp
  json_depth.cpp
  work_limits.cpp
  results_summary.cpp
  results_swarm.cpp
  declarator_display_name.cpp
  results_table.cpp
  results_trace.cpp
  progress.cpp
  batch_runner.cpp
  cli/scenario_commands.cpp
  cli/expectation_verdict.cpp
  cli/sweep_command.cpp
  ${schema_header}
)
target_include_directories(plume_scenarios PRIVATE ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(plume_scenarios
  PUBLIC plume_root_include plume_world_config plume_vehicles_config plume_components
         nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE valijson CLI11::CLI11 plume_warnings)
