#include "sph/summation_density.h"

#include "core/simulation_state.h"

namespace wake {

double selfDensityExcess(const SmoothingKernel& kernel, double spacing) {
  if (kernel.shape() != KernelShape::kWendlandC2) return 0.0;
  const double s = spacing;
  return (latticeDensitySum(kernel, s) - 1.0) / (s * s * s);
}

void computeSummationDensity(SimulationState& state) {
  FluidParticles& f = state.fluid;
  const BoundaryParticles& b = state.boundary;
  const SmoothingKernel& W = state.kernel;
  // The kernel the sums below use. A few hundred evaluations, against the liquid's millions.
  const double excess = selfDensityExcess(W, state.sph.spacing);
  const auto n = static_cast<std::ptrdiff_t>(f.size());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    const Vec3 xi = f.position[i];
    double rho = 0.0;
    for (std::uint32_t j : state.fluid_neighbours.of(i))
      rho += f.mass[j] * W.value(norm(xi - f.position[j]));
    for (std::uint32_t k : state.boundary_neighbours.of(i))
      rho += b.psi[k] * W.value(norm(xi - b.position[k]));
    f.density[i] = rho - excess * f.mass[i];
  }
}

}  // namespace wake
