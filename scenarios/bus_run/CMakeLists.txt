# One run as components on a bus (world service, vehicles, run recorder).
add_library(plume_bus_run STATIC bus_run.cpp run_recorder.cpp run_result_json.cpp process_commands.cpp process_run.cpp
            process_batch.cpp domain_claim.cpp shm_cleanup.cpp teardown_watchdog.cpp)
target_link_libraries(plume_bus_run PUBLIC plume_scenarios plume_world_service plume_sample_checks plume_vehicle_component PRIVATE CLI11::CLI11 plume_warnings)
