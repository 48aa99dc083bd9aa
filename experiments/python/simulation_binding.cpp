// wake.Simulation: the runner's Simulation driven from Python.
//
// Field properties (positions, velocities, ...) are read-only numpy copies of the C++ arrays:
// a step may reallocate or re-order those (the Z-order re-sort every resort_interval steps), so
// a view into them would dangle, and a copy stays valid and unchanged. Every call that reads or
// changes the state holds the Simulation's guard: step(), run_for() and write() run with the
// GIL released, and two steps at once corrupt the particle arrays. After a step fails (a
// SimulationFault, or any other error out of a step) the state is that failed step's, kept to
// be inspected; stepping or writing it again is refused.
#include <omp.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <future>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <type_traits>
#include <utility>
#include <variant>

#include "array_views.h"
#include "bindings.h"
#include "core/timing_column.h"
#include "runner/hdf5_output.h"
#include "runner/run_loop.h"
#include "runner/simulation.h"
#include "scene/scene_config.h"
#include "sph/energy_budget.h"
#include "sph/time_step_control.h"
#include "synthesis/wake_state.h"
#include "variants/variant_registry.h"

namespace py = pybind11;

namespace wake::python {
namespace {

// A str or os.PathLike as a file-system path.
std::string pathString(const py::object& path, const char* what) {
  const py::object text = py::module_::import("os").attr("fspath")(path);
  if (!py::isinstance<py::str>(text))
    throw py::type_error(std::string(what) + " must be a str or an os.PathLike of str");
  return text.cast<std::string>();
}

// A scene given as a path (str or os.PathLike) or as a dict of the scene file's JSON; each of
// the loader's notices (a deprecated key) becomes a DeprecationWarning.
SceneConfig sceneFrom(const py::object& scene) {
  SceneConfig s;
  if (py::isinstance<py::dict>(scene)) {
    // allow_nan=False: JSON has no NaN or Infinity; json.dumps raises ValueError on them.
    const std::string text = py::module_::import("json")
                                 .attr("dumps")(scene, py::arg("allow_nan") = false)
                                 .cast<std::string>();
    s = parseScene(nlohmann::json::parse(text), "<dict>");
  } else {
    s = loadSceneFile(pathString(scene, "scene"));
  }
  for (const std::string& notice : s.notices)
    if (PyErr_WarnEx(PyExc_DeprecationWarning, notice.c_str(), 1) != 0)
      throw py::error_already_set();
  return s;
}

// Runs work(stop) on a worker thread while this thread checks for Python signals between waits
// of 20 ms, holding the GIL only for the check. Python runs signal handlers in the main thread
// only, and a loop that has released the GIL never gets there: so a handler that raises
// (Ctrl-C's KeyboardInterrupt) sets `stop`, which the work polls, and once the work has
// returned or thrown the Python error goes on in its place.
template <class Work>
auto runInterruptible(Work&& work) {
  std::atomic<bool> stop{false};
  auto done = std::async(std::launch::async, [&] { return work(stop); });
  bool interrupted = false;
  for (;;) {
    {
      py::gil_scoped_release release;
      if (done.wait_for(std::chrono::milliseconds(20)) == std::future_status::ready) break;
    }
    if (!interrupted && PyErr_CheckSignals() != 0) {
      interrupted = true;
      stop = true;
    }
  }
  if (interrupted) {
    try {
      done.get();
    } catch (...) {
      // The work stopped because it was asked to (StartInterrupted); the signal is the news.
    }
    throw py::error_already_set();
  }
  return done.get();
}

// Holds a Simulation's mutex for one call. It waits with the GIL released: the holder may need
// the GIL to finish (its signal checks). A second call from the thread that holds it (a signal
// handler run by the holder's signal check) would wait for itself, so it is refused.
class CallGuard {
 public:
  CallGuard(std::mutex& mutex, std::atomic<std::thread::id>& owner) : mutex_(mutex), owner_(owner) {
    if (owner_.load() == std::this_thread::get_id())
      throw std::runtime_error(
          "this Simulation is already in a call on this thread (a signal handler or callback run "
          "inside step(), run_for() or write()); use it after that call returns");
    if (!mutex_.try_lock()) {
      py::gil_scoped_release release;
      mutex_.lock();
    }
    owner_ = std::this_thread::get_id();
  }
  ~CallGuard() {
    owner_ = std::thread::id();
    mutex_.unlock();
  }
  CallGuard(const CallGuard&) = delete;
  CallGuard& operator=(const CallGuard&) = delete;

