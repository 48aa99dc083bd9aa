# Vortex filaments: the filament model, Biot-Savart evaluation (paper Eqs. 9-10), rings and
# self-induced advection.
add_library(wake_vortex STATIC
  filament_set.cpp
  biot_savart.cpp
  vortex_ring.cpp
  self_induction.cpp
)
target_include_directories(wake_vortex PUBLIC ${CMAKE_SOURCE_DIR}/solvers)
target_link_libraries(wake_vortex PUBLIC OpenMP::OpenMP_CXX)
# sqrt may set errno, a side effect that stops GCC vectorising the Biot-Savart loops; the code
# never reads errno, so this changes no result.
target_compile_options(wake_vortex PRIVATE -fno-math-errno)
wake_set_warnings(wake_vortex)
