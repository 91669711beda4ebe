# The component framework: ports, the in-process and Fast DDS buses, the
# lock-step helpers, QoS profiles, and the subcommand registry that the
# `plume` host (scenarios/app/) fills. It knows no area.

# The JSON form of a 2-vector shared by every folder's JSON edge; Eigen and
# nlohmann-json only, no DDS.
add_library(plume_vector2_json INTERFACE)
target_link_libraries(plume_vector2_json INTERFACE plume_root_include Eigen3::Eigen nlohmann_json::nlohmann_json)

# The XML profiles are embedded so every binary finds them wherever it runs.
set(profiles_xml ${CMAKE_CURRENT_SOURCE_DIR}/dds/profiles/plume_profiles.xml)
set(profiles_header ${CMAKE_BINARY_DIR}/generated/components/dds/embedded_profiles.h)
add_custom_command(
  OUTPUT ${profiles_header}
  COMMAND ${CMAKE_COMMAND} -DIN=${profiles_xml} -DOUT=${profiles_header}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/dds/embed_profiles.cmake
  DEPENDS ${profiles_xml} ${CMAKE_CURRENT_SOURCE_DIR}/dds/embed_profiles.cmake
  COMMENT "Embedding Fast DDS profiles")

add_library(plume_components STATIC
  inprocess_bus.cpp
  sample_origin.cpp
  sender_binding.cpp
  lockstep_master.cpp
  component.cpp
  message_types.cpp
  dds/dds_bus.cpp
  dds/participant_pool.cpp
  dds/discovery.cpp
  dds/qos_mismatch.cpp
  dds/security_properties.cpp
  dds/pem_certificate.cpp
  dds/secure_peers.cpp
  cli/subcommand_registry.cpp
  ${profiles_header}
)
target_include_directories(plume_components PRIVATE ${CMAKE_BINARY_DIR}/generated)
find_package(OpenSSL REQUIRED)  # checks credentials before a secure participant is made (dds/security_properties.cpp)
target_link_libraries(plume_components PUBLIC plume_root_include plume_msgs Threads::Threads
                      PRIVATE OpenSSL::Crypto plume_warnings)
