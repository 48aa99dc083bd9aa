#include "sph/energy_budget.h"

#include <cmath>

#include "core/simulation_state.h"
#include "sph/tait_equation_of_state.h"

namespace wake {

double taitInternalEnergy(double density, const SphParameters& params, bool clamped) {
  const double rho0 = params.rest_density, gamma = params.tait_exponent;
  const double x = density / rho0;
  if ((clamped || params.clamp_negative_pressure) && x <= 1.0) return 0.0;
  const double stiffness = taitStiffness(params);
  // B/rho0 [ (x^(gamma-1) - 1) / (gamma - 1) + 1/x - 1 ], its gamma -> 1 limit ln x + 1/x - 1.
  const double growth =
      gamma == 1.0 ? std::log(x) : (std::pow(x, gamma - 1.0) - 1.0) / (gamma - 1.0);
  return stiffness / rho0 * (growth + 1.0 / x - 1.0);
}

EnergyBudget energyBudget(const SimulationState& state) {
  const LiquidParticles& f = state.liquid;
  const BoundaryParticles& b = state.boundary;
  EnergyBudget e;
  for (std::size_t i = 0; i < f.size(); ++i) {
    e.kinetic += 0.5 * f.mass[i] * squaredNorm(f.velocity[i]);
    e.gravitational -= f.mass[i] * dot(state.sph.gravity, f.position[i]);
    e.internal += f.mass[i] * taitInternalEnergy(f.density[i], state.sph, false);
  }
  if (state.sph.boundary_pressure == BoundaryPressure::kGhost && b.density.size() == b.size())
    for (std::size_t k = 0; k < b.size(); ++k)
      if (b.fill_scale[k] > 0.0)
        e.wall_internal +=
            b.psi[k] / b.fill_scale[k] * taitInternalEnergy(b.density[k], state.sph, true);
  return e;
}

}  // namespace wake
