wake_add_gtest(surface_tests
  SOURCES normalised_divergence_test.cpp csf_surface_tension_test.cpp
  LIBS wake_surface)

# Droplets through the real pipeline (variant wcsph_st): Laplace pressure, long-run stability.
wake_add_gtest(surface_physics_tests SOURCES droplet_test.cpp LIBS wake_runner LABELS physics)

# The scene section and the wcsph_st pipeline.
wake_add_gtest(surface_variant_tests SOURCES surface_tension_variant_test.cpp LIBS wake_runner)
