// Float copies of double particle fields for the pair loops of discretisation.precision "float"
// (core/sph_parameters.h, Precision). A stage copies what it reads once per call (N conversions
// against its ~33 N pair evaluations) and writes its results back in double, so the state, the
// integrator and everything after the stage stay in double.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "core/vec3f.h"

namespace wake {

// out[i] = the nearest float to in[i]; out is resized to in's size. Threads share the loop.
inline void mirrorToFloat(std::span<const Vec3> in, std::vector<Vec3f>& out) {
  out.resize(in.size());
  const auto n = static_cast<std::ptrdiff_t>(in.size());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i) out[i] = toFloat(in[i]);
}

inline void mirrorToFloat(std::span<const double> in, std::vector<float>& out) {
  out.resize(in.size());
  const auto n = static_cast<std::ptrdiff_t>(in.size());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i) out[i] = static_cast<float>(in[i]);
}

}  // namespace wake
