# Each folder is one static library; variants/ composes them into solver pipelines.
add_subdirectory(core)
add_subdirectory(mesh)
add_subdirectory(sph)
add_subdirectory(variants)
add_subdirectory(vortex)
add_subdirectory(surface)
add_subdirectory(synthesis)
add_subdirectory(turbulence)
