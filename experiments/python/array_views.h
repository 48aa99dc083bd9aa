// Read-only numpy copies of std::vector storage. A step may reallocate or re-order the particle
// arrays (the Z-order re-sort every resort_interval steps, an inflow adding particles), so an
// array that pointed into them would dangle after the next step and reading it would be a
// segmentation fault. A copy costs one memcpy of the field (about 0.3 MB for 12,000 particles'
// positions) and stays what it was when it was read. Read-only, so that writing to it is not
// mistaken for changing the simulation.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstddef>
#include <type_traits>
#include <vector>

#include "core/vec3.h"

namespace wake::python {

static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 must be three packed doubles");

inline pybind11::array markReadOnly(pybind11::array a) {
  a.attr("setflags")(pybind11::arg("write") = false);
  return a;
}

// (N, 3) float64 for Vec3, else (N,) of T; pybind11 copies the data when no base is given.
template <typename T>
pybind11::array columnCopy(const std::vector<T>& v) {
  const auto n = static_cast<pybind11::ssize_t>(v.size());
  if constexpr (std::is_same_v<T, Vec3>) {
    return pybind11::array_t<double>({n, pybind11::ssize_t{3}}, v.empty() ? nullptr : &v[0].x);
  } else {
    return pybind11::array_t<T>(n, v.empty() ? nullptr : v.data());
  }
}

// A field as the Simulation's properties return it: a read-only copy.
template <typename T>
pybind11::array readOnlyCopy(const std::vector<T>& v) {
  return markReadOnly(columnCopy(v));
}

}  // namespace wake::python
