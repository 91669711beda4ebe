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
  plume_statistics.cpp
)
target_link_libraries(plume_world_core PUBLIC Eigen3::Eigen plume_root_include PRIVATE plume_warnings)

# Header-only: world_config.h lists each struct's keys once.
add_library(plume_world_config INTERFACE)
target_link_libraries(plume_world_config INTERFACE plume_world_core plume_vector2_json)

add_subdirectory(service)