 private:
  std::mutex& mutex_;
  std::atomic<std::thread::id>& owner_;
};

class PySimulation {
 public:
  PySimulation(const py::object& scene, const std::optional<std::string>& variant,
               std::int64_t threads)
      : requested_threads_(checkedThreads(threads)) {
    SceneConfig config = sceneFrom(scene);
    const std::string name = variant.value_or(config.default_variant);
    const std::string origin = config.file;
    try {
      // The start settling (time.relaxation_time) can take minutes: Ctrl-C stops it.
      runInterruptible([&](const std::atomic<bool>& stop) {
        sim_.emplace(std::move(config), name, makeDefaultRegistry(), requested_threads_, true,
                     &stop);
      });
    } catch (const std::invalid_argument& e) {
      throw py::value_error(origin + ": " + e.what());  // as wake-run reports it
    }
  }

  // Every call that reads or changes the state holds this for its whole duration.
  CallGuard guard() const { return CallGuard(mutex_, owner_); }

  // Runs n steps with the GIL released; checks for Ctrl-C between steps. Returns steps taken.
  std::int64_t step(std::int64_t n) {
    const CallGuard held = guard();
    if (n < 0) throw py::value_error("n must be >= 0, got " + std::to_string(n));
    refuseAfterFailure();
    ++generation_;
    for (std::int64_t k = 0; k < n; ++k) {
      stepOnce();
      if (PyErr_CheckSignals() != 0) throw py::error_already_set();
    }
    return n;
  }

  // Steps until simulated time has advanced by `seconds` (same 1e-9 s slack as wake-run).
  std::int64_t runFor(double seconds) {
    const CallGuard held = guard();
    if (!(seconds >= 0 && seconds < INFINITY))
      throw py::value_error("seconds must be finite and >= 0, got " + std::to_string(seconds));
    refuseAfterFailure();
    ++generation_;
    const double end = sim_->state().time + seconds;
    std::int64_t steps = 0;
    while (sim_->state().time < end - 1e-9) {
      stepOnce();
      ++steps;
      if (PyErr_CheckSignals() != 0) throw py::error_already_set();
    }
    return steps;
  }

  // The wake-run loop into an HDF5 file. `time` is the end time (s of simulated time, as
  // wake-run --time). Raises SimulationFault after closing the file if the run stopped on one,
  // KeyboardInterrupt after closing it on Ctrl-C (status `interrupted`, the current state as the
  // last frame, as wake-run on SIGINT).
  py::dict write(const py::object& path_like, std::optional<std::int64_t> steps,
                 std::optional<double> time, std::optional<double> output_interval) {
    const CallGuard held = guard();
    const std::string path = pathString(path_like, "path");
    refuseAfterFailure();  // before the file exists: a refused write leaves nothing behind
    RunLimits limits;
    limits.steps = steps.value_or(0);
    limits.end_time = time.value_or(sim_->scene().end_time);
    limits.output_interval = output_interval.value_or(sim_->scene().output_interval);
    if (steps && *steps <= 0) throw py::value_error("steps must be >= 1");
    if (time && !(*time > 0)) throw py::value_error("time must be > 0");
    if (!(limits.output_interval > 0)) throw py::value_error("output_interval must be > 0");
    ++generation_;
    const RunResult r = runInterruptible([&](const std::atomic<bool>& stop) {
      applyThreads();
      Hdf5Output out(path, *sim_, commandLine(path, limits));
      RunResult result = runSimulation(*sim_, out, limits, &stop);
      if (result.status == RunStatus::kFault) failure_ = result.message;
      return result;
    });
    if (r.status == RunStatus::kFault) throw SimulationFault(r.message, sim_->state().step, 0);
    py::dict d;
    d["status"] = statusName(r.status);
    d["message"] = r.message;
    d["steps"] = r.steps;
    d["frames"] = r.frames;
    return d;
  }

