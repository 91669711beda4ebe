# A study's own host built against an installed plume-swarm alone, with its
# own declarator (upflow_centroid) and Find-Plume layer (lawnmower):
#   cmake -S examples/out_of_tree -B build-example -DCMAKE_PREFIX_PATH=/install/prefix
#   cmake --build build-example && build-example/my_plume run study_centroid.json
cmake_minimum_required(VERSION 3.16)
project(my_plume_study LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(plume_swarm 0.1 CONFIG REQUIRED)

add_executable(my_plume main.cpp upflow_centroid.cpp lawnmower.cpp)
target_link_libraries(my_plume PRIVATE plume_swarm::host)
