# Plume world. The pure core (plume_world_core) depends on Eigen and the
# standard library only; JSON lives in plume_world_config; the world service
# component (service/) builds on both.

add_library(plume_world_core STATIC
  random.cpp
  plume_params.cpp
  flow_field.cpp
  filaments.cpp
  plume_model.cpp
  instrument.cpp
  period.cpp
  run_seeds.cpp
)
target_link_libraries(plume_world_core PUBLIC Eigen3::Eigen plume_root_include PRIVATE plume_warnings)

add_library(plume_world_config STATIC world_config.cpp)
target_link_libraries(plume_world_config PUBLIC plume_world_core nlohmann_json::nlohmann_json PRIVATE plume_warnings)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/service/CMakeLists.txt)
  add_subdirectory(service)
endif()