  py::dict lastTimings() const {
    const CallGuard held = guard();
    const StepTimes& t = sim_->lastTimes();
    py::dict d;
    for (std::size_t c = 0; c < kTimingColumnCount; ++c)
      d[py::str(std::string(kTimingColumnNames[c]))] = t.column_ms[c];
    d["total"] = t.total_ms;
    return d;
  }

  std::vector<std::string> stageNames() const {
    const CallGuard held = guard();
    std::vector<std::string> names;
    for (const Stage& s : sim_->pipeline().stages()) names.push_back(s.name);
    return names;
  }

  const Simulation& sim() const { return *sim_; }
  std::uint64_t generation() const { return generation_; }
  // Why the state stopped being steppable, or none.
  const std::optional<std::string>& failure() const { return failure_; }

 private:
  void stepOnce() {
    py::gil_scoped_release release;
    applyThreads();
    try {
      sim_->step();
    } catch (const std::exception& e) {
      // A step that threw left its partial or faulty values in the state.
      failure_ = e.what();
      throw;
    }
  }

  // A failed step's state is no starting point: a further step would run on from values the
  // fault check rejected (or from a half-done step).
  void refuseAfterFailure() const {
    if (!failure_) return;
    const std::int64_t step = sim_->state().step;
    throw SimulationFault("this Simulation stopped at step " + std::to_string(step) +
                              " and holds that failed step's state, kept for inspection, not "
                              "for stepping or writing on; build a new Simulation to run "
                              "again. The failure: " +
                              *failure_,
                          step, 0);
  }

  // omp_set_num_threads acts on the calling thread; Python may step from another thread than
  // the one that built the simulation, and write() runs on a worker thread.
  void applyThreads() const {
    if (requested_threads_ > 0) omp_set_num_threads(requested_threads_);
  }

  std::string commandLine(const std::string& path, const RunLimits& limits) const {
    return "python: wake.Simulation(" + sim_->scene().file + ", variant=" + sim_->variant() +
           ", threads=" + std::to_string(requested_threads_) + ").write(" + path +
           ", steps=" + std::to_string(limits.steps) + ", time=" + std::to_string(limits.end_time) +
           ", output_interval=" + std::to_string(limits.output_interval) + ")";
  }

