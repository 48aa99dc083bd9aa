// The parts of the `wake` Python module, each adding its functions and classes to the module.
#pragma once

#include <pybind11/pybind11.h>

#include <cstdint>

namespace wake::python {

// wake.Simulation: one scene with one variant, stepped from Python, fields as numpy copies.
void bindSimulation(pybind11::module_& m);
// wake.induced_velocity: filament Biot-Savart velocities at given points.
void bindVortex(pybind11::module_& m);

// An OpenMP thread count as the module's functions take it: 0 for OpenMP's default, else in
// [1, kMaxThreads] as wake-run's --threads; anything else raises ValueError naming the range.
int checkedThreads(std::int64_t threads);

}  // namespace wake::python
