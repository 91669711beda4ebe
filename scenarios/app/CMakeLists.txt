# The `plume` host: the composition root above every area. It links each
# area's subcommands directly; an area that is missing fails at configure
# time (an unknown target), never silently.
add_executable(plume main.cpp)
target_link_libraries(plume PRIVATE
  plume_scenarios           # run, validate, merge
  plume_report              # report
  plume_security            # keys
  plume_bus_run             # world, vehicle, score (the world service, vehicle component and run recorder alone)
  plume_world_service
  plume_vehicle_component
  plume_components
  CLI11::CLI11
  plume_warnings)