  int requested_threads_;
  std::optional<Simulation> sim_;
  std::uint64_t generation_ = 0;
  std::optional<std::string> failure_;
  mutable std::mutex mutex_;
  mutable std::atomic<std::thread::id> owner_;
};

const PySimulation& simOf(const py::object& self) {
  return self.cast<const PySimulation&>();
}

// A getter of the Simulation `self` that holds its call guard while it reads.
template <class Read>
auto guarded(Read read) {
  return [read](const py::object& self) {
    const CallGuard held = simOf(self).guard();
    return read(self);
  };
}

const SimulationState& stateOf(const py::object& self) {
  return simOf(self).sim().state();
}

// The per-frame columns of an element group as a dict of numpy copies.
py::dict frameColumns(const std::vector<NamedColumn>& columns) {
  py::dict out;
  for (const NamedColumn& c : columns)
    if (c.info.has(kPerFrame))
      out[py::str(std::string(c.info.name))] =
          std::visit([](const auto& v) { return columnCopy(v); }, c.values);
  return out;
}

}  // namespace

int checkedThreads(std::int64_t threads) {
  if (threads < 0 || threads > kMaxThreads)
    throw py::value_error("threads must be 0 (OpenMP's default) or in [1, " +
                          std::to_string(kMaxThreads) + "], got " + std::to_string(threads));
  return static_cast<int>(threads);
}

namespace {

using PyClass = py::class_<PySimulation>;

// Construction and the calls that advance the state: step, run_for, write.
void bindRunning(PyClass& c) {
  c.def(py::init<const py::object&, const std::optional<std::string>&, std::int64_t>(),
        py::arg("scene"), py::arg("variant") = py::none(), py::arg("threads") = 0);
  c.def("step", &PySimulation::step, py::arg("n") = 1, "Runs n steps (GIL released). Returns n.");
  c.def("run_for", &PySimulation::runFor, py::arg("seconds"),
        "Steps until simulated time has advanced by `seconds`. Returns the steps taken.");
  c.def("write", &PySimulation::write, py::arg("path"), py::arg("steps") = py::none(),
        py::arg("time") = py::none(), py::arg("output_interval") = py::none(),
        "Runs wake-run's loop into the HDF5 file `path` (same layout). `steps` stops after "
        "that many steps; else `time` (end time, s; default the scene's end_time). Returns a "
        "dict status/message/steps/frames; raises SimulationFault on a fault, KeyboardInterrupt "
        "on Ctrl-C (after closing the file: status interrupted, the current state as its last "
        "frame).");
  c.def("last_timings", &PySimulation::lastTimings,
        "Wall-clock ms of the last step per Table 1 column, and 'total'.");
  c.def("stage_names", &PySimulation::stageNames, "The pipeline's stage names, in order.");
}

// The clock, the counts and what the run is: variant, scene, threads, failure.
void bindState(PyClass& c) {
  c.def_property_readonly("time", guarded([](const py::object& s) { return stateOf(s).time; }));
  c.def_property_readonly("step_count",
                          guarded([](const py::object& s) { return stateOf(s).step; }));
  c.def_property_readonly("dt", guarded([](const py::object& s) { return stateOf(s).dt; }));
  c.def_property_readonly("liquid_count",
                          guarded([](const py::object& s) { return stateOf(s).liquid.size(); }));
  c.def_property_readonly("boundary_count",
                          guarded([](const py::object& s) { return stateOf(s).boundary.size(); }));
  c.def_property_readonly("variant",
                          guarded([](const py::object& s) { return simOf(s).sim().variant(); }));
  c.def_property_readonly(
      "variant_label", guarded([](const py::object& s) { return simOf(s).sim().variantLabel(); }),
      "What figures and tables call the variant (wake.variant_labels()).");
  c.def_property_readonly("threads",
                          guarded([](const py::object& s) { return simOf(s).sim().threads(); }));
  c.def_property_readonly("scene_name",
                          guarded([](const py::object& s) { return simOf(s).sim().scene().name; }));
  c.def_property_readonly("scene_json", guarded([](const py::object& s) {
                            return simOf(s).sim().scene().resolved.dump();
                          }),
                          "Every scene value used, defaults included, as a JSON string.");
  c.def_property_readonly(
      "generation", guarded([](const py::object& s) { return simOf(s).generation(); }),
      "Counts the calls that changed (or may have changed) the state: step(), run_for(), write().");
  c.def_property_readonly(
      "failure", guarded([](const py::object& s) { return simOf(s).failure(); }),
      "None, or why the last step failed (the SimulationFault's message): the state is then "
      "that failed step's, and step(), run_for() and write() are refused.");
}

// The liquid's SPH arrays, as read-only copies.
void bindLiquid(PyClass& c) {
  c.def_property_readonly("positions", guarded([](const py::object& s) {
                            return readOnlyCopy(stateOf(s).liquid.position);
                          }),
                          "(N, 3) float64, m");
  c.def_property_readonly("velocities", guarded([](const py::object& s) {
                            return readOnlyCopy(stateOf(s).liquid.velocity);
                          }),
                          "(N, 3) float64, m/s");
  c.def_property_readonly("density", guarded([](const py::object& s) {
                            return readOnlyCopy(stateOf(s).liquid.density);
                          }),
                          "(N,) float64, kg/m^3");
  c.def_property_readonly("pressure", guarded([](const py::object& s) {
                            return readOnlyCopy(stateOf(s).liquid.pressure);
                          }),
                          "(N,) float64, Pa");
  c.def_property_readonly(
      "ids", guarded([](const py::object& s) { return readOnlyCopy(stateOf(s).liquid.id); }),
      "(N,) uint32, stable particle ids");
}

// What the energy and the start settling say (sph/energy_budget.h, sph/start_relaxation.h).
void bindBudgets(PyClass& c) {
  c.def(
      "energy",
      [](const PySimulation& s) {
        const CallGuard held = s.guard();
        const EnergyBudget e = energyBudget(s.sim().state());
        py::dict d;
        d["kinetic"] = e.kinetic;
        d["gravitational"] = e.gravitational;
        d["internal"] = e.internal;
        d["wall_internal"] = e.wall_internal;
        d["total"] = e.total();
        return d;
      },
      "The liquid's energy after the last step, J: kinetic, gravitational (zero at z = 0), "
      "internal (Tait), wall_internal (ghost boundary pressure) and total (sph/energy_budget.h). "
      "With fluid.pressure_reference hydrostatic the total is not conserved (its body force is "
      "not the gradient of these energies).");
  c.def_property_readonly(
      "relaxation",
      [](const PySimulation& s) {
        const CallGuard held = s.guard();
        const StartRelaxationReport& r = s.sim().relaxation();
        py::dict d;
        d["steps"] = r.steps;
        d["released_energy"] = r.released_energy;
        d["final_max_speed"] = r.final_max_speed;
        d["final_max_acceleration"] = r.final_max_acceleration;
        return d;
      },
      "What settling the start lattice did (time.relaxation_time; sph/start_relaxation.h): "
      "steps, released_energy (J), final_max_speed (m/s), final_max_acceleration (m/s^2, the "
      "largest of the last force evaluation: how far from rest the settled liquid is).");
}

// The boundary particles' arrays, as read-only copies.
void bindBoundary(PyClass& c) {
  c.def_property_readonly(
      "boundary_pressure",
      guarded([](const py::object& s) { return readOnlyCopy(stateOf(s).boundary.pressure); }),
      "(B,) float64, Pa: the boundary particles' ghost pressure of the last step (0 unless "
      "fluid.boundary_pressure is ghost)");
  c.def_property_readonly("boundary_positions", guarded([](const py::object& s) {
                            return readOnlyCopy(stateOf(s).boundary.position);
                          }),
                          "(B, 3) float64, m");
  c.def_property_readonly("boundary_normals", guarded([](const py::object& s) {
                            return readOnlyCopy(stateOf(s).boundary.normal);
                          }),
                          "(B, 3) float64, unit outward normals");
  c.def_property_readonly("boundary_volume", guarded([](const py::object& s) {
                            return readOnlyCopy(stateOf(s).boundary.volume);
                          }),
                          "(B,) float64, m^3");
}

// What the variant's stages declare (core/particle_fields.h, core/field_table.h): liquid
// fields, step counters and element groups by name, as the output file holds them; and Cv.
void bindDeclaredOutputs(PyClass& c) {
  c.def(
      "field_names",
      [](const py::object& s) {
        const CallGuard held = simOf(s).guard();
        std::vector<std::string> names;
        LiquidParticles::forEachColumn(stateOf(s).liquid, [&](const FieldInfo& info, const auto&) {
          names.emplace_back(info.name);
        });
        return names;
      },
      "Names of the liquid's fields: the SPH fields, then those the variant's stages declare.");
  c.def(
      "field",
      [](const py::object& s, const std::string& name) {
        const CallGuard held = simOf(s).guard();
        py::object out = py::none();
        LiquidParticles::forEachColumn(stateOf(s).liquid,
                                       [&](const FieldInfo& info, const auto& column) {
                                         if (info.name == name) out = readOnlyCopy(column);
                                       });
        if (out.is_none()) throw py::key_error("no liquid field '" + name + "'");
        return out;
      },
      py::arg("name"),
      "A liquid field by name (field_names()) as a read-only copy, one row per particle in "
      "slot order.");
  c.def(
      "step_counters",
      [](const py::object& s) {
        const CallGuard held = simOf(s).guard();
        py::dict out;
        const SimulationState& state = stateOf(s);
        for (const StepCounter& counter : state.fields.counters())
          out[py::str(std::string(counter.info.name))] = counter.value(state);
        return out;
      },
      "The variant's declared step counters after the last step (the output's step columns "
      "after dt_force).");
  c.def(
      "element_groups",
      [](const py::object& s) {
        const CallGuard held = simOf(s).guard();
        std::vector<std::string> names;
        for (const ElementGroup& g : stateOf(s).fields.groups()) names.push_back(g.name);
        return names;
      },
      "Names of the variant's element groups (\"\" is the frame itself: separation_points).");
  c.def(
      "elements",
      [](const py::object& s, const std::string& name) {
        const CallGuard held = simOf(s).guard();
        const SimulationState& state = stateOf(s);
        const ElementGroup* g = state.fields.findGroup(name);
        if (!g) throw py::key_error("no element group '" + name + "'");
        return frameColumns(g->columns(state));
      },
      py::arg("name"), "Copies of an element group's per-frame columns, as a frame stores them.");

  c.def(
      "wake_region",
      [](const py::object& s) {
        const CallGuard held = simOf(s).guard();
        const WakeState* wake = stateOf(s).components.find<WakeState>();
        const Domain r = wake ? wake->region : Domain{{1.0, 1.0, 1.0}, {0.0, 0.0, 0.0}};
        return py::make_tuple(py::make_tuple(r.min.x, r.min.y, r.min.z),
                              py::make_tuple(r.max.x, r.max.y, r.max.z));
      },
      "Cv of the last step as ((xmin, ymin, zmin), (xmax, ymax, zmax)) in m; min > max when the "
      "variant has no wake stage or the scene no obstacle.");
}

}  // namespace

void bindSimulation(py::module_& m) {
  py::class_<PySimulation> c(m, "Simulation", R"(One scene run with one solver variant.

scene: a scene file path (str or os.PathLike) or a dict of the scene file's JSON.
variant: a name from wake.variants(); None takes the scene's "variant" (default wcsph).
threads: OpenMP threads in [1, 1024], or 0 for OpenMP's default.

Field properties (positions, velocities, density, field(name), boundary_*, ...) return
read-only numpy COPIES, not views: a step may reallocate or re-order the C++ arrays (the
Z-order re-sort every resort_interval steps), and a copy taken before it stays readable and
holds the values of when it was read. Read the property again for the new values. No
zero-copy view is offered.

Threads: calls on one Simulation are serialised (a per-Simulation lock held for the whole
call; step(), run_for() and write() release the GIL while they step), so two Python threads
stepping one Simulation take turns. A call from inside a running call on the same thread (a
signal handler) raises RuntimeError.

Faults: a step that raises (SimulationFault, or any other error) leaves the state as that
failed step computed it, for inspection (fields, energy(), step_count); `failure` says why,
and step(), run_for() and write() then raise SimulationFault saying so.

Ctrl-C: step() and run_for() check for signals between steps; write() and the start settling
(time.relaxation_time) run on a worker thread and stop within about one step of a signal whose
handler raises, write() closing its file first (status `interrupted`, its frames readable),
then raise the KeyboardInterrupt.)");
  bindRunning(c);
  bindState(c);
  bindLiquid(c);
  bindBudgets(c);
  bindBoundary(c);
  bindDeclaredOutputs(c);
}

}  // namespace wake::python
