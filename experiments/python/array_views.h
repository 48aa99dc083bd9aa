// Read-only numpy views of std::vector storage owned by a Python object: no copy, and the array
// keeps `owner` alive (numpy's base), so the memory outlives the owner's Python name. The view
// stays valid only while the vector is neither resized nor reallocated.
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

// (N, 3) float64 over N Vec3.
inline pybind11::array vectorView(const std::vector<Vec3>& v, pybind11::handle owner) {
  const std::vector<pybind11::ssize_t> shape = {static_cast<pybind11::ssize_t>(v.size()), 3};
  if (v.empty()) return markReadOnly(pybind11::array_t<double>(shape));
  const std::vector<pybind11::ssize_t> strides = {sizeof(Vec3), sizeof(double)};
  return markReadOnly(pybind11::array_t<double>(shape, strides, &v.front().x, owner));
}

// (N,) of T.
template <typename T>
pybind11::array scalarView(const std::vector<T>& v, pybind11::handle owner) {
  const std::vector<pybind11::ssize_t> shape = {static_cast<pybind11::ssize_t>(v.size())};
  if (v.empty()) return markReadOnly(pybind11::array_t<T>(shape));
  return markReadOnly(pybind11::array_t<T>(shape, {sizeof(T)}, v.data(), owner));
}

// A view of a declared column of any value type: (N, 3) float64 for Vec3, else (N,).
template <typename T>
pybind11::array columnView(const std::vector<T>& v, pybind11::handle owner) {
  if constexpr (std::is_same_v<T, Vec3>) {
    return vectorView(v, owner);
  } else {
    return scalarView(v, owner);
  }
}

// A copy of a column, shaped as columnView's (for elements, which change size every step).
template <typename T>
pybind11::array columnCopy(const std::vector<T>& v) {
  const auto n = static_cast<pybind11::ssize_t>(v.size());
  if constexpr (std::is_same_v<T, Vec3>) {
    return pybind11::array_t<double>({n, pybind11::ssize_t{3}}, v.empty() ? nullptr : &v[0].x);
  } else {
    return pybind11::array_t<T>(n, v.data());
  }
}

}  // namespace wake::python
