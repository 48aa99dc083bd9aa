// Per-particle results of the CSF surface tension stage for the step it last ran, in the liquid
// slot order of that step (slots are re-ordered by the periodic Z-order re-sort). Owned by the
// stage and exposed for diagnostics and tests. Every array has one entry per liquid particle.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/vec3.h"

namespace wake {

// What the surface tension stage did in its last step: a SimulationState component
// (core/state_components.h) that the runner writes into the step table.
struct SurfaceTensionDiagnostics {
  std::uint64_t surface_particles = 0;  // liquid in the surface set B
};

struct SurfaceTensionField {
  // grad c_i (Eq. 12) of the colour c_i = sum_j m_j / rho_j W_ij (Eq. 11), 1/m; points into the
  // liquid. c itself is not kept: nothing downstream uses it.
  std::vector<Vec3> colour_gradient;
  std::vector<Vec3> normal;              // grad c / |grad c| on the surface, else 0
  std::vector<std::uint8_t> on_surface;  // 1: i in B = {i : |grad c_i| > l0}
  std::vector<double> curvature;  // kappa_i = -div n_i (Eq. 13), 1/m, clamped; 0 off the surface

  std::vector<double> volume;  // V_j = m_j / rho_j, m^3 (work space of the colour pass)

  // Sizes every array for n particles. The stage overwrites every entry each step, so the old
  // values are not cleared (that was a tenth of the stage's time at 60 K particles).
  void resize(std::size_t n) {
    colour_gradient.resize(n);
    normal.resize(n);
    on_surface.resize(n);
    curvature.resize(n);
    volume.resize(n);
  }
  std::size_t surfaceCount() const {
    std::size_t k = 0;
    for (std::uint8_t s : on_surface) k += s;
    return k;
  }
};

}  // namespace wake
