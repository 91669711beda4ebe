add_executable(bus_run_tests bus_run_test.cpp process_run_test.cpp foreign_vehicle_test.cpp ros2_naming_test.cpp
               batch_isolation_test.cpp)
target_link_libraries(bus_run_tests PRIVATE plume_bus_run GTest::gtest_main plume_warnings)
target_compile_definitions(bus_run_tests PRIVATE PLUME_SOURCE_DIR="${PROJECT_SOURCE_DIR}" PLUME_EXE="$<TARGET_FILE:plume>"
  PLUME_FOREIGN_VEHICLE="$<TARGET_FILE:foreign_vehicle>")
add_dependencies(bus_run_tests plume foreign_vehicle)
gtest_discover_tests(bus_run_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)
