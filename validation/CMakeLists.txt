# One folder per analytic validation case: its program, exact solution and tolerances.
add_subdirectory(vortex_ring)
