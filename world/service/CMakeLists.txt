# The world service component: the plume world on a bus, lock-step master.
add_library(plume_world_service STATIC world_service.cpp swarm_relay.cpp)
target_link_libraries(plume_world_service PUBLIC plume_world_core plume_components plume_sample_checks PRIVATE plume_warnings)

# Checks on received samples (sample_checks.h): pure, over the wire types
# only, so the world service, the scorer and the fuzz harnesses share them.
add_library(plume_sample_checks STATIC sample_checks.cpp)
target_link_libraries(plume_sample_checks PUBLIC plume_msgs plume_root_include PRIVATE plume_warnings)
