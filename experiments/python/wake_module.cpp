// The `wake` Python module. C++ errors arrive as Python exceptions carrying the message the
// command-line runner prints: SceneError and std::invalid_argument as ValueError, a detected
// fault (SimulationFault, TimeStepViolation) as wake.SimulationFault, a RuntimeError.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <exception>

#include "bindings.h"
#include "core/fault_check.h"
#include "scene/scene_error.h"
#include "sph/time_step_control.h"
#include "variants/variant_registry.h"

namespace py = pybind11;

namespace {

void registerExceptions(py::module_& m) {
  static py::exception<wake::SimulationFault> fault(m, "SimulationFault", PyExc_RuntimeError);
  fault.doc() = "A numerical fault detected during a step; the state holds that step's values.";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const wake::SceneError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const wake::SimulationFault& e) {
      fault(e.what());
    } catch (const wake::TimeStepViolation& e) {
      fault(e.what());
    }
  });
}

}  // namespace

PYBIND11_MODULE(wake, m) {
  m.doc() = "SPH + vortex-filament wake harness: run scenes, read fields, evaluate Biot-Savart.";
  registerExceptions(m);
  m.def(
      "variants", [] { return wake::makeDefaultRegistry().names(); },
      "Names of the solver variants this build knows: the paper's Table 1 order, then the "
      "harness's additions.");
  m.def(
      "variant_labels", [] { return wake::makeDefaultRegistry().labels(); },
      "(name, label) of every variant in the order of variants(): what figures and tables call "
      "each (every output file records the same table as its registry_variants / "
      "registry_labels attributes).");
  wake::python::bindSimulation(m);
  wake::python::bindVortex(m);
}
