# What `cmake --install` puts where (GNUInstallDirs), the CMake package
# plume_swarm (namespaced targets plume_swarm::world, ::vehicles, ...) and the
# Debian package CPack builds from it. Included from the top-level
# CMakeLists.txt once every area's targets exist.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(plume_install_include ${CMAKE_INSTALL_INCLUDEDIR}/plume_swarm)
set(plume_install_cmake ${CMAKE_INSTALL_LIBDIR}/cmake/plume_swarm)
set(plume_install_data ${CMAKE_INSTALL_DATADIR}/plume_swarm)

# Library targets and the names they carry in the package.
set(plume_exported_targets
  plume_root_include:root_include
  plume_warnings:warnings
  plume_msgs:msgs
  plume_vector2_json:vector2_json
  plume_components:components
  plume_world_core:world
  plume_world_config:world_config
  plume_world_service:world_service
  plume_sample_checks:sample_checks
  plume_vehicles_core:vehicles
  plume_vehicles_config:vehicles_config
  plume_vehicle_component:vehicle_component
  plume_scenarios:scenarios
  plume_bus_run:bus_run
  plume_security:security
  plume_report:report
  plume_host:host
  plume:plume)
set(plume_install_targets)
foreach(pair ${plume_exported_targets})
  string(REPLACE ":" ";" parts ${pair})
  list(GET parts 0 target)
  list(GET parts 1 export_name)
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${export_name})
  # In-tree consumers (add_subdirectory) use the same names as installed ones.
  get_target_property(type ${target} TYPE)
  if(NOT type STREQUAL "EXECUTABLE")
    add_library(plume_swarm::${export_name} ALIAS ${target})
  endif()
  list(APPEND plume_install_targets ${target})
endforeach()

install(TARGETS ${plume_install_targets}
  EXPORT plume_swarmTargets
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${plume_install_include})

# Headers: every header of the installed libraries, under the paths the code
# includes them by ("world/flow_field.h"); which are public API is said in
# each folder's README.
foreach(area components world vehicles scenarios)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${area}/ DESTINATION ${plume_install_include}/${area}
          FILES_MATCHING PATTERN "*.h")
endforeach()
install(FILES ${CMAKE_BINARY_DIR}/generated/plume_version.h DESTINATION ${plume_install_include})
# The generated IDL types (fastddsgen output of this build) and the IDL itself.
install(DIRECTORY ${CMAKE_BINARY_DIR}/idl_gen/ DESTINATION ${plume_install_include}/idl_gen
        FILES_MATCHING PATTERN "*.h")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/idl/ DESTINATION ${plume_install_data}/idl
        FILES_MATCHING PATTERN "*.idl")
# The scenario schema, the shipped scenarios and the DDS XML profiles (the
# binaries embed both; these copies are for editors, users and other vendors).
install(FILES ${PROJECT_SOURCE_DIR}/scenarios/scenario.schema.json DESTINATION ${plume_install_data})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scenarios/ DESTINATION ${plume_install_data}/scenarios
        FILES_MATCHING PATTERN "*.json" PATTERN "app" EXCLUDE PATTERN "report" EXCLUDE
        PATTERN "bus_run" EXCLUDE PATTERN "security" EXCLUDE PATTERN "cli" EXCLUDE)
install(FILES ${PROJECT_SOURCE_DIR}/components/dds/profiles/plume_profiles.xml DESTINATION ${plume_install_data})

install(EXPORT plume_swarmTargets NAMESPACE plume_swarm:: DESTINATION ${plume_install_cmake})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/plume_swarmConfig.cmake.in
  ${CMAKE_BINARY_DIR}/plume_swarmConfig.cmake INSTALL_DESTINATION ${plume_install_cmake})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/plume_swarmConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/plume_swarmConfig.cmake ${CMAKE_BINARY_DIR}/plume_swarmConfigVersion.cmake
        DESTINATION ${plume_install_cmake})

# Debian package: `cpack -G DEB` in the build tree. Its dependencies are the
# Debian packages the installed headers and libraries need (a user's build
# links the static libraries, so the -dev packages), and those of `plume`.
set(CPACK_PACKAGE_NAME plume-swarm)
set(CPACK_PACKAGE_VENDOR "plume-swarm")
set(CPACK_PACKAGE_CONTACT "plume-swarm maintainers <plume-swarm@invalid>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Multi-vehicle chemical plume tracing studies over DDS (Farrell plume, REMUS agents, SIZ_T/SIZ_F)")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS
    "libfastrtps-dev (>= 2.9), libfastcdr-dev, libeigen3-dev (>= 3.3), nlohmann-json3-dev (>= 3.10), libcli11-dev, libvalijson-dev, libssl-dev")
include(CPack)
