// Normalised SPH divergence (paper Eq. 13 with the sign of Adami et al. 2010, Eq. 20):
//   div f_i = d sum_j (f_i - f_j) . gradW_ij V_j / sum_j (x_i - x_j) . gradW_ij V_j,
// V_j = m_j / rho_j (given per particle in `volume`, m^3), over the liquid neighbours j of i
// (state.liquid_neighbours) with include[j].
// Both sums are negative for a diverging field, so a linear field f = x gives d = 3 exactly,
// interior or not; the paper's positive |x_ij| |gradW_ij| denominator would flip the sign.
#pragma once

#include <cstdint>
#include <span>

#include "core/vec3.h"

namespace wake {
struct SimulationState;

// field, include: one entry per liquid particle (field in the field's unit; include empty means
// every particle). out: one entry per particle, in the field's unit per m, computed for the
// included particles only; 0 for the others and where the denominator vanishes (no included
// neighbour). Needs this step's neighbours and densities.
void normalisedDivergence(const SimulationState& state, std::span<const Vec3> field,
                          std::span<const std::uint8_t> include, std::span<const double> volume,
                          std::span<double> out);

// Surface divergence of a unit normal field n over the same neighbours: the normalisation keeps
// only the components of x_ij along the surface through i,
//   div_s n_i = (d - 1) sum_j (n_i - n_j).gradW_ij V_j / sum_j (x_ij - (x_ij.n_i) n_i).gradW_ij V_j
// Exact (2/R up to the particles' own radius) for n = x/|x| sampled on a thin spherical band.
void tangentialDivergence(const SimulationState& state, std::span<const Vec3> normals,
                          std::span<const std::uint8_t> include, std::span<const double> volume,
                          std::span<double> out);

}  // namespace wake
