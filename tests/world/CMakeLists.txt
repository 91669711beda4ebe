add_executable(world_tests
  random_test.cpp
  coloured_noise_test.cpp
  flow_field_test.cpp
  filaments_test.cpp
  filament_kernels_test.cpp
  plume_model_test.cpp
  instrument_test.cpp
  period_test.cpp
  world_config_test.cpp
  stride_test.cpp
  allocation_test.cpp
)
target_link_libraries(world_tests PRIVATE plume_world_core plume_world_config GTest::gtest_main plume_warnings)
gtest_discover_tests(world_tests DISCOVERY_TIMEOUT 30)

# The checks on received samples (world/service/sample_checks.h).
add_executable(sample_checks_tests sample_checks_test.cpp)
target_link_libraries(sample_checks_tests PRIVATE plume_sample_checks GTest::gtest_main plume_warnings)
gtest_discover_tests(sample_checks_tests DISCOVERY_TIMEOUT 30)

# The world's relay of what vehicles share (world/service/swarm_relay.h).
add_executable(swarm_relay_tests swarm_relay_test.cpp)
target_link_libraries(swarm_relay_tests PRIVATE plume_world_service GTest::gtest_main plume_warnings)
gtest_discover_tests(swarm_relay_tests DISCOVERY_TIMEOUT 30)
