#include "sph/summation_density.h"

#include <vector>

#include "core/float_mirror.h"
#include "core/simulation_state.h"

namespace wake {
namespace {

// The pair sums of Eq. 6 in V's arithmetic (Vec3: double, Vec3f: float); fields as raw arrays so
// that the double path reads the state in place and the float path its copies.
template <class V, class T>
void sumDensity(const SimulationState& state, const V* x, const T* mass, const V* xb, const T* psi,
                double excess, std::vector<double>& density) {
  const SmoothingKernel& W = state.kernel;
  const LiquidParticles& f = state.liquid;
  const auto n = static_cast<std::ptrdiff_t>(f.size());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    const V xi = x[i];
    T rho = 0;
    for (std::uint32_t j : state.liquid_neighbours.of(i)) rho += mass[j] * W.value(norm(xi - x[j]));
    for (std::uint32_t k : state.boundary_neighbours.of(i))
      rho += psi[k] * W.value(norm(xi - xb[k]));
    density[i] = rho - excess * f.mass[i];
  }
}

}  // namespace

double selfDensityExcess(const SmoothingKernel& kernel, double spacing) {
  if (kernel.shape() != KernelShape::kWendlandC2) return 0.0;
  const double s = spacing;
  return (latticeDensitySum(kernel, s) - 1.0) / (s * s * s);
}

void computeSummationDensity(SimulationState& state) {
  LiquidParticles& f = state.liquid;
  const BoundaryParticles& b = state.boundary;
  // The kernel the sums below use. A few hundred evaluations, against the liquid's millions.
  const double excess = selfDensityExcess(state.kernel, state.sph.spacing);
  if (state.sph.precision == Precision::kDouble) {
    sumDensity(state, f.position.data(), f.mass.data(), b.position.data(), b.psi.data(), excess,
               f.density);
    return;
  }
  std::vector<Vec3f> x, xb;
  std::vector<float> mass, psi;
  mirrorToFloat(f.position, x);
  mirrorToFloat(f.mass, mass);
  mirrorToFloat(b.position, xb);
  mirrorToFloat(b.psi, psi);
  sumDensity(state, x.data(), mass.data(), xb.data(), psi.data(), excess, f.density);
}

}  // namespace wake
