# vehicles: the pure vehicle-agent core (Eigen + std only), its JSON config
# edge, and the DDS vehicle component on top (component/).
add_library(plume_vehicles_core STATIC
  agent_params.cpp
  remus_dynamics.cpp
  autopilot.cpp
  lcdp_queue.cpp
  siz_t.cpp
  siz_f.cpp
  swarm_siz_f.cpp
  lcdp_front.cpp
  swarm_siz_f_mean_flow.cpp
  swarm_siz_f_confirmed.cpp
  find_plume.cpp
  maintain_plume.cpp
  reacquire_plume.cpp
  encounter_memory.cpp
  avoidance.cpp
  cloverleaf_turns.cpp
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

add_subdirectory(component)
