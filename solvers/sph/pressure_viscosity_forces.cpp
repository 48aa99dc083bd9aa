#include "sph/pressure_viscosity_forces.h"

#include "core/simulation_state.h"

namespace wake {
namespace {

// Monaghan's Pi_ij without the nu factor: -v.x / (|x|^2 + 0.01 h^2) when approaching, else 0.
inline double approachTerm(const Vec3& vij, const Vec3& xij, double r2, double eps_h2) {
  const double vx = dot(vij, xij);
  return vx < 0.0 ? -vx / (r2 + eps_h2) : 0.0;
}

}  // namespace

void computePressureViscosityForces(SimulationState& state) {
  FluidParticles& f = state.fluid;
  const BoundaryParticles& b = state.boundary;
  const CubicSplineKernel& W = state.kernel;
  const SphParameters& prm = state.sph;
  const double h = W.supportRadius();
  const double eps_h2 = 0.01 * h * h;
  const double visc_fluid = 2.0 * prm.viscosity_alpha * h * prm.speed_of_sound;
  const double visc_boundary = 0.5 * prm.boundary_viscosity_alpha * h * prm.speed_of_sound;
  const double inv_rho0_sq = 1.0 / (prm.rest_density * prm.rest_density);
  const auto n = static_cast<std::ptrdiff_t>(f.size());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    const Vec3 xi = f.position[i], vi = f.velocity[i];
    const double rho_i = f.density[i];
    const double pi_term = f.pressure[i] / (rho_i * rho_i);
    Vec3 a = prm.gravity;
    for (std::uint32_t j : state.fluid_neighbours.of(i)) {
      const Vec3 xij = xi - f.position[j];
      const double r2 = squaredNorm(xij);
      const Vec3 grad = xij * W.derivativeOverR(std::sqrt(r2));
      const double rho_j = f.density[j];
      const double pressure = pi_term + f.pressure[j] / (rho_j * rho_j);
      const double viscosity =
          visc_fluid / (rho_i + rho_j) * approachTerm(vi - f.velocity[j], xij, r2, eps_h2);
      a -= grad * (f.mass[j] * (pressure + viscosity));
    }
    const double visc_b = visc_boundary / rho_i;
    const double mirrored = pi_term + f.pressure[i] * inv_rho0_sq;
    for (std::uint32_t k : state.boundary_neighbours.of(i)) {
      const Vec3 xib = xi - b.position[k];
      const double r2 = squaredNorm(xib);
      const Vec3 grad = xib * W.derivativeOverR(std::sqrt(r2));
      const double friction = visc_b * approachTerm(vi - b.velocity[k], xib, r2, eps_h2);
      a -= grad * (b.psi[k] * (mirrored + friction));
    }
    f.acceleration[i] = a;
  }
}

}  // namespace wake
