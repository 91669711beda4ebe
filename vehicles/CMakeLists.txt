# vehicles: the pure vehicle-agent core (Eigen + std only), its JSON config
# edge, and (when present) the DDS vehicle component on top.
add_library(plume_vehicles_core STATIC
  remus_dynamics.cpp
  autopilot.cpp
  lcdp_queue.cpp
  siz_t.cpp
  siz_f.cpp
  find_plume.cpp
  maintain_plume.cpp
  reacquire_plume.cpp
  avoidance.cpp
  vehicle_agent.cpp
)
target_link_libraries(plume_vehicles_core
  PUBLIC Eigen3::Eigen plume_root_include
  PRIVATE plume_warnings)

# JSON edge (nlohmann), kept out of the pure core.
add_library(plume_vehicles_config STATIC vehicle_config.cpp)
target_link_libraries(plume_vehicles_config
  PUBLIC plume_vehicles_core plume_vector2_json
  PRIVATE plume_warnings)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/component/CMakeLists.txt)
  add_subdirectory(component)
endif()
