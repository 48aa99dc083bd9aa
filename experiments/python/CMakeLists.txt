# The pybind11 module `wake`: the experiment runner's Simulation and the filament Biot-Savart
# evaluation, for Python analysis and tests. Built into ${CMAKE_BINARY_DIR}/python so that
# PYTHONPATH=<build>/python python3 -c "import wake" works.
# NO_EXTRAS: no link-time optimisation, whose serial link step costs more build time than it
# saves at run time (the hot loops live in the static libraries, already optimised).
pybind11_add_module(wake NO_EXTRAS
  wake_module.cpp
  simulation_binding.cpp
  vortex_binding.cpp
)
target_link_libraries(wake PRIVATE wake_runner wake_vortex)
set_target_properties(wake PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
# pybind11's and Python's headers come in through imported targets, i.e. as SYSTEM includes,
# so the project's warning set applies to this module's own code only.
wake_set_warnings(wake)
# Its tests (tests/python) run under pytest from scripts/test.sh, not under CTest.
