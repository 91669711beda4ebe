add_executable(bus_run_tests bus_run_test.cpp process_run_test.cpp foreign_vehicle_test.cpp ros2_naming_test.cpp
               batch_isolation_test.cpp sample_checks_real_run_test.cpp rejected_vehicle_test.cpp
               missed_rounds_test.cpp
               external_vehicle_test.cpp teardown_watchdog_test.cpp)
target_link_libraries(bus_run_tests PRIVATE plume_bus_run plume_sample_checks GTest::gtest_main plume_warnings)
target_compile_definitions(bus_run_tests PRIVATE PLUME_SOURCE_DIR="${PROJECT_SOURCE_DIR}" PLUME_EXE="$<TARGET_FILE:plume>"
  PLUME_HOST="$<TARGET_FILE:plume>" PLUME_FOREIGN_VEHICLE="$<TARGET_FILE:foreign_vehicle>")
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

# Inside a network namespace whose only interface is a loopback without
# multicast (`unshare -n`, root): the Cyclone DDS vehicle
# (idl/examples/cyclone_vehicle.c, where Cyclone is installed) flown as an
# external vehicle and its XCDR2 mismatch reported; a batch through a Fast DDS
# Discovery Server (fastdds-tools).
# The Discovery Server (fastdds-tools), in the same namespace.
find_program(UNSHARE unshare)
find_program(IP ip)
find_program(FAST_DISCOVERY_SERVER fast-discovery-server)
set(no_multicast_sources)
set(no_multicast_definitions PLUME_HOST="$<TARGET_FILE:plume>" PLUME_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(TARGET cyclone_vehicle)
  list(APPEND no_multicast_sources cross_vendor_test.cpp)
  list(APPEND no_multicast_definitions PLUME_CYCLONE_VEHICLE="$<TARGET_FILE:cyclone_vehicle>")
endif()
if(FAST_DISCOVERY_SERVER)
  list(APPEND no_multicast_sources discovery_server_test.cpp)
  list(APPEND no_multicast_definitions PLUME_DISCOVERY_SERVER="${FAST_DISCOVERY_SERVER}")
endif()
if(no_multicast_sources)
  add_executable(no_multicast_tests ${no_multicast_sources})
  target_link_libraries(no_multicast_tests PRIVATE plume_components GTest::gtest_main plume_warnings
                        nlohmann_json::nlohmann_json)
  target_compile_definitions(no_multicast_tests PRIVATE ${no_multicast_definitions})
  add_dependencies(no_multicast_tests plume)
  if(TARGET cyclone_vehicle)
    add_dependencies(no_multicast_tests cyclone_vehicle)
  endif()
  if(UNSHARE AND IP)
    add_test(NAME NoMulticast.CrossVendorAndDiscoveryServerInANamespaceWithoutMulticast
             COMMAND ${UNSHARE} -n sh -c "${IP} link set lo up && PLUME_EXPECT_NO_MULTICAST=1 exec $<TARGET_FILE:no_multicast_tests>")
    set_tests_properties(NoMulticast.CrossVendorAndDiscoveryServerInANamespaceWithoutMulticast
                         PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)
  endif()
endif()

# One run across two network namespaces joined by a veth pair (root; skipped
# where ip netns is refused): docs/multi_host.md.
add_executable(two_namespaces_tests two_namespaces_test.cpp)
target_link_libraries(two_namespaces_tests PRIVATE plume_bus_run GTest::gtest_main plume_warnings)
target_compile_definitions(two_namespaces_tests PRIVATE PLUME_EXE="$<TARGET_FILE:plume>")
add_dependencies(two_namespaces_tests plume)
gtest_discover_tests(two_namespaces_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)

# The ROS 2 interface package (idl/plume_msgs) lists every message; it cannot be built here (no ROS 2).
add_test(NAME RosidlPackageListsEveryIdl
         COMMAND ${CMAKE_COMMAND} -DPACKAGE_DIR=${PROJECT_SOURCE_DIR}/idl/plume_msgs
                 -P ${PROJECT_SOURCE_DIR}/idl/cmake/check_rosidl_list.cmake)
