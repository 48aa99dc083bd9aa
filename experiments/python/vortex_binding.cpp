// wake.induced_velocity: the filament Biot-Savart evaluation (paper Eqs. 9-10) on numpy arrays.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <tuple>
#include <vector>

#include "bindings.h"
#include "vortex/biot_savart.h"
#include "vortex/filament_set.h"

namespace py = pybind11;

namespace wake::python {
namespace {

using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;
// Flags are read as float64 and must be exactly 0 or 1: a cast to uint8 would turn 0.5 into 0.
using FlagArray = py::array_t<double, py::array::c_style | py::array::forcecast>;
// (first node, node count, circulation m^2/s, core radius m)
using FilamentSpec = std::tuple<std::size_t, std::size_t, double, double>;

std::string shapeText(const DoubleArray& a) {
  std::string s = "(";
  for (py::ssize_t d = 0; d < a.ndim(); ++d) s += (d ? ", " : "") + std::to_string(a.shape(d));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

// One NaN node would poison every velocity the tree computes, and a NaN point its own row,
// silently: non-finite input is refused with the argument and row named.
std::vector<Vec3> toVec3(const DoubleArray& a, const char* name) {
  if (a.ndim() != 2 || a.shape(1) != 3)
    throw py::value_error(std::string(name) + " must have shape (n, 3), got " + shapeText(a));
  const auto v = a.unchecked<2>();
  std::vector<Vec3> out(static_cast<std::size_t>(a.shape(0)));
  for (py::ssize_t i = 0; i < a.shape(0); ++i) {
    if (!std::isfinite(v(i, 0)) || !std::isfinite(v(i, 1)) || !std::isfinite(v(i, 2)))
      throw py::value_error(std::string(name) + " must be finite, got (" + std::to_string(v(i, 0)) +
                            ", " + std::to_string(v(i, 1)) + ", " + std::to_string(v(i, 2)) +
                            ") in row " + std::to_string(i));
    out[static_cast<std::size_t>(i)] = {v(i, 0), v(i, 1), v(i, 2)};
  }
  return out;
}

std::vector<std::uint8_t> segmentFlags(const py::object& segment_enabled, std::size_t nodes) {
  const FlagArray flags = segment_enabled.cast<FlagArray>();
  if (flags.ndim() != 1 || static_cast<std::size_t>(flags.shape(0)) != nodes)
    throw py::value_error("segment_enabled must have shape (" + std::to_string(nodes) +
                          ",), one flag per node, got " +
                          std::to_string(flags.ndim() == 1 ? flags.shape(0) : -1) + " entries");
  const auto f = flags.unchecked<1>();
  std::vector<std::uint8_t> enabled(nodes);
  for (std::size_t k = 0; k < nodes; ++k) {
    const double flag = f(static_cast<py::ssize_t>(k));
    if (flag != 0.0 && flag != 1.0)
      throw py::value_error("segment_enabled must hold 0 or 1 (or False/True), got " +
                            std::to_string(flag) + " at index " + std::to_string(k));
    enabled[k] = flag == 1.0 ? 1 : 0;
  }
  return enabled;
}

void checkFilament(std::size_t f, double circulation, double core) {
  if (!std::isfinite(circulation))
    throw py::value_error("filaments[" + std::to_string(f) + "] circulation must be finite, got " +
                          std::to_string(circulation));
  if (!(core > 0.0 && std::isfinite(core)))
    throw py::value_error("filaments[" + std::to_string(f) +
                          "] core_radius must be finite and > 0, got " + std::to_string(core));
}

py::array_t<double> inducedVelocityPy(const DoubleArray& points, const DoubleArray& nodes,
                                      const std::vector<FilamentSpec>& filaments,
                                      const std::string& method, std::int64_t threads,
                                      double opening_angle, const py::object& segment_enabled) {
  const std::vector<Vec3> x = toVec3(points, "points");
  const std::vector<Vec3> p = toVec3(nodes, "nodes");
  std::vector<std::uint8_t> enabled;
  if (!segment_enabled.is_none()) enabled = segmentFlags(segment_enabled, p.size());
  BiotSavartOptions options;
  options.method = biotSavartMethodFromString(method);
  options.threads = checkedThreads(threads);
  if (!(opening_angle >= 0.0 && opening_angle < 1.0))
    throw py::value_error("opening_angle must be in [0, 1), got " + std::to_string(opening_angle));
  options.opening_angle = opening_angle;
  FilamentSet set;
  for (std::size_t f = 0; f < filaments.size(); ++f) {
    const auto& [first, count, circulation, core] = filaments[f];
    checkFilament(f, circulation, core);
    if (first > p.size() || count > p.size() - first)
      throw py::value_error("filament " + std::to_string(f) + " uses nodes [" +
                            std::to_string(first) + ", " + std::to_string(first + count) +
                            ") but nodes has " + std::to_string(p.size()) + " rows");
    const std::span<const std::uint8_t> flags =
        enabled.empty() ? std::span<const std::uint8_t>{}
                        : std::span<const std::uint8_t>(enabled).subspan(first, count);
    set.add(std::span<const Vec3>(p).subspan(first, count), circulation, core, flags);
  }
  std::vector<Vec3> u(x.size());
  {
    py::gil_scoped_release release;
    inducedVelocity(set, x, u, options);
  }
  py::array_t<double> out({static_cast<py::ssize_t>(u.size()), py::ssize_t{3}});
  auto o = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < u.size(); ++i) {
    const auto row = static_cast<py::ssize_t>(i);
    o(row, 0) = u[i].x, o(row, 1) = u[i].y, o(row, 2) = u[i].z;
  }
  return out;
}

}  // namespace

void bindVortex(py::module_& m) {
  m.def("induced_velocity", &inducedVelocityPy, py::arg("points"), py::arg("nodes"),
        py::arg("filaments"), py::arg("method") = "midpoint", py::arg("threads") = 0,
        py::arg("opening_angle") = 0.0, py::arg("segment_enabled") = py::none(),
        R"(Velocity (M, 3) in m/s induced at points (M, 3) m by closed vortex filaments.

nodes: (K, 3) m, all filaments' nodes; filaments: list of (first, count, circulation m^2/s,
core_radius m), filament f owning nodes[first:first + count] as a closed polygon (count >= 2).
method: "midpoint" (Eq. 10, Rosenhead-Moore core) or "exact_segment" (closed-form integral
of the same kernel over each straight segment). threads: OpenMP threads in [1, 1024], 0 for
the default. points, nodes, circulation and core_radius must be finite (ValueError naming the
argument otherwise).
opening_angle: 0 sums every segment directly; theta in (0, 1) uses the Barnes-Hut tree (far
clusters expanded to second order, error O(theta^3) per cluster), as wake.opening_angle does.
segment_enabled: None (every segment on) or (K,) flags (0/1 or bool; anything else is a
ValueError) parallel to nodes, flag k switching the
segment from node k to the next node of its filament (Eq. 5), as a frame's filaments group
stores it.)");
}

}  // namespace wake::python
