add_library(wake_core STATIC
  neighbour_search.cpp
  morton.cpp
  pipeline.cpp
  fluid_particles.cpp
  fault_check.cpp
)
target_include_directories(wake_core PUBLIC ${CMAKE_SOURCE_DIR}/solvers)
target_link_libraries(wake_core PUBLIC OpenMP::OpenMP_CXX)
wake_set_warnings(wake_core)
