# The `plume` host: the composition root above every area. plume_host links
# each area's subcommands directly; an area that is missing fails at
# configure time (an unknown target), never silently. `plume` is its main().
add_library(plume_host STATIC host.cpp)
target_link_libraries(plume_host
  PUBLIC
  plume_scenarios           # run, validate, merge, sweep
  plume_report              # report
  plume_security            # keys
  plume_bus_run             # world, vehicle, score (the world service, vehicle component and run recorder alone)
  plume_world_service
  plume_vehicle_component
  plume_components
  PRIVATE
  CLI11::CLI11
  plume_warnings)

add_executable(plume main.cpp)
target_link_libraries(plume PRIVATE plume_host plume_warnings)
