# Turbulent wake synthesis shared by the wake variants: the wake region Cv, filament sampling
# and emission (paper Fig. 3, Eqs. 5-7), the induced-velocity superposition (Eq. 9) and the
# stages of the filament and vortex particle variants.
add_library(wake_synthesis STATIC
  wake_region.cpp
  filament_sampling.cpp
  shed_circulation.cpp
  filament_emission.cpp
  alternating_shedding.cpp
  strouhal_relation.cpp
  liquid_velocity_sampling.cpp
  solid_constraint.cpp
  induced_velocity_superposition.cpp
  filament_wake_stages.cpp
  wake_step.cpp
  grid_interpolated_field.cpp
  vortex_particle_stages.cpp
  wake_outputs.cpp
  wake_section.cpp
)
target_link_libraries(wake_synthesis PUBLIC wake_core wake_vortex OpenMP::OpenMP_CXX)
target_compile_options(wake_synthesis PRIVATE -fno-math-errno)
wake_set_warnings(wake_synthesis)
