cmake_minimum_required(VERSION 3.16)
project(plume_swarm VERSION 0.1.0 LANGUAGES CXX)

# One build for the whole project: the wire contract (idl/), the component
# framework (components/), the pure cores and their components (world/,
# vehicles/), the scenario runner and scorer (scenarios/), the `plume` host on
# top of them all (scenarios/app/), tests and benchmarks.

option(PLUME_BUILD_TESTS "Build the GoogleTest suite" ON)
option(PLUME_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(PLUME_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(PLUME_FUZZ "Build the libFuzzer harnesses of tests/fuzz (clang; scripts/fuzz.sh)" OFF)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

if(PLUME_FUZZ)
  # Coverage for libFuzzer and ASan + UBSan in every project object; the
  # harnesses link the fuzzer's main (tests/fuzz/CMakeLists.txt).
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

if(PLUME_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(fastcdr REQUIRED)
find_package(fastrtps 2.9 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(valijson REQUIRED)
find_package(Threads REQUIRED)

# Project warnings apply to our own targets only (generated IDL code is exempt).
add_library(plume_warnings INTERFACE)
target_compile_options(plume_warnings INTERFACE -Wall -Wextra -Wpedantic)

# Every project header is included from the repository root, e.g.
# "world/flow_field.h"; generated types from the build tree, e.g.
# "plume_msgs/msg/SensorReading.h".
add_library(plume_root_include INTERFACE)
target_include_directories(plume_root_include INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                                     $<INSTALL_INTERFACE:include/plume_swarm>)

configure_file(components/version.h.in ${CMAKE_BINARY_DIR}/generated/plume_version.h @ONLY)
target_include_directories(plume_root_include INTERFACE $<BUILD_INTERFACE:${CMAKE_BINARY_DIR}/generated>)

add_subdirectory(idl)
add_subdirectory(components)
add_subdirectory(world)
add_subdirectory(vehicles)
add_subdirectory(scenarios)
add_subdirectory(scenarios/bus_run)
add_subdirectory(scenarios/security)
add_subdirectory(scenarios/report)
add_subdirectory(scenarios/studies)
# The `plume` host, the composition root: above every area, linked to each.
add_subdirectory(scenarios/app)

# Install rules, the CMake package (find_package(plume_swarm CONFIG)) and the
# Debian package (CPack), for building on plume-swarm from another tree.
include(scenarios/app/install.cmake)

if(PLUME_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()

if(PLUME_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

if(PLUME_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
