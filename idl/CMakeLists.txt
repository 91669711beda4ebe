# The wire contract: fastddsgen turns idl/plume_msgs/msg/*.idl into C++ types
# and PubSubTypes inside the build tree at build time; nothing generated is
# committed. ROS 2 mode (rmw type names, keyless) is chosen at run time
# (components/dds/ros2_wire_type.h), so one build speaks both.
# plume_msgs/package.xml and plume_msgs/CMakeLists.txt make the same files a
# ROS 2 interface package (colcon); this build never reads them.
find_program(FASTDDSGEN fastddsgen REQUIRED)

set(gen_root ${CMAKE_BINARY_DIR}/idl_gen)

# Generates the C++ of one interface package (idl/<package>/msg/*.idl) into
# build/idl_gen/<package>/msg; appends the sources to `out_var`. One
# fastddsgen run per package: fastddsgen also writes the files of every IDL
# a file includes, so one run per file would have parallel builds write the
# same file at once.
function(plume_generate_package package extra_flags out_var)
  file(GLOB idls CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${package}/msg/*.idl)
  set(dir ${gen_root}/${package}/msg)
  file(MAKE_DIRECTORY ${dir})
  set(sources)
  set(outputs)
  foreach(idl ${idls})
    get_filename_component(name ${idl} NAME_WE)
    list(APPEND outputs ${dir}/${name}.h ${dir}/${name}.cxx ${dir}/${name}PubSubTypes.h ${dir}/${name}PubSubTypes.cxx)
    list(APPEND sources ${dir}/${name}.cxx ${dir}/${name}PubSubTypes.cxx)
  endforeach()
  add_custom_command(
    OUTPUT ${outputs}
    COMMAND ${FASTDDSGEN} -replace -I ${CMAKE_CURRENT_SOURCE_DIR} -d ${dir} ${extra_flags} ${idls}
    COMMAND ${CMAKE_COMMAND} -DIDL_DIR=${CMAKE_CURRENT_SOURCE_DIR}/${package}/msg -DGEN_DIR=${dir}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/bound_sequences.cmake
    DEPENDS ${idls} ${CMAKE_CURRENT_SOURCE_DIR}/cmake/bound_sequences.cmake
    COMMENT "fastddsgen ${package}/msg/*.idl"
    VERBATIM)
  set(${out_var} ${${out_var}} ${sources} PARENT_SCOPE)
endfunction()

set(gen_sources)
plume_generate_package(plume_msgs "" gen_sources)
# ROS 2's own types (rt/clock) always carry ROS 2 type names.
plume_generate_package(builtin_interfaces -typeros2 gen_sources)
plume_generate_package(rosgraph_msgs -typeros2 gen_sources)
# Clock.h includes builtin_interfaces/msg/Time.h, which another command
# generates: without this a fresh -j2 build may compile Clock.cxx first.
set_source_files_properties(${gen_root}/rosgraph_msgs/msg/Clock.cxx ${gen_root}/rosgraph_msgs/msg/ClockPubSubTypes.cxx
  PROPERTIES OBJECT_DEPENDS ${gen_root}/builtin_interfaces/msg/Time.h)

add_library(plume_msgs STATIC ${gen_sources})
target_include_directories(plume_msgs SYSTEM PUBLIC $<BUILD_INTERFACE:${gen_root}> $<BUILD_INTERFACE:${gen_root}/plume_msgs/msg>
                                                  $<INSTALL_INTERFACE:include/plume_swarm/idl_gen>
                                                  $<INSTALL_INTERFACE:include/plume_swarm/idl_gen/plume_msgs/msg>)
target_include_directories(plume_msgs PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
target_link_libraries(plume_msgs PUBLIC fastrtps fastcdr)
set_target_properties(plume_msgs PROPERTIES POSITION_INDEPENDENT_CODE ON)

# An example foreign vehicle: the generated types and raw Fast DDS only.
add_executable(foreign_vehicle examples/foreign_vehicle.cpp)
target_link_libraries(foreign_vehicle PRIVATE plume_msgs plume_warnings)

# A foreign vehicle on another vendor, Eclipse Cyclone DDS (C API; Debian's
# cyclonedds-dev), over the C types its idlc generates from the same IDL:
# built only where Cyclone is installed, flown beside native vehicles by
# tests/bus_run (cross-vendor test).
find_package(CycloneDDS CONFIG QUIET)
if(CycloneDDS_FOUND)
  enable_language(C)
  file(GLOB plume_idls CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/plume_msgs/msg/*.idl)
  idlc_generate(TARGET plume_msgs_cyclone FILES ${plume_idls} INCLUDES ${CMAKE_CURRENT_SOURCE_DIR}
                BASE_DIR ${CMAKE_CURRENT_SOURCE_DIR} DEFAULT_EXTENSIBILITY final)
  add_executable(cyclone_vehicle examples/cyclone_vehicle.c)
  target_link_libraries(cyclone_vehicle PRIVATE plume_msgs_cyclone CycloneDDS::ddsc m)
  message(STATUS "Cyclone DDS ${CycloneDDS_VERSION} found: building the cross-vendor vehicle (cyclone_vehicle)")
else()
  message(STATUS "Cyclone DDS not found (Debian: cyclonedds-dev, cyclonedds-tools): no cross-vendor vehicle")
endif()
