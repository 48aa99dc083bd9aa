add_library(wake_sph STATIC
  neighbour_update.cpp
  akinci_boundary.cpp
  summation_density.cpp
  boundary_pressure.cpp
  energy_budget.cpp
  tait_equation_of_state.cpp
  pressure_viscosity_forces.cpp
  time_step_control.cpp
  symplectic_euler.cpp
  obstacle_motion.cpp
  channel_flow_stages.cpp
  start_relaxation.cpp
)
target_link_libraries(wake_sph PUBLIC wake_core)
wake_set_warnings(wake_sph)
# sqrt need not set errno: it compiles to one instruction without a library-call path, which
# keeps the pair loops short and lets the compiler vectorise them.
target_compile_options(wake_sph PRIVATE -fno-math-errno)
