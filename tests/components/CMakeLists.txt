add_library(plume_components_testing STATIC ticker_echo.cpp)
target_link_libraries(plume_components_testing PUBLIC plume_components PRIVATE plume_warnings)

add_executable(lockstep_peer lockstep_peer_main.cpp)
target_link_libraries(lockstep_peer PRIVATE plume_components_testing plume_warnings)

add_executable(components_tests
  inprocess_bus_test.cpp
  dds_bus_test.cpp
  lockstep_master_test.cpp
  cross_process_lockstep_test.cpp
  bus_equivalence_test.cpp
  sample_origin_test.cpp
  guarded_type_support_test.cpp
  dds_delivery_test.cpp
)
target_link_libraries(components_tests PRIVATE plume_components_testing GTest::gtest_main plume_warnings)
target_compile_definitions(components_tests PRIVATE PLUME_LOCKSTEP_PEER="$<TARGET_FILE:lockstep_peer>"
                                                   PLUME_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(components_tests lockstep_peer)
gtest_discover_tests(components_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 180 RUN_SERIAL TRUE)

# Topic descriptors make a port of the wrong type a compile error: the
# control builds with the suite; each mismatch is compiled by its test, which
# passes only on the compiler's refusal naming the mismatch.
add_library(topic_mismatch_control OBJECT topic_mismatch.cpp)
target_link_libraries(topic_mismatch_control PRIVATE plume_components plume_warnings)
foreach(mismatch 1 2)
  add_library(topic_mismatch_${mismatch} OBJECT EXCLUDE_FROM_ALL topic_mismatch.cpp)
  target_link_libraries(topic_mismatch_${mismatch} PRIVATE plume_components)
  target_compile_definitions(topic_mismatch_${mismatch} PRIVATE PLUME_MISMATCH=${mismatch})
endforeach()
add_test(NAME Topics.HandlerOfAnotherTypeDoesNotCompile
         COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target topic_mismatch_1)
set_tests_properties(Topics.HandlerOfAnotherTypeDoesNotCompile PROPERTIES
  PASS_REGULAR_EXPRESSION "the handler must accept the topic's message type")
add_test(NAME Topics.WriterOfAnotherTypeDoesNotCompile
         COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target topic_mismatch_2)
set_tests_properties(Topics.WriterOfAnotherTypeDoesNotCompile PROPERTIES
  PASS_REGULAR_EXPRESSION "Publisher<plume_msgs::msg::SensorReading>")
