add_executable(vehicles_tests
  remus_dynamics_test.cpp
  autopilot_test.cpp
  lcdp_queue_test.cpp
  siz_t_test.cpp
  siz_f_test.cpp
  behaviors_test.cpp
  cloverleaf_test.cpp
  mode_transitions_test.cpp
  end_to_end_test.cpp
  allocation_test.cpp
  vehicle_config_test.cpp
  avoidance_test.cpp
  encounter_test.cpp
  cooperation_test.cpp
)
target_link_libraries(vehicles_tests PRIVATE plume_vehicles_config GTest::gtest_main plume_warnings)
gtest_discover_tests(vehicles_tests)
