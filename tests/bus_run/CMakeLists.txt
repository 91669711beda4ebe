add_executable(bus_run_tests bus_run_test.cpp process_run_test.cpp foreign_vehicle_test.cpp ros2_naming_test.cpp
               batch_isolation_test.cpp sample_checks_real_run_test.cpp rejected_vehicle_test.cpp)
target_link_libraries(bus_run_tests PRIVATE plume_bus_run plume_sample_checks GTest::gtest_main plume_warnings)
target_compile_definitions(bus_run_tests PRIVATE PLUME_SOURCE_DIR="${PROJECT_SOURCE_DIR}" PLUME_EXE="$<TARGET_FILE:plume>"
  PLUME_FOREIGN_VEHICLE="$<TARGET_FILE:foreign_vehicle>")
add_dependencies(bus_run_tests plume foreign_vehicle)
gtest_discover_tests(bus_run_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)

# DDS Security mode: a hostile participant (hostile_peer) beside secure runs.
add_executable(hostile_peer hostile_peer.cpp)
target_link_libraries(hostile_peer PRIVATE plume_components plume_msgs)
add_executable(security_tests security_test.cpp)
target_link_libraries(security_tests PRIVATE plume_bus_run plume_security GTest::gtest_main plume_warnings)
target_compile_definitions(security_tests PRIVATE PLUME_EXE="$<TARGET_FILE:plume>"
  PLUME_HOSTILE_PEER="$<TARGET_FILE:hostile_peer>")
add_dependencies(security_tests plume hostile_peer)
gtest_discover_tests(security_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)

# Default mode: the same hostile participant, one attack of the issue per run.
add_executable(hostile_peer_tests hostile_peer_test.cpp)
target_link_libraries(hostile_peer_tests PRIVATE plume_bus_run GTest::gtest_main plume_warnings)
target_compile_definitions(hostile_peer_tests PRIVATE PLUME_EXE="$<TARGET_FILE:plume>"
  PLUME_HOSTILE_PEER="$<TARGET_FILE:hostile_peer>")
add_dependencies(hostile_peer_tests plume hostile_peer)
gtest_discover_tests(hostile_peer_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)
