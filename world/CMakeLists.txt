# Plume world. The pure core (plume_world_core) depends on Eigen and the
# standard library only; JSON lives in plume_world_config; the world service
# component (service/) builds on both.

add_library(plume_world_core STATIC
  random.cpp
  normal_stream.cpp
  plume_params.cpp
  flow_field.cpp
  filaments.cpp
  filament_kernels.cpp
  plume_model.cpp
  instrument.cpp
  period.cpp
  run_seeds.cpp
  plume_statistics.cpp
)
target_link_libraries(plume_world_core PUBLIC Eigen3::Eigen plume_root_include PRIVATE plume_warnings)
# The hot loops have AVX2 variants chosen at run time. No contraction of
# a * b + c into a fused multiply-add, in any of them (a target with FMA, e.g.
# AVX-512F, would otherwise contract): every variant rounds each product and
# sum as the portable build does, so a seed gives the same plume on every x86-64.
target_compile_options(plume_world_core PRIVATE -ffp-contract=off)
# The Box-Muller square roots are one vector instruction only where sqrt need
# not set errno (its argument is never negative there).
set_source_files_properties(normal_stream.cpp PROPERTIES COMPILE_OPTIONS -fno-math-errno)

# Header-only: world_config.h lists each struct's keys once.
add_library(plume_world_config INTERFACE)
target_link_libraries(plume_world_config INTERFACE plume_world_core plume_vector2_json)

add_subdirectory(service)
