#include "surface/normalised_divergence.h"

#include "core/simulation_state.h"

namespace wake {

namespace {

// d' sum_j (f_i - f_j).gradW_ij V_j / sum_j e_ij.gradW_ij V_j over the included neighbours, with
// e_ij = x_ij (d' = 3) or, for the tangential form, x_ij without its component along f_i (d' = 2).
template <bool kTangential>
void divergenceRatio(const SimulationState& state, std::span<const Vec3> field,
                     std::span<const std::uint8_t> include, std::span<double> out) {
  const FluidParticles& f = state.fluid;
  const CubicSplineKernel& W = state.kernel;
  const bool all = include.empty();
  const double dims = kTangential ? 2.0 : 3.0;
  const auto n = static_cast<std::ptrdiff_t>(f.size());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    // Only included particles get a divergence: the surface tension stage needs it on the
    // surface set alone, a sixth of the liquid, and the pass over every particle's neighbours
    // was most of the stage's cost.
    if (!all && !include[i]) {
      out[i] = 0.0;
      continue;
    }
    const Vec3 xi = f.position[i], fi = field[i];
    double num = 0.0, den = 0.0;
    for (std::uint32_t j : state.fluid_neighbours.of(i)) {
      if (!all && !include[j]) continue;
      const Vec3 xij = xi - f.position[j];
      const Vec3 gradW_V = W.gradient(xij) * (f.mass[j] / f.density[j]);
      num += dot(fi - field[j], gradW_V);
      den += dot(kTangential ? xij - fi * dot(xij, fi) : xij, gradW_V);
    }
    out[i] = den != 0.0 ? dims * num / den : 0.0;
  }
}

}  // namespace

void normalisedDivergence(const SimulationState& state, std::span<const Vec3> field,
                          std::span<const std::uint8_t> include, std::span<double> out) {
  divergenceRatio<false>(state, field, include, out);
}

void tangentialDivergence(const SimulationState& state, std::span<const Vec3> normals,
                          std::span<const std::uint8_t> include, std::span<double> out) {
  divergenceRatio<true>(state, normals, include, out);
}

}  // namespace wake
