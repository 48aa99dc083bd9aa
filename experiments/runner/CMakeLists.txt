# The runner library is shared by wake-run and the Python module.
add_library(wake_runner STATIC
  scene_builder.cpp
  simulation.cpp
  hdf5_output.cpp
  writer_lock.cpp
  xdmf_writer.cpp
  progress_line.cpp
  run_loop.cpp
  checkpoint.cpp
  output_paths.cpp
)
add_dependencies(wake_runner wake_build_info)
target_include_directories(wake_runner PUBLIC ${CMAKE_SOURCE_DIR}/experiments
                                       PRIVATE ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(wake_runner PUBLIC wake_scene wake_variants wake_mesh
                                         nlohmann_json::nlohmann_json hdf5::hdf5_cpp hdf5::hdf5)
wake_set_warnings(wake_runner)

add_executable(wake-run wake_run_main.cpp)
target_link_libraries(wake-run PRIVATE wake_runner)
wake_set_warnings(wake-run)
