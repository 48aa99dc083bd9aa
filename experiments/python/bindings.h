// The parts of the `wake` Python module, each adding its functions and classes to the module.
#pragma once

#include <pybind11/pybind11.h>

namespace wake::python {

// wake.Simulation: one scene with one variant, stepped from Python, fields as numpy views.
void bindSimulation(pybind11::module_& m);
// wake.induced_velocity: filament Biot-Savart velocities at given points.
void bindVortex(pybind11::module_& m);

}  // namespace wake::python
